// AnalyticIk: structure detection on Fetch and on altered URDFs, FK round trips (every returned
// solution reproduces the target, the configuration the target came from is among them), against
// the reachability database's stored configurations, the necessary condition and the reach bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/ik/analytic_ik.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/robot/kinematics.h"
#include "ik_test_helpers.h"
#include "test_utils/fetch_model.h"

namespace baseplan::ik {
namespace {

using ::baseplan::test::fetchUrdfText;

// Largest joint difference (continuous joints modulo 2 pi).
double jointDistance(const robot::RobotModel& model, const Eigen::VectorXd& a,
                     const Eigen::VectorXd& b) {
  double d = 0;
  for (int i = 0; i < a.size(); ++i) {
    const double di =
        model.armJointIsContinuous(i) ? std::remainder(a[i] - b[i], 2 * M_PI) : a[i] - b[i];
    d = std::max(d, std::abs(di));
  }
  return d;
}

TEST(AnalyticIk, DetectsFetchsShoulderElbowAndWrist) {
  const auto model = test::fetchModel();
  const AnalyticStructure s = detectAnalyticStructure(model->armChain());
  ASSERT_TRUE(s.ok) << s.why;
  EXPECT_EQ(s.free_joint, 0);
  EXPECT_EQ(s.core, 1);
  // By hand from the URDF (torso at 0): base_link -> torso_lift (-0.086875, 0, 0.37743) ->
  // shoulder_pan (+0.119525, 0, 0.34858) -> shoulder_lift (+0.117, 0, 0.06): S; then along x
  // 0.219 + 0.133 + 0.197 + 0.1245 to wrist_flex: W.
  const Eigen::Vector3d S(-0.086875 + 0.119525 + 0.117, 0, 0.37743 + 0.34858 + 0.06);
  EXPECT_LT((s.S - S).norm(), 1e-9);
  EXPECT_LT((s.W - (S + Eigen::Vector3d(0.219 + 0.133 + 0.197 + 0.1245, 0, 0))).norm(), 1e-9);
  // The same points by FK of the model at a random configuration: S is the shoulder_lift joint's
  // origin, W the wrist_flex joint's.
  std::mt19937_64 rng(3);
  robot::RobotData data(*model);
  const AnalyticIk ik(model);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = test::randomConfiguration(*model, rng);
    robot::forwardKinematics(*model, data, q);
    const Eigen::Isometry3d tip = robot::tipPose(*model, q);
    const Eigen::Vector3d W_fk = data.X_RootJoint[model->jointIndex("wrist_flex_joint")].translation();
    // W moves rigidly with the tip.
    const Eigen::Vector3d W_tip = robot::tipPose(*model, Eigen::VectorXd::Zero(7)).inverse() * s.W;
    EXPECT_LT((tip * W_tip - W_fk).norm(), 1e-9);
  }
}

TEST(AnalyticIk, SaysWhyAChainHasNoClosedForm) {
  const std::string urdf = fetchUrdfText();
  // Wrist roll moved off the forearm line by 1 cm: the wrist is no longer spherical.
  {
    const std::string moved = ::baseplan::test::fetchUrdfWithWristMoved();
    ASSERT_FALSE(moved.empty());
    const auto model = robot::RobotModel::fromUrdfString(moved, {}, "moved_wrist.urdf");
    const AnalyticStructure s = detectAnalyticStructure(model->armChain());
    EXPECT_FALSE(s.ok);
    EXPECT_NE(s.why.find("spherical wrist"), std::string::npos) << s.why;
    EXPECT_THROW(AnalyticIk{model}, InputError);
  }
  // Upper-arm roll moved up by 2 cm: the shoulder axes no longer meet.
  {
    const std::string moved = std::regex_replace(
        urdf, std::regex(R"((<joint name="upperarm_roll_joint"[\s\S]*?<origin xyz=")0\.219 0 0)"),
        "$010.219 0 0.02");
    ASSERT_NE(moved, urdf);
    const auto model = robot::RobotModel::fromUrdfString(moved, {}, "moved_shoulder.urdf");
    const AnalyticStructure s = detectAnalyticStructure(model->armChain());
    EXPECT_FALSE(s.ok);
    EXPECT_NE(s.why.find("do not meet"), std::string::npos) << s.why;
  }
  // Shorter chains: to the forearm roll link 5 joints; to the wrist flex link 6, whose first two
  // axes (shoulder pan and lift) pass 0.117 m apart.
  {
    robot::RobotModelOptions o;
    o.tip_link = "forearm_roll_link";
    const auto model = robot::RobotModel::fromUrdfString(urdf, o, "short.urdf");
    const AnalyticStructure s = detectAnalyticStructure(model->armChain());
    EXPECT_FALSE(s.ok);
    EXPECT_NE(s.why.find("expected 6 or 7 arm joints, got 5"), std::string::npos) << s.why;
    o.tip_link = "wrist_flex_link";
    const AnalyticStructure s6 =
        detectAnalyticStructure(robot::RobotModel::fromUrdfString(urdf, o, "six.urdf")->armChain());
    EXPECT_FALSE(s6.ok);
    EXPECT_NE(s6.why.find("arm joint 0 and arm joint 1 do not meet (they pass 0.117000 m apart)"),
              std::string::npos)
        << s6.why;
  }
}

TEST(AnalyticIk, EverySolutionReproducesTheTargetAndTheSourceConfigurationIsAmongThem) {
  const auto model = test::fetchModel();
  const AnalyticIk ik(model);
  std::mt19937_64 rng(7);
  AnalyticSolutions solutions;
  int found_source = 0, total = 0, max_count = 0;
  const int trials = 3000;
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::VectorXd q = test::randomConfiguration(*model, rng);
    const Eigen::Isometry3d target = robot::tipPose(*model, q);
    ASSERT_TRUE(ik.mayHaveCandidates(target));
    ik.solveAt(target, q[0], solutions);
    bool source = false;
    for (int k = 0; k < solutions.count; ++k) {
      const Eigen::VectorXd s = solutions.q[k];
      const Eigen::Isometry3d X = robot::tipPose(*model, s);
      ASSERT_LT((X.translation() - target.translation()).norm(), 1e-6);
      ASSERT_LT(Eigen::AngleAxisd(X.linear().transpose() * target.linear()).angle(), 1e-6);
      EXPECT_NEAR(s[0], q[0], 1e-12);  // the free joint as given
      for (int i = 0; i < 7; ++i) {
        EXPECT_GE(s[i], model->armLower()[i] - 1e-12);
        EXPECT_LE(s[i], model->armUpper()[i] + 1e-12);
      }
      for (int j = 0; j < k; ++j)  // distinct branches
        EXPECT_GT(jointDistance(*model, s, solutions.q[j]), 1e-6);
      source = source || jointDistance(*model, s, q) < 1e-6;
    }
    found_source += source;
    total += solutions.count;
    max_count = std::max(max_count, solutions.count);
  }
  // Random configurations are almost never singular: the source must be found every time but for
  // at most 0.1 %.
  EXPECT_GE(found_source, trials - trials / 1000);
  EXPECT_LE(max_count, 8);  // 2 elbow x 2 shoulder x 2 wrist; Fetch's limits are within 2 pi
  EXPECT_GT(total, 2 * trials);  // several branches per pose on average
}

TEST(AnalyticIk, FindsTheDatabasesConfigurations) {
  const auto model = test::fetchModel();
  reach::DbBuildOptions options;
  options.joint_step = 0.8;
  options.voxels.xyz_resolution = 0.2;
  options.voxels.rpy_resolution = 0.5;
  const auto db = reach::ReachabilityDb::build(model, options);
  const AnalyticIk ik(model);
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<std::uint64_t> pick(0, db->jointGrid().size() - 1);
  AnalyticSolutions solutions;
  int tested = 0, found = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::VectorXd q = db->configuration(static_cast<reach::ConfigIndex>(pick(rng)));
    const Eigen::Isometry3d target = robot::tipPose(*model, q);
    // Only configurations the database stores (a tip pose inside its voxel grid).
    bool stored = false;
    for (reach::ConfigIndex c : db->query(target))
      stored = stored || jointDistance(*model, db->configuration(c), q) < 1e-9;
    if (!stored) continue;
    ++tested;
    ik.solveAt(target, q[0], solutions);
    for (int k = 0; k < solutions.count; ++k)
      if (jointDistance(*model, solutions.q[k], q) < 1e-6) {
        ++found;
        break;
      }
  }
  ASSERT_GT(tested, 500);
  // Grid configurations include exact singularities (elbow or wrist flex at 0, where the roll
  // joints' split is arbitrary): a solution then reproduces the pose but not the same split.
  // Every pose must still be solved.
  EXPECT_GE(found, tested * 0.9);
  int solved = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::VectorXd q = db->configuration(static_cast<reach::ConfigIndex>(pick(rng)));
    solved += ik.solveAt(robot::tipPose(*model, q), q[0], solutions) > 0;
  }
  EXPECT_EQ(solved, 300);
}

TEST(AnalyticIk, SweepVisitsAllFreeJointSamplesAndSolveNearStaysOnTheBranch) {
  const auto model = test::fetchModel();
  AnalyticIkOptions options;
  options.free_joint_step = 0.1;
  const AnalyticIk ik(model, options);
  // A target straight ahead within easy reach: the elbow spans |W - S| for every pan value, so
  // the two windows either side of the pan pointing at the target (0) are [-1.6056, 0] and
  // [0, 1.6056]. Visited: every regular sample of [-1.6056, 1.6056] in steps of 0.1 (33), the
  // windows' midpoints (2) and their ends not already among them (0 and 1.6056), the pan value 0
  // first.
  Eigen::Isometry3d ahead = Eigen::Isometry3d::Identity();
  ahead.translation() = Eigen::Vector3d(0.9, 0.0, 0.8);
  const std::vector<double> samples = ik.freeJointSamples(ahead);
  EXPECT_EQ(samples.size(), 37u);
  EXPECT_NEAR(samples.front(), 0.0, 1e-12);
  EXPECT_NE(std::find_if(samples.begin(), samples.end(),
                         [](double v) { return std::abs(v - 1.6056) < 1e-12; }),
            samples.end());
  std::mt19937_64 rng(9);
  int with_candidates = 0;
  const int trials = 400;
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::VectorXd q = test::randomConfiguration(*model, rng);
    const Eigen::Isometry3d target = robot::tipPose(*model, q);
    int visited = 0;
    bool near_source = false;
    ik.forEachCandidate(target, [&](const Eigen::VectorXd& s, std::uint32_t id) {
      EXPECT_EQ(id, kNoConfigId);
      ++visited;
      near_source = near_source || jointDistance(*model, s, q) < 0.2;
      return false;
    });
    with_candidates += visited > 0;
    // Moving the target 2 cm: solveNear from the source lands on its branch, exactly.
    Eigen::Isometry3d moved = target;
    moved.translation() += Eigen::Vector3d(0.02, -0.01, 0.0);
    Eigen::VectorXd s;
    if (ik.solveNear(moved, q, s)) {
      const Eigen::Isometry3d X = robot::tipPose(*model, s);
      EXPECT_LT((X.translation() - moved.translation()).norm(), 6e-4);
      // The same branch, or damped least squares' nearest solution from the seed.
      EXPECT_LT(jointDistance(*model, s, q), 1.5);
    }
  }
  std::printf("sweep at 0.1 rad: candidates for %d of %d reachable targets\n", with_candidates,
              trials);
  EXPECT_GE(with_candidates, trials * 0.97);
}

TEST(AnalyticIk, NecessaryConditionAndReachBound) {
  const auto model = test::fetchModel();
  AnalyticIkOptions exact_only;
  exact_only.reach_position_tolerance = exact_only.reach_orientation_tolerance = 0;
  const AnalyticIk ik(model, exact_only);
  std::mt19937_64 rng(12);
  double max_seen = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Eigen::VectorXd q = test::randomConfiguration(*model, rng);
    const Eigen::Isometry3d target = robot::tipPose(*model, q);
    max_seen = std::max(max_seen, target.translation().head<2>().norm());
  }
  EXPECT_GE(ik.maxHorizontalReach(), max_seen);
  // By hand: pan axis 0.03265 m ahead of base_link, shoulder 0.117 m from it, S to W at most
  // 0.352 + 0.3215 m, W to the tip 0.1385 + 0.16645 m.
  EXPECT_NEAR(ik.maxHorizontalReach(), 0.03265 + 0.117 + 0.352 + 0.3215 + 0.1385 + 0.16645, 1e-6);
  // With the default grasp tolerance the wrist point may move 0.5 mm, plus 5 mrad times W's
  // distance from the tip (0.1385 + 0.16645 m, straight at q = 0), beyond.
  EXPECT_NEAR(
      AnalyticIk(model).maxHorizontalReach(),
      0.03265 + 0.117 + 0.352 + 0.3215 + 0.1385 + 0.16645 + 5e-4 + 5e-3 * (0.1385 + 0.16645), 1e-6);
  // Far away: no candidates.
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.5, 0, 1.0);
  EXPECT_FALSE(ik.mayHaveCandidates(far));
  int visited = 0;
  ik.forEachCandidate(far, [&](const Eigen::VectorXd&, std::uint32_t) { return ++visited, false; });
  EXPECT_EQ(visited, 0);
}

// The grasp tolerance at the reach limit. A target is made just out of reach by hand: from a
// configuration with the elbow straight (|W - S| at its largest) or at its limit (at its smallest),
// the tip is translated by eps along S -> W (away from S, or towards it), which moves W by eps
// along that line. At the configuration's free-joint value:
//   - eps under the position tolerance: solutions whose tip is eps from the target (the
//     translation back), orientation exact; none with the tolerance at 0, 0;
//   - eps over the position tolerance, the wrist bent so that a turn about the tip moves W along
//     S -> W: solutions within both tolerances, with a turn;
//   - eps over what both can move W: none.
// Within reach the tolerance changes nothing.
TEST(AnalyticIk, GraspToleranceAtTheReachLimit) {
  const auto model = test::fetchModel();
  const AnalyticIk tolerant(model);  // defaults: 0.5 mm, 5 mrad
  AnalyticIkOptions exact_options;
  exact_options.reach_position_tolerance = exact_options.reach_orientation_tolerance = 0;
  const AnalyticIk exact(model, exact_options);
  const int lift = model->jointIndex("shoulder_lift_joint"),
            wrist = model->jointIndex("wrist_flex_joint");
  robot::RobotData data(*model);
  struct Case {
    const char* what;
    double elbow;  // elbow_flex [rad]
    double eps;    // W moved along S -> W by this [m] (negative: towards S)
    int expect;    // 0: no solution, 1: translation only, 2: with a turn
  };
  const double elbow_upper = model->armChain().joints()[3].upper;
  const Case cases[] = {
      {"straight, 0.3 mm beyond", 0.0, 3e-4, 1},
      {"straight, 1.5 mm beyond", 0.0, 1.5e-3, 2},
      {"straight, 3 mm beyond", 0.0, 3e-3, 0},
      {"folded at the limit, 0.3 mm too near", elbow_upper, -3e-4, 1},
      {"folded at the limit, 3 mm too near", elbow_upper, -3e-3, 0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    // Upper arm level, wrist bent 90 degrees: W - tip is then at right angles to S -> W.
    Eigen::VectorXd q(7);
    q << 0.3, 0.2, 0.4, c.elbow, -0.5, M_PI / 2, 0.7;
    robot::forwardKinematics(*model, data, q);
    const Eigen::Vector3d S = data.X_RootJoint[lift].translation();
    const Eigen::Vector3d W = data.X_RootJoint[wrist].translation();
    Eigen::Isometry3d target = robot::tipPose(*model, q);
    target.translation() += c.eps * (W - S).normalized();
    AnalyticSolutions with, without;
    tolerant.solveAt(target, q[0], with);
    exact.solveAt(target, q[0], without);
    EXPECT_EQ(without.count, 0);
    if (c.expect == 0) {
      EXPECT_EQ(with.count, 0);
      continue;
    }
    ASSERT_GT(with.count, 0);
    for (int k = 0; k < with.count; ++k) {
      const Eigen::VectorXd qk = with.q[k];
      const Eigen::Isometry3d X = robot::tipPose(*model, qk);
      const double dp = (X.translation() - target.translation()).norm();
      const double dr = Eigen::AngleAxisd(target.linear().transpose() * X.linear()).angle();
      EXPECT_LE(dp, 5e-4 + 1e-6);
      EXPECT_LE(dr, 5e-3 + 1e-6);
      if (c.expect == 1) {
        EXPECT_NEAR(dp, std::abs(c.eps), 1e-6);
        EXPECT_LT(dr, 1e-6);
      } else {
        EXPECT_NEAR(dp, 5e-4, 1e-6);  // the whole translation, then the turn
        EXPECT_GT(dr, 1e-3);
      }
      for (int i = 0; i < 7; ++i)
        if (!model->armChain().joints()[i].continuous) {
          EXPECT_GE(qk[i], model->armChain().joints()[i].lower);
          EXPECT_LE(qk[i], model->armChain().joints()[i].upper);
        }
    }
    // The continuation step reaches the same answer from the configuration.
    Eigen::VectorXd near;
    EXPECT_TRUE(tolerant.solveBranchNear(target, q, near));
    EXPECT_FALSE(exact.solveBranchNear(target, q, near));
    EXPECT_TRUE(tolerant.mayHaveCandidates(target));
  }
  // Within reach: the same solutions, exact.
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = test::randomConfiguration(*model, rng);
    const Eigen::Isometry3d target = robot::tipPose(*model, q);
    AnalyticSolutions with, without;
    tolerant.solveAt(target, q[0], with);
    exact.solveAt(target, q[0], without);
    ASSERT_EQ(with.count, without.count);
    for (int k = 0; k < with.count; ++k) EXPECT_LT((with.q[k] - without.q[k]).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace baseplan::ik
