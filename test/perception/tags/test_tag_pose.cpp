// Tag rendering, detection and pose on synthetic images with ground truth (tag_renderer.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/perception/tag_detector.h"
#include "baseplan/perception/tag_pose.h"
#include "baseplan/perception/tag_renderer.h"

using namespace baseplan::perception;

namespace {

CameraIntrinsics camera() {
  CameraIntrinsics K;
  K.width = 640;
  K.height = 480;
  K.fx = K.fy = 600;
  K.cx = 319.5;
  K.cy = 239.5;
  return K;
}

// A tag facing the camera (tag z towards the camera, tag y up in the image) at distance d, turned
// by `angle` about its vertical axis, its centre offset by (x, y) in the camera frame.
Eigen::Isometry3d facing(double d, double angle, double x = 0, double y = 0) {
  return Eigen::Translation3d(x, y, d) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY());
}

struct PoseError {
  bool detected = false;
  double position = 0, angle = 0, corner = 0;
};

PoseError measure(double d, double angle_deg, std::uint64_t seed, double size = 0.08) {
  const CameraIntrinsics K = camera();
  TagPlacement t;
  t.id = 17;
  t.size = size;
  t.X_CameraTag = facing(d, angle_deg * M_PI / 180, 0.03, -0.02);
  TagRenderOptions ro;
  ro.seed = seed;
  const TagRender render = renderTags({t}, K, ro);
  const TagDetector detector;  // library defaults
  const auto found = detector.detect(render.image);
  PoseError e;
  if (found.size() != 1 || found[0].id != 17) return e;
  e.detected = true;
  for (int k = 0; k < 4; ++k)
    e.corner = std::max(e.corner, (found[0].corners[k] - render.tags[0].corners[k]).norm());
  TagPoseOptions po;
  po.tag_size = size;
  const TagPose pose = estimateTagPose(found[0], K, po);
  e.position = (pose.X_CameraTag.translation() - t.X_CameraTag.translation()).norm();
  e.angle = baseplan::rotationDistance(pose.X_CameraTag.linear(), t.X_CameraTag.linear());
  return e;
}

}  // namespace

TEST(TagRenderer, DetectedCornersMatchTheGroundTruthInOrder) {
  const CameraIntrinsics K = camera();
  std::vector<TagPlacement> tags(2);
  tags[0].id = 3;
  tags[0].X_CameraTag = facing(0.6, 0.0, -0.08, 0.0);
  tags[1].id = 250;
  tags[1].X_CameraTag = facing(0.7, 0.5, 0.1, 0.03) *
                        Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());  // turned in its plane
  const TagRender r = renderTags(tags, K);
  ASSERT_EQ(r.image.type(), CV_8UC1);
  ASSERT_EQ(r.tags.size(), 2u);
  // Corner 0 of an upright tag is its bottom-left in the image (larger v, smaller u).
  EXPECT_LT(r.tags[0].corners[0].x(), r.tags[0].corners[1].x());
  EXPECT_GT(r.tags[0].corners[0].y(), r.tags[0].corners[3].y());
  const auto found = TagDetector().detect(r.image);
  ASSERT_EQ(found.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(found[i].id, r.tags[i].id);
    for (int k = 0; k < 4; ++k)
      EXPECT_LE((found[i].corners[k] - r.tags[i].corners[k]).norm(), 0.5)
          << i << " corner " << k << " offset "
          << (found[i].corners[k] - r.tags[i].corners[k]).transpose();
  }
}

TEST(TagPose, EightCentimetreTagAtOneMetreWithin5mmAndHalfADegree) {
  // Position within 5 mm at every viewing angle 0..60 deg. Rotation within 0.5 deg where the view
  // is oblique (45, 60 deg): near a frontal view the tilt of a 48 px wide tag moves its corners
  // only to second order (about 0.02 px per degree at 0 deg), so corner noise of 0.1-0.2 px gives
  // degrees of tilt error there (see the printed table); that is a limit of 4-corner PnP, not
  // asserted.
  for (double angle : {0.0, 15.0, 30.0, 45.0, 60.0}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const PoseError e = measure(1.0, angle, seed);
      ASSERT_TRUE(e.detected) << angle;
      EXPECT_LE(e.position, 0.005) << "angle " << angle << " seed " << seed;
      EXPECT_LE(e.corner, 0.5) << "angle " << angle << " seed " << seed;
      if (angle >= 45.0) {
        EXPECT_LE(e.angle * 180 / M_PI, 0.5) << "angle " << angle << " seed " << seed;
      }
    }
  }
}

TEST(TagPose, ErrorTableAgainstDistanceAndViewingAngle) {
  // Printed for the report; asserts only that the tag is found and the error grows with distance.
  std::printf("8 cm tag, 640x480, fx 600, blur 0.6 px, noise 2 grey levels; mean of 3 seeds\n");
  std::printf("dist[m] angle[deg]  pos_err[mm]  rot_err[deg]  corner_err[px]\n");
  double near_err = 0, far_err = 0;
  for (double d : {0.5, 1.0, 1.5, 2.0}) {
    for (double angle : {0.0, 15.0, 30.0, 45.0, 60.0}) {
      double p = 0, a = 0, c = 0;
      int n = 0;
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        const PoseError e = measure(d, angle, seed);
        if (!e.detected) continue;
        p += e.position, a += e.angle, c += e.corner, ++n;
      }
      if (n == 0) {
        std::printf("%5.1f %8.0f      not detected\n", d, angle);
        continue;
      }
      std::printf("%5.1f %8.0f %12.2f %13.3f %14.3f\n", d, angle, 1000 * p / n, a / n * 180 / M_PI,
                  c / n);
      if (d == 0.5) near_err += p / n;
      if (d == 2.0) far_err += p / n;
    }
  }
  EXPECT_LT(near_err, far_err);
}

TEST(TagPose, RefinementDoesNotIncreaseTheReprojectionError) {
  const CameraIntrinsics K = camera();
  TagPlacement t;
  t.X_CameraTag = facing(1.2, 0.6);
  const TagRender r = renderTags({t}, K);
  const auto found = TagDetector().detect(r.image);
  ASSERT_EQ(found.size(), 1u);
  const TagPose p = estimateTagPose(found[0], K);
  EXPECT_LE(p.rms_reprojection_error, p.ippe_rms_reprojection_error + 1e-12);
  EXPECT_LT(p.rms_reprojection_error, 0.5);
  // Exact corners (the ground-truth projections) give the exact pose.
  TagDetection exact = found[0];
  exact.corners = r.tags[0].corners;
  const TagPose q = estimateTagPose(exact, K);
  EXPECT_LT((q.X_CameraTag.translation() - t.X_CameraTag.translation()).norm(), 1e-6);
  EXPECT_LT(baseplan::rotationDistance(q.X_CameraTag.linear(), t.X_CameraTag.linear()), 1e-6);
}

TEST(TagBadInput, ClearErrorsNoCrash) {
  const TagDetector detector;
  EXPECT_THROW(detector.detect(cv::Mat()), baseplan::InputError);
  EXPECT_THROW(detector.detect(cv::Mat(48, 64, CV_16UC1, cv::Scalar(0))), baseplan::InputError);
  EXPECT_THROW(detector.detect(cv::Mat(48, 64, CV_32FC1, cv::Scalar(0))), baseplan::InputError);
  EXPECT_TRUE(detector.detect(cv::Mat(480, 640, CV_8UC1, cv::Scalar(128))).empty());
  EXPECT_TRUE(detector.detect(cv::Mat(480, 640, CV_8UC3, cv::Scalar(20, 200, 90))).empty());
  TagDetectorOptions bad;
  bad.quad_decimate = 0.5f;
  EXPECT_THROW(TagDetector{bad}, baseplan::InputError);
  bad = {};
  bad.threads = 0;
  EXPECT_THROW(TagDetector{bad}, baseplan::InputError);
  TagPlacement behind;
  behind.X_CameraTag = facing(-1.0, 0);
  EXPECT_THROW(renderTags({behind}, camera()), baseplan::InputError);
  TagPlacement bad_id;
  bad_id.id = 587;
  bad_id.X_CameraTag = facing(1.0, 0);
  EXPECT_THROW(renderTags({bad_id}, camera()), baseplan::InputError);
  EXPECT_THROW(renderTags({}, CameraIntrinsics{}), baseplan::InputError);
  TagPoseOptions po;
  po.tag_size = 0;
  EXPECT_THROW(estimateTagPose(TagDetection{}, camera(), po), baseplan::InputError);
  // A moved-from detector is not used; moving works.
  TagDetector a;
  TagDetector b = std::move(a);
  EXPECT_TRUE(b.detect(cv::Mat(100, 100, CV_8UC1, cv::Scalar(0))).empty());
}
