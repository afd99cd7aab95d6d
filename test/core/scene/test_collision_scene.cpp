// Collision scene: the committed allowed-collision list, self collision against a second code path,
// the base against the scene, the grasp's target exclusion and the finger opening.
#include <gtest/gtest.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include <random>

#include "baseplan/common/pose.h"
#include "baseplan/ik/ik_solver.h"
#include "baseplan/robot/kinematics.h"
#include "baseplan/scene/collision_scene.h"
#include "test_utils/fetch_model.h"
#include "test_utils/test_paths.h"

namespace baseplan::scene {
namespace {

std::shared_ptr<const robot::RobotModel> fetch() {
  static auto model =
      robot::RobotModel::fromUrdfFile(test::sourcePath("data/robots/fetch/fetch.urdf"));
  return model;
}

AllowedCollisions committedList() {
  return AllowedCollisions::load(test::sourcePath("data/robots/fetch/allowed_collisions.yaml"),
                                 *fetch());
}

TEST(AllowedCollisions, CommittedListIsTheGeneratedOne) {
  const AllowedCollisions generated = generateAllowedCollisions(*fetch());
  const AllowedCollisions committed = committedList();
  ASSERT_EQ(generated.pairs.size(), committed.pairs.size());
  for (size_t i = 0; i < generated.pairs.size(); ++i) {
    EXPECT_EQ(generated.pairs[i].a, committed.pairs[i].a);
    EXPECT_EQ(generated.pairs[i].b, committed.pairs[i].b);
    EXPECT_EQ(generated.pairs[i].reason, committed.pairs[i].reason);
  }
  // Parent-child links are in it, two arm links far apart are not.
  EXPECT_TRUE(committed.allowed("shoulder_pan_link", "shoulder_lift_link"));
  EXPECT_TRUE(committed.allowed("shoulder_lift_link", "shoulder_pan_link"));
  EXPECT_FALSE(committed.allowed("base_link", "gripper_link"));
}

TEST(AllowedCollisions, DefaultPoseIsFreeWithTheListButNotWithout) {
  const Eigen::VectorXd q0 = defaultConfiguration(*fetch());
  const AllowedCollisions list = committedList();
  EXPECT_TRUE(selfCollidingPairs(*fetch(), q0, &list).empty());
  // Without the list, the torso parts touch each other (that is why they are listed).
  EXPECT_FALSE(selfCollidingPairs(*fetch(), q0).empty());
}

Scenario emptyScenario() {
  Scenario s;
  s.name = "empty";
  return s;
}

TEST(CollisionScene, SelfCollisionAgreesWithPairwiseCheckAndCache) {
  const AllowedCollisions list = committedList();
  CollisionOptions options;
  options.config_id_count = 1000;
  CollisionScene scene(fetch(), emptyScenario(), list, options);
  auto scratch = scene.makeScratch();
  std::mt19937_64 rng(7);
  const Eigen::VectorXd lo = fetch()->armLower(), hi = fetch()->armUpper();
  int colliding = 0;
  std::vector<Eigen::VectorXd> qs;
  std::vector<bool> expected;
  for (int i = 0; i < 300; ++i) {
    Eigen::VectorXd q(fetch()->armDof());
    for (int j = 0; j < q.size(); ++j)
      q[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
    const bool free = selfCollidingPairs(*fetch(), q, &list).empty();
    colliding += !free;
    EXPECT_EQ(scene.isSelfCollisionFree(q, static_cast<std::uint32_t>(i), *scratch), free) << i;
    qs.push_back(q);
    expected.push_back(free);
  }
  EXPECT_GT(colliding, 10);  // the arm can hit the base/torso: the check is not vacuous
  EXPECT_LT(colliding, 290);
  // Second pass answers from the cache, identically.
  for (int i = 0; i < 300; ++i)
    EXPECT_EQ(scene.isSelfCollisionFree(qs[i], static_cast<std::uint32_t>(i), *scratch),
              expected[i]);
  EXPECT_EQ(scene.selfCacheFills(), 300u);
  EXPECT_EQ(scene.selfCacheHits(), 300u);
}

// The scene test (OBB pre-test, then FCL on the primitives it cannot separate) against plain FCL
// on every (robot shape, scene primitive) pair, in a cluttered scene of 25 random boxes and
// 3 cylinders, with and without a collision margin (the reference grows the robot's shapes the
// same documented way).
TEST(CollisionScene, SceneQueriesAgreeWithEveryPairInFcl) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scenario s = emptyScenario();
  for (int k = 0; k < 25; ++k) {
    BoxShape b;
    b.id = "b" + std::to_string(k);
    b.X_MapBox = Eigen::Translation3d(-1.2 + 2.4 * u(rng), -1.2 + 2.4 * u(rng), 1.6 * u(rng)) *
                 Eigen::AngleAxisd(M_PI * u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized());
    b.size = Eigen::Vector3d(0.02 + 0.2 * u(rng), 0.02 + 0.2 * u(rng), 0.02 + 0.2 * u(rng));
    s.boxes.push_back(b);
  }
  for (int k = 0; k < 3; ++k) {
    CylinderShape c;
    c.id = "c" + std::to_string(k);
    c.X_MapCylinder = Eigen::Translation3d(-1.0 + 2.0 * u(rng), -1.0 + 2.0 * u(rng), 0.8) *
                      Eigen::AngleAxisd(0.3 * u(rng), Eigen::Vector3d::UnitX());
    c.radius = 0.03 + 0.05 * u(rng);
    c.length = 0.5 + u(rng);
    s.cylinders.push_back(c);
  }
  const AllowedCollisions list = committedList();
  const robot::RobotModel& M = *fetch();
  for (const double padding : {0.0, 0.01}) {
    CollisionOptions options;
    options.padding = padding;
    CollisionScene scene(fetch(), s, list, options);
    auto scratch = scene.makeScratch();
    // Reference geometry: every scene primitive and every robot shape, grown by the padding.
    std::vector<std::pair<std::shared_ptr<fcl::CollisionGeometryd>, Eigen::Isometry3d>> prims;
    for (const BoxShape& b : s.boxes)
      prims.push_back({std::make_shared<fcl::Boxd>(b.size.x(), b.size.y(), b.size.z()), b.X_MapBox});
    for (const CylinderShape& c : s.cylinders)
      prims.push_back({std::make_shared<fcl::Cylinderd>(c.radius, c.length), c.X_MapCylinder});
    struct Shape {
      int link;
      std::shared_ptr<fcl::CollisionGeometryd> g;
      Eigen::Isometry3d X_LinkShape;
    };
    std::vector<Shape> shapes;
    for (int l = 0; l < static_cast<int>(M.links().size()); ++l)
      for (const robot::CollisionShape& c : M.links()[l].collision) {
        std::shared_ptr<fcl::CollisionGeometryd> g;
        if (c.kind == robot::CollisionShape::Kind::kBox)
          g = std::make_shared<fcl::Boxd>(c.size.x() + 2 * padding, c.size.y() + 2 * padding,
                                          c.size.z() + 2 * padding);
        else if (c.kind == robot::CollisionShape::Kind::kCylinder)
          g = std::make_shared<fcl::Cylinderd>(c.size.x() + padding, c.size.z() + 2 * padding);
        else
          g = std::make_shared<fcl::Sphered>(c.size.x() + padding);
        shapes.push_back({l, g, c.X_LinkShape});
      }
    robot::RobotData data(M);
    const Eigen::VectorXd lo = M.armLower(), hi = M.armUpper();
    int free = 0, hit = 0;
    for (int trial = 0; trial < 1500; ++trial) {
      Eigen::VectorXd q(M.armDof());
      for (int j = 0; j < q.size(); ++j) q[j] = lo[j] + (hi[j] - lo[j]) * u(rng);
      if (!selfCollidingPairs(M, q, &list).empty()) continue;  // the scene part only
      const Eigen::Isometry3d X_MapBase = planarPose(-1.0 + 2.0 * u(rng), -1.0 + 2.0 * u(rng),
                                                     2 * M_PI * u(rng));
      robot::forwardKinematics(M, data, q);
      bool expected = true;
      for (const Shape& sh : shapes) {
        const Eigen::Isometry3d X = X_MapBase * data.X_RootLink[sh.link] * sh.X_LinkShape;
        for (const auto& [g, Xp] : prims) {
          fcl::CollisionRequestd request;
          fcl::CollisionResultd result;
          if (fcl::collide(sh.g.get(), X, g.get(), Xp, request, result) > 0) expected = false;
        }
      }
      const bool got =
          scene.isCollisionFree(X_MapBase, q, ik::kNoConfigId, validity::GraspContext{}, *scratch);
      ASSERT_EQ(got, expected) << "padding " << padding << " trial " << trial;
      (got ? free : hit)++;
    }
    EXPECT_GT(free, 20) << padding;  // both outcomes occur
    EXPECT_GT(hit, 20) << padding;
  }
}

TEST(CollisionScene, BaseAgainstATable) {
  Scenario s = emptyScenario();
  Table t;
  t.id = "table";
  t.X_MapTable.translation() = Eigen::Vector3d(1.0, 0, 0.7);
  t.size = {0.6, 1.0};
  t.leg = 0;  // solid block from x = 0.7 to 1.3
  s.tables.push_back(t);
  CollisionScene scene(fetch(), s, committedList());
  auto scratch = scene.makeScratch();
  // Base radius 0.29: centre at x = 0.40 touches the block face at 0.70 only beyond 0.41.
  EXPECT_TRUE(scene.isBaseCollisionFree(planarPose(0.38, 0, 0), *scratch));
  EXPECT_FALSE(scene.isBaseCollisionFree(planarPose(0.45, 0, 0), *scratch));
  EXPECT_FALSE(scene.isBaseCollisionFree(planarPose(1.0, 0, 0), *scratch));
}

// A tray object placed exactly between the fingertips of the stretched-out arm (q = 0).
TEST(CollisionScene, TargetIsExcludedAndFingersOpen) {
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(fetch()->armDof());
  const Eigen::Isometry3d X_BaseTip = robot::tipPose(*fetch(), q);
  Scenario s = emptyScenario();
  Tray tray;
  tray.id = "tray";
  tray.size = {0.4, 0.3, 0.02};  // low walls (tops 0.01 above the floor), well below the arm
  // Tray frame 0.1 below the gripper, axes of the gripper frame (its x forward, z up at q = 0).
  tray.X_MapTray = X_BaseTip * Eigen::Translation3d(0, 0, -0.1);
  TrayObject target{
      "target", Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.1)), {0.04, 0.04, 0.04}};
  tray.objects.push_back(target);
  s.trays.push_back(tray);
  CollisionScene scene(fetch(), s, committedList());
  auto scratch = scene.makeScratch();
  const Eigen::Isometry3d X_MapBase = Eigen::Isometry3d::Identity();
  ASSERT_TRUE(scene.isBaseCollisionFree(X_MapBase, *scratch));
  validity::GraspContext closed_other;  // fingers closed (pads 0.0154 from the centre), no target
  EXPECT_FALSE(scene.isArmCollisionFree(X_MapBase, q, ik::kNoConfigId, closed_other, *scratch));
  validity::GraspContext closed_target;
  closed_target.target_object = 0;
  EXPECT_TRUE(scene.isArmCollisionFree(X_MapBase, q, ik::kNoConfigId, closed_target, *scratch));
  validity::GraspContext open_other;  // pads at +-0.03: clear of the 0.04 box
  open_other.opening_width = 0.06;
  EXPECT_TRUE(scene.isArmCollisionFree(X_MapBase, q, ik::kNoConfigId, open_other, *scratch));

  // A neighbour 0.05 m to the side (its faces at 0.03 .. 0.07) is hit by an open finger pad
  // (0.03 .. 0.0443), even when the grasp's target is excluded.
  s.trays[0].objects.push_back(
      {"neighbour", Eigen::Isometry3d(Eigen::Translation3d(0, 0.05, 0.1)), {0.04, 0.04, 0.04}});
  CollisionScene with_neighbour(fetch(), s, committedList());
  auto scratch2 = with_neighbour.makeScratch();
  validity::GraspContext open_target = open_other;
  open_target.target_object = 0;
  EXPECT_FALSE(
      with_neighbour.isArmCollisionFree(X_MapBase, q, ik::kNoConfigId, open_target, *scratch2));
  // Closed fingers (pads up to 0.0297) clear the neighbour; the target is excluded.
  EXPECT_TRUE(
      with_neighbour.isArmCollisionFree(X_MapBase, q, ik::kNoConfigId, closed_target, *scratch2));
}

// The links rigid with the tip (Fetch: wrist_roll_link, gripper_link and the fingers) are the ones
// isTipCollisionFree tests and isArmCollisionFree with tip_checked skips, whatever the order of
// the URDF's joints. Before stop 27 they were found by comparing the index of a link's first arm
// joint among all the URDF's joints with the arm's last index: Fetch had none (its tip test
// passed everything, the gripper was tested with each configuration instead), and Fetch without
// its head camera frames and bellows, whose first arm joint is the URDF's 7th, had every arm link
// "rigid with the tip", so that isArmCollisionFree with tip_checked tested no arm link at all.
TEST(CollisionScene, TheTipLinksAreTheOnesBelowTheLastArmJointWhateverTheJointOrder) {
  const std::string trimmed_urdf = test::fetchUrdfWithoutHeadFramesAndBellows();
  ASSERT_FALSE(trimmed_urdf.empty());
  const auto trimmed = robot::RobotModel::fromUrdfString(trimmed_urdf);
  ASSERT_EQ(trimmed->jointIndex("shoulder_pan_joint"), trimmed->armDof() - 1);
  const std::vector<std::string> tip_links = {"wrist_roll_link", "gripper_link",
                                              "l_gripper_finger_link", "r_gripper_finger_link"};
  for (const auto& [name, model] :
       {std::pair{"fetch.urdf", fetch()}, std::pair{"without head frames and bellows", trimmed}}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(model->armJointAbove(model->linkIndex("elbow_flex_link")), 3);
    for (const std::string& link : tip_links)
      EXPECT_EQ(model->armJointAbove(model->linkIndex(link)), model->armDof() - 1) << link;
    // The arm stretched out ahead (q = 0); boxes of 4 cm at the elbow joint and at the gripper.
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(model->armDof());
    robot::RobotData data(*model);
    robot::forwardKinematics(*model, data, q);
    const Eigen::Isometry3d X_BaseTip = robot::tipPose(*model, q);
    const auto sceneWithBoxAt = [&](const char* id, const Eigen::Vector3d& at) {
      Scenario s = emptyScenario();
      BoxShape box;
      box.id = id;
      box.X_MapBox.translation() = at;
      box.size = {0.04, 0.04, 0.04};
      s.boxes.push_back(box);
      return std::make_unique<CollisionScene>(model, s, generateAllowedCollisions(*model));
    };
    const Eigen::Isometry3d X_MapBase = Eigen::Isometry3d::Identity();
    validity::GraspContext tip_checked;
    tip_checked.tip_checked = true;
    validity::GraspContext whole;

    const auto at_elbow = sceneWithBoxAt(
        "elbow box", data.X_RootLink[model->linkIndex("elbow_flex_link")].translation());
    auto scratch = at_elbow->makeScratch();
    EXPECT_TRUE(at_elbow->isTipCollisionFree(X_MapBase, X_BaseTip, whole, *scratch));
    EXPECT_FALSE(
        at_elbow->isArmCollisionFree(X_MapBase, q, ik::kNoConfigId, tip_checked, *scratch));
    const auto elbow_contact = at_elbow->lastCollision(*scratch);
    EXPECT_TRUE(elbow_contact.has_value());
    if (elbow_contact) {
      EXPECT_FALSE(elbow_contact->self);
      EXPECT_EQ(elbow_contact->other, "elbow box");
      EXPECT_EQ(std::count(tip_links.begin(), tip_links.end(), elbow_contact->link), 0)
          << elbow_contact->link;
    }

    const auto at_gripper = sceneWithBoxAt("gripper box", X_BaseTip.translation());
    auto scratch2 = at_gripper->makeScratch();
    EXPECT_FALSE(at_gripper->isTipCollisionFree(X_MapBase, X_BaseTip, whole, *scratch2));
    const auto tip_contact = at_gripper->lastCollision(*scratch2);
    EXPECT_TRUE(tip_contact.has_value());
    if (tip_contact) {
      EXPECT_EQ(tip_contact->other, "gripper box");
      EXPECT_EQ(std::count(tip_links.begin(), tip_links.end(), tip_contact->link), 1)
          << tip_contact->link;
    }
    // The whole arm test sees the box too; with tip_checked it skips the links rigid with the tip
    // (the box is 4 cm wide at the gripper's frame, clear of the wrist flex link behind it).
    EXPECT_FALSE(at_gripper->isArmCollisionFree(X_MapBase, q, ik::kNoConfigId, whole, *scratch2));
    EXPECT_TRUE(
        at_gripper->isArmCollisionFree(X_MapBase, q, ik::kNoConfigId, tip_checked, *scratch2));
    EXPECT_FALSE(at_gripper->lastCollision(*scratch2).has_value());  // the last answer was free
  }
}

}  // namespace
}  // namespace baseplan::scene
