// Forward kinematics against hand-derived poses, and the Jacobian against finite differences.

#include <gtest/gtest.h>

#include <random>

#include "baseplan/common/pose.h"
#include "baseplan/robot/kinematics.h"
#include "test_utils/test_paths.h"

namespace baseplan::robot {
namespace {

std::shared_ptr<const RobotModel> loadFetch(double torso = 0.0) {
  RobotModelOptions options;
  options.fixed_joint_values["torso_lift_joint"] = torso;
  return RobotModel::fromUrdfFile(test::sourcePath("data/robots/fetch/fetch.urdf"), options);
}

Eigen::VectorXd randomConfiguration(const RobotModel& model, std::mt19937& rng) {
  Eigen::VectorXd q(model.armDof());
  const Eigen::VectorXd lo = model.armLower(), hi = model.armUpper();
  for (int i = 0; i < q.size(); ++i)
    q[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
  return q;
}

TEST(Kinematics, ZeroPoseMatchesHandDerivedValues) {
  // Sum of the joint origins (fetch_kinematics.md): x = -0.086875 + 0.119525 + 0.117 + 0.219 +
  // 0.133
  // + 0.197 + 0.1245 + 0.1385 + 0.16645 = 1.128100, z = 0.37743 + 0.34858 + 0.06 = 0.786010.
  const auto model = loadFetch();
  RobotData data(*model);
  forwardKinematics(*model, data, Eigen::VectorXd::Zero(7));
  const Eigen::Isometry3d X = data.X_RootLink[model->tipLink()];
  EXPECT_TRUE(X.translation().isApprox(Eigen::Vector3d(1.1281, 0, 0.78601), 1e-9))
      << X.translation().transpose();
  EXPECT_TRUE(X.linear().isIdentity(1e-12));
  // The shoulder lift axis at (0.150, 0, 0.786).
  const Eigen::Vector3d shoulder =
      data.X_RootLink[model->linkIndex("shoulder_lift_link")].translation();
  EXPECT_TRUE(shoulder.isApprox(Eigen::Vector3d(0.14965, 0, 0.78601), 1e-9));
  // The torso raises everything above it.
  const auto raised = loadFetch(0.3);
  EXPECT_NEAR((tipPose(*raised, Eigen::VectorXd::Zero(7)).translation() - X.translation()).z(), 0.3,
              1e-12);
}

TEST(Kinematics, QuarterTurnsMatchHandDerivedValues) {
  const auto model = loadFetch();
  // Shoulder pan +90 deg: the straight arm points along +y, starting from the pan axis.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[0] = M_PI / 2;
  const Eigen::Vector3d pan_axis(-0.086875 + 0.119525, 0, 0);
  const double arm = 0.117 + 0.219 + 0.133 + 0.197 + 0.1245 + 0.1385 + 0.16645;
  EXPECT_TRUE(
      tipPose(*model, q).translation().isApprox(pan_axis + Eigen::Vector3d(0, arm, 0.78601), 1e-9));
  // Elbow flex +90 deg (axis y): the forearm points down (-z) from the elbow.
  q.setZero();
  q[3] = M_PI / 2;
  const double elbow_x = -0.086875 + 0.119525 + 0.117 + 0.219 + 0.133;
  const double forearm = 0.197 + 0.1245 + 0.1385 + 0.16645;
  EXPECT_TRUE(tipPose(*model, q).translation().isApprox(
      Eigen::Vector3d(elbow_x, 0, 0.78601 - forearm), 1e-9));
}

TEST(Kinematics, TipPoseEqualsFullForwardKinematics) {
  const auto model = loadFetch(0.1);
  RobotData data(*model);
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    const Eigen::VectorXd q = randomConfiguration(*model, rng);
    forwardKinematics(*model, data, q);
    EXPECT_TRUE(tipPose(*model, q).isApprox(data.X_RootLink[model->tipLink()], 1e-12));
  }
}

// The arm-only update after a full FK at another configuration gives every link's pose of a full
// FK at the new one (the links off the arm keep theirs, which do not depend on q).
TEST(Kinematics, ArmOnlyUpdateEqualsFullForwardKinematics) {
  const auto model = loadFetch(0.2);
  RobotData full(*model), updated(*model);
  std::mt19937 rng(5);
  forwardKinematics(*model, updated, randomConfiguration(*model, rng));
  int moving = 0;
  for (int l = 0; l < static_cast<int>(model->links().size()); ++l)
    moving += model->armJointAbove(l) >= 0;
  ASSERT_GT(moving, 5);  // the arm's links
  ASSERT_LT(moving, static_cast<int>(model->links().size()));  // and fixed ones (base, torso, head)
  for (int i = 0; i < 100; ++i) {
    const Eigen::VectorXd q = randomConfiguration(*model, rng);
    forwardKinematics(*model, full, q);
    forwardKinematicsArm(*model, updated, q);
    for (size_t l = 0; l < model->links().size(); ++l)
      ASSERT_TRUE(updated.X_RootLink[l].isApprox(full.X_RootLink[l], 1e-12)) << "link " << l;
  }
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  const auto model = loadFetch();
  std::mt19937 rng(11);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(*model, rng);
    const auto J = tipJacobian(*model, q);
    for (int i = 0; i < model->armDof(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d Xp = tipPose(*model, qp), Xm = tipPose(*model, qm);
      const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
      // Angular velocity from the rotation difference, in the root frame.
      const Eigen::AngleAxisd d(Xp.linear() * Xm.linear().transpose());
      const Eigen::Vector3d w = d.axis() * d.angle() / (2 * h);
      EXPECT_TRUE(J.col(i).head<3>().isApprox(v, 1e-5) || (J.col(i).head<3>() - v).norm() < 1e-7)
          << "joint " << i << " linear: " << J.col(i).head<3>().transpose() << " vs "
          << v.transpose();
      EXPECT_LT((J.col(i).tail<3>() - w).norm(), 1e-6) << "joint " << i << " angular";
    }
  }
}

}  // namespace
}  // namespace baseplan::robot
