// Tray localisation from rendered tags with known tag-to-tray offsets and camera poses.
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/perception/tag_detector.h"
#include "baseplan/perception/tag_renderer.h"
#include "baseplan/perception/tray_localizer.h"
#include "test_utils/test_camera.h"

using namespace baseplan::perception;
using baseplan::rotationDistance;

namespace {

// VGA with a slightly longer lens than the depth camera's.
CameraIntrinsics camera() { return baseplan::test::centredCamera(640, 480, 600); }

// Two tags on the front face of a tray (tray frame: x forward into the tray, z up). Each tag frame:
// x right, y up, z out of the face (towards -x of the tray).
std::map<int, TrayTag> trayTags() {
  std::map<int, TrayTag> tags;
  for (int id : {5, 6}) {
    Eigen::Matrix3d R_TrayTag;
    R_TrayTag.col(0) = Eigen::Vector3d(0, -1, 0);  // tag x = tray -y (right when facing the tray)
    R_TrayTag.col(1) = Eigen::Vector3d(0, 0, 1);   // tag y = up
    R_TrayTag.col(2) = Eigen::Vector3d(-1, 0, 0);  // out of the front face
    Eigen::Isometry3d X_TrayTag = Eigen::Isometry3d::Identity();
    X_TrayTag.linear() = R_TrayTag;
    X_TrayTag.translation() = Eigen::Vector3d(-0.2, id == 5 ? 0.12 : -0.12, 0.05);
    tags[id] = {0.06, X_TrayTag.inverse()};
  }
  return tags;
}

}  // namespace

TEST(AverageRotations, SymmetricPairAveragesToTheMiddle) {
  const Eigen::Matrix3d A = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d B = Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d M = averageRotations({A, B});
  EXPECT_LT(rotationDistance(M, Eigen::Matrix3d::Identity()), 1e-12);
  const Eigen::Matrix3d C =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  EXPECT_LT(rotationDistance(averageRotations({C}), C), 1e-12);
  EXPECT_LT(rotationDistance(averageRotations({C, C, C}), C), 1e-12);
  EXPECT_THROW(averageRotations({}), baseplan::InputError);
}

TEST(TrayLocalizer, TwoTagsGiveTheTrayInCameraBaseAndMap) {
  const CameraIntrinsics K = camera();
  // Camera 0.9 m in front of the tray front, 0.3 m above, looking at it (optical frame).
  const Eigen::Vector3d eye(-1.1, 0.05, 0.35), target(-0.2, 0, 0.05);
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d X_TrayCamera = Eigen::Isometry3d::Identity();
  X_TrayCamera.linear() << x, y, z;
  X_TrayCamera.translation() = eye;
  const Eigen::Isometry3d X_CameraTray = X_TrayCamera.inverse();
  const auto tags = trayTags();
  std::vector<TagPlacement> placements;
  for (const auto& [id, tag] : tags)
    placements.push_back({id, tag.size, X_CameraTray * tag.X_TagTray.inverse()});
  const TagRender render = renderTags(placements, K);
  const auto detections = TagDetector().detect(render.image);
  ASSERT_EQ(detections.size(), 2u);

  const Eigen::Isometry3d X_BaseCamera =
      Eigen::Translation3d(0.1, 0.0, 1.1) * Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(-M_PI / 2 - 0.3, Eigen::Vector3d::UnitX());
  const Eigen::Isometry3d X_MapBase = baseplan::planarPose(2.0, -1.0, 0.4);
  const TrayLocalizer localizer(tags);
  const TrayLocalization loc = localizer.localize(detections, K, X_BaseCamera, X_MapBase);
  ASSERT_TRUE(loc.ok()) << loc.message;
  EXPECT_EQ(loc.tag_poses.size(), 2u);
  EXPECT_LT((loc.X_CameraTray.translation() - X_CameraTray.translation()).norm(), 0.005);
  EXPECT_LT(rotationDistance(loc.X_CameraTray.linear(), X_CameraTray.linear()), 0.5 * M_PI / 180);
  const Eigen::Isometry3d X_MapTray = X_MapBase * X_BaseCamera * X_CameraTray;
  EXPECT_LT((loc.X_MapTray.translation() - X_MapTray.translation()).norm(), 0.006);
  EXPECT_LT(rotationDistance(loc.X_MapTray.linear(), X_MapTray.linear()), 0.5 * M_PI / 180);
  EXPECT_TRUE(loc.X_BaseTray.isApprox(X_BaseCamera * loc.X_CameraTray, 1e-12));
  EXPECT_LT(loc.max_position_spread, 0.01);
  // Given the image, each tag pose is also refined on its pixels (tag_image_refine.h).
  const TrayLocalization fine =
      localizer.localize(detections, K, X_BaseCamera, X_MapBase, render.image);
  ASSERT_TRUE(fine.ok()) << fine.message;
  for (const TagPose& p : fine.tag_poses) {
    EXPECT_TRUE(p.image_used);
    EXPECT_TRUE(p.image.ok()) << p.image.message;
  }
  const double corner_dp = (loc.X_CameraTray.translation() - X_CameraTray.translation()).norm();
  const double corner_da = rotationDistance(loc.X_CameraTray.linear(), X_CameraTray.linear());
  const double fine_dp = (fine.X_CameraTray.translation() - X_CameraTray.translation()).norm();
  const double fine_da = rotationDistance(fine.X_CameraTray.linear(), X_CameraTray.linear());
  std::printf("tray from 2 tags: corners %.2f mm %.3f deg, refined on the image %.2f mm %.3f deg\n",
              1000 * corner_dp, corner_da * 180 / M_PI, 1000 * fine_dp, fine_da * 180 / M_PI);
  EXPECT_LT(fine_dp, 0.002);
  EXPECT_LT(fine_da, 0.2 * M_PI / 180);
  // One tag alone also localises the tray.
  const TrayLocalization one = localizer.localize({detections[0]}, K, X_BaseCamera, X_MapBase);
  ASSERT_TRUE(one.ok());
  EXPECT_LT((one.X_CameraTray.translation() - X_CameraTray.translation()).norm(), 0.01);
}

TEST(TrayLocalizer, StatusWithoutUsableTags) {
  const CameraIntrinsics K = camera();
  const TrayLocalizer localizer(trayTags());
  const auto blank = TagDetector().detect(cv::Mat(480, 640, CV_8UC1, cv::Scalar(90)));
  const TrayLocalization none = localizer.localize(blank, K, Eigen::Isometry3d::Identity());
  EXPECT_EQ(none.status, TrayLocalization::Status::NoTagFound);
  EXPECT_FALSE(none.message.empty());
  TagPlacement other;
  other.id = 42;
  other.X_CameraTag =
      Eigen::Translation3d(0, 0, 0.8) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  const auto found = TagDetector().detect(renderTags({other}, K).image);
  ASSERT_EQ(found.size(), 1u);
  const TrayLocalization unknown = localizer.localize(found, K, Eigen::Isometry3d::Identity());
  EXPECT_EQ(unknown.status, TrayLocalization::Status::UnknownTagId);
  ASSERT_EQ(unknown.unknown_ids.size(), 1u);
  EXPECT_EQ(unknown.unknown_ids[0], 42);
  EXPECT_NE(unknown.message.find("42"), std::string::npos);
  // A detection of the tray's tag whose four corners coincide (a degenerate quadrilateral: no
  // pose) is skipped with its reason, not thrown: alone it leaves no usable pose...
  TagDetection degenerate;
  degenerate.id = 5;
  degenerate.corners.fill(Eigen::Vector2d(320, 240));
  degenerate.centre = Eigen::Vector2d(320, 240);
  TrayLocalization bad;
  ASSERT_NO_THROW(bad = localizer.localize({degenerate}, K, Eigen::Isometry3d::Identity()));
  EXPECT_EQ(bad.status, TrayLocalization::Status::NoUsablePose);
  EXPECT_EQ(bad.unusable_ids, std::vector<int>{5});
  EXPECT_EQ(bad.message.rfind("no usable pose of the tray's tags (tag 5: ", 0), 0u) << bad.message;
  EXPECT_STREQ(toString(bad.status), "no_usable_pose");
  // ...and beside a good detection of the tray's other tag, the tray is localised from that one.
  TagPlacement six;
  six.id = 6;
  six.X_CameraTag = other.X_CameraTag;
  const auto good = TagDetector().detect(renderTags({six}, K).image);
  ASSERT_EQ(good.size(), 1u);
  const TrayLocalization mixed =
      localizer.localize({degenerate, good[0]}, K, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(mixed.ok()) << mixed.message;
  EXPECT_EQ(mixed.tag_poses.size(), 1u);
  EXPECT_NE(mixed.message.find("; skipped tag 5: "), std::string::npos) << mixed.message;
  EXPECT_THROW(TrayLocalizer({}), baseplan::InputError);
  EXPECT_THROW(TrayLocalizer({{1, TrayTag{0.0, Eigen::Isometry3d::Identity()}}}),
               baseplan::InputError);
}
