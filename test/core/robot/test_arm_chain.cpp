// ArmChain (the one flattened arm chain: tipPose, the database build and every IK evaluate it)
// against the robot model's full link-by-link forward kinematics (forwardKinematics, which walks
// every joint of the URDF tree, held joints included) and against finite differences of it.
#include <gtest/gtest.h>

#include <random>

#include "baseplan/robot/arm_chain.h"
#include "baseplan/ik/ceres_refine.h"
#include "baseplan/robot/kinematics.h"
#include "../ik/ik_test_helpers.h"

namespace baseplan::robot {
namespace {

using ik::test::fetchModel;
using ik::test::randomConfiguration;

// Tip pose by the full link-by-link FK (independent of ArmChain).
Eigen::Isometry3d linkFkTip(const RobotModel& model, const Eigen::VectorXd& q) {
  RobotData data(model);
  forwardKinematics(model, data, q);
  return data.X_RootLink[model.tipLink()];
}

TEST(ArmChain, StructureOfFetchArm) {
  const auto model = fetchModel();
  const ArmChain chain(*model);
  ASSERT_EQ(chain.dof(), 7);
  // Fetch: shoulder_pan, shoulder_lift, upperarm_roll (cont), elbow_flex, forearm_roll (cont),
  // wrist_flex, wrist_roll (cont).
  const bool continuous[7] = {false, false, true, false, true, false, true};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(chain.joints()[i].continuous, continuous[i]) << i;
    EXPECT_FALSE(chain.joints()[i].prismatic) << i;
    EXPECT_DOUBLE_EQ(chain.joints()[i].lower, model->armLower()[i]);
    EXPECT_DOUBLE_EQ(chain.joints()[i].upper, model->armUpper()[i]);
  }
}

TEST(ArmChain, ZeroPoseHandDerived) {
  // Hand-derived from the Fetch joint table: with torso 0 and all arm joints 0 the gripper_link
  // origin is at (1.128, 0, 0.786) in base_link (issue 2).
  const ArmChain chain(*fetchModel());
  const Eigen::Isometry3d X = chain.tipPose(Eigen::VectorXd::Zero(7));
  EXPECT_NEAR(X.translation().x(), 1.128, 1e-3);
  EXPECT_NEAR(X.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(X.translation().z(), 0.786, 1e-3);
  EXPECT_LT((X.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-9);
}

TEST(ArmChain, TipPoseEqualsLinkByLinkFk) {
  const auto model = fetchModel();
  const ArmChain chain(*model);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 300; ++k) {
    const Eigen::VectorXd q = randomConfiguration(*model, rng);
    const Eigen::Isometry3d A = chain.tipPose(q);
    const Eigen::Isometry3d B = linkFkTip(*model, q);
    ASSERT_LT((A.matrix() - B.matrix()).cwiseAbs().maxCoeff(), 1e-12) << "sample " << k;
    // robot::tipPose is the chain's (one FK path).
    ASSERT_EQ((robot::tipPose(*model, q).matrix() - A.matrix()).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(ArmChain, JacobianEqualsFiniteDifferencesOfLinkByLinkFk) {
  const auto model = fetchModel();
  const ArmChain chain(*model);
  std::mt19937_64 rng(11);
  const double h = 1e-6;
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = randomConfiguration(*model, rng);
    Eigen::Isometry3d X;
    Eigen::Matrix<double, 6, Eigen::Dynamic> J;
    chain.tipPoseAndJacobian(q, X, J);
    EXPECT_LT((X.matrix() - linkFkTip(*model, q).matrix()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((J - robot::tipJacobian(*model, q)).cwiseAbs().maxCoeff(), 1e-12);
    // Central differences of the link-by-link FK: linear velocity, and the spatial angular
    // velocity log(R(q + h) R(q - h)^T) / 2h.
    for (int i = 0; i < 7; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d Xp = linkFkTip(*model, qp), Xm = linkFkTip(*model, qm);
      const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
      const Eigen::Vector3d w = ik::rotationLog(Xp.linear() * Xm.linear().transpose()) / (2 * h);
      EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-6) << "sample " << k << " joint " << i;
      EXPECT_LT((J.col(i).tail<3>() - w).norm(), 1e-6) << "sample " << k << " joint " << i;
    }
  }
}

}  // namespace
}  // namespace baseplan::robot
