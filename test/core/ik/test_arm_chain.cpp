// ArmChain (the flattened arm used by refinement and KDL) against the robot model's own kinematics
// and against finite differences.
#include <gtest/gtest.h>

#include <random>

#include "baseplan/ik/arm_chain.h"
#include "baseplan/ik/ik_refine.h"
#include "baseplan/robot/kinematics.h"
#include "ik_test_helpers.h"

namespace baseplan::ik {
namespace {

using test::fetchModel;
using test::randomConfiguration;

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

TEST(ArmChain, TipPoseEqualsRobotTipPose) {
  const auto model = fetchModel();
  const ArmChain chain(*model);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 300; ++k) {
    const Eigen::VectorXd q = randomConfiguration(*model, rng);
    const Eigen::Isometry3d A = chain.tipPose(q);
    const Eigen::Isometry3d B = robot::tipPose(*model, q);
    ASSERT_LT((A.matrix() - B.matrix()).cwiseAbs().maxCoeff(), 1e-12) << "sample " << k;
  }
}

TEST(ArmChain, JacobianEqualsRobotJacobianAndFiniteDifferences) {
  const auto model = fetchModel();
  const ArmChain chain(*model);
  std::mt19937_64 rng(11);
  const double h = 1e-6;
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = randomConfiguration(*model, rng);
    Eigen::Isometry3d X;
    Eigen::Matrix<double, 6, Eigen::Dynamic> J;
    chain.tipPoseAndJacobian(q, X, J);
    EXPECT_LT((X.matrix() - robot::tipPose(*model, q).matrix()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((J - robot::tipJacobian(*model, q)).cwiseAbs().maxCoeff(), 1e-12);
    // Central differences of the robot model's FK: linear velocity, and the spatial angular
    // velocity log(R(q + h) R(q - h)^T) / 2h.
    for (int i = 0; i < 7; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d Xp = robot::tipPose(*model, qp), Xm = robot::tipPose(*model, qm);
      const Eigen::Vector3d v = (Xp.translation() - Xm.translation()) / (2 * h);
      const Eigen::Vector3d w = rotationLog(Xp.linear() * Xm.linear().transpose()) / (2 * h);
      EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-6) << "sample " << k << " joint " << i;
      EXPECT_LT((J.col(i).tail<3>() - w).norm(), 1e-6) << "sample " << k << " joint " << i;
    }
  }
}

}  // namespace
}  // namespace baseplan::ik
