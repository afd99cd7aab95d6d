#include <gtest/gtest.h>

#include <random>

#include "baseplan/common/pose.h"

namespace baseplan {
namespace {

TEST(Pose, RpyMatchesHandDerivedRotations) {
  // Yaw of +90 deg maps x to y; pitch of +90 deg maps x to -z; roll of +90 deg maps y to z.
  EXPECT_TRUE(rotationFromRpy(0, 0, M_PI / 2).isApprox(
      (Eigen::Matrix3d() << 0, -1, 0, 1, 0, 0, 0, 0, 1).finished(), 1e-12));
  EXPECT_TRUE((rotationFromRpy(0, M_PI / 2, 0) * Eigen::Vector3d::UnitX())
                  .isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE((rotationFromRpy(M_PI / 2, 0, 0) * Eigen::Vector3d::UnitY())
                  .isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(Pose, RoundTripOverRandomPoses) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), half(-M_PI / 2 + 1e-3, M_PI / 2 - 1e-3);
  for (int i = 0; i < 1000; ++i) {
    const Pose6 p{0.1 * i, -0.2, 0.3, angle(rng), half(rng), angle(rng)};
    const Pose6 q = fromIsometry(toIsometry(p));
    EXPECT_NEAR(q.x, p.x, 1e-12);
    EXPECT_NEAR(wrapAngle(q.roll - p.roll), 0.0, 1e-9);
    EXPECT_NEAR(q.pitch, p.pitch, 1e-9);
    EXPECT_NEAR(wrapAngle(q.yaw - p.yaw), 0.0, 1e-9);
  }
}

TEST(Pose, GimbalLockStillReproducesTheRotation) {
  const Eigen::Matrix3d R = rotationFromRpy(0.3, M_PI / 2, -0.4);
  const Eigen::Vector3d rpy = rpyFromRotation(R);
  EXPECT_LT(rotationDistance(rotationFromRpy(rpy[0], rpy[1], rpy[2]), R), 1e-6);
}

TEST(Pose, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-3 * M_PI / 2), M_PI / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(0.25), 0.25, 1e-15);
}

}  // namespace
}  // namespace baseplan
