// Tag rendering, detection and pose on synthetic images with ground truth (tag_renderer.h).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <vector>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/perception/tag_detector.h"
#include "baseplan/perception/tag_image_refine.h"
#include "baseplan/perception/tag_pose.h"
#include "baseplan/perception/tag_renderer.h"
#include "test_utils/test_camera.h"

using namespace baseplan::perception;

namespace {

// VGA with a slightly longer lens than the depth camera's.
CameraIntrinsics camera() { return baseplan::test::centredCamera(640, 480, 600); }

// A tag facing the camera (tag z towards the camera, tag y up in the image) at distance d, turned
// by `angle` about its vertical axis, its centre offset by (x, y) in the camera frame.
Eigen::Isometry3d facing(double d, double angle, double x = 0, double y = 0) {
  return Eigen::Translation3d(x, y, d) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY());
}

struct PoseError {
  bool detected = false;
  double position = 0, angle = 0, corner = 0;
  // After the refinement on the image (tag_image_refine.h).
  bool image_refined = false;
  double image_position = 0, image_angle = 0;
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
  static const TagDetector detector;  // library defaults, built once (its decode table)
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
  const TagPose refined = estimateTagPose(found[0], K, po, render.image);
  e.image_refined = refined.image_used && refined.image.ok();
  e.image_position = (refined.X_CameraTag.translation() - t.X_CameraTag.translation()).norm();
  e.image_angle = baseplan::rotationDistance(refined.X_CameraTag.linear(), t.X_CameraTag.linear());
  return e;
}

// measure() of an 8 cm tag, computed once per (distance, angle, seed): the error table's 1 m row
// is the 1 m test's cases.
PoseError measureOnce(double d, double angle_deg, std::uint64_t seed) {
  static std::map<std::tuple<double, double, std::uint64_t>, PoseError> done;
  const auto key = std::make_tuple(d, angle_deg, seed);
  auto it = done.find(key);
  if (it == done.end()) it = done.emplace(key, measure(d, angle_deg, seed)).first;
  return it->second;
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
  // The pipeline's pose (corners, then refined on the image's pixels) at every viewing angle 0..60
  // deg. From the four corners alone the rotation misses 0.5 deg near a frontal view (about 2.5 deg
  // at 0 deg, see the printed table): there the tilt of a 48 px wide tag moves its corners by only
  // about 0.02 px per degree, far below the detector's corner noise.
  double corners_only_worst = 0;
  for (double angle : {0.0, 15.0, 30.0, 45.0, 60.0}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const PoseError e = measureOnce(1.0, angle, seed);
      ASSERT_TRUE(e.detected) << angle;
      EXPECT_LE(e.corner, 0.5) << "angle " << angle << " seed " << seed;
      EXPECT_TRUE(e.image_refined) << "angle " << angle << " seed " << seed;
      EXPECT_LE(e.image_position, 0.005) << "angle " << angle << " seed " << seed;
      EXPECT_LE(e.image_angle * 180 / M_PI, 0.5) << "angle " << angle << " seed " << seed;
      corners_only_worst = std::max(corners_only_worst, e.angle);
    }
  }
  // The refinement is what makes the difference (so this test fails if it is switched off).
  EXPECT_GT(corners_only_worst * 180 / M_PI, 0.5);
}

TEST(TagPose, ErrorTableAgainstDistanceAndViewingAngle) {
  // Printed for the report; asserts that the tag is found up to 2 m at 45 deg, that the pipeline's
  // error is within 5 mm / 0.5 deg up to 1.5 m and grows with distance. Under AddressSanitizer
  // (the image refinement runs about 30 times slower there) one seed per cell: every path is still
  // checked for memory errors, and the table's figures come from the Release run's three seeds.
#ifdef __SANITIZE_ADDRESS__
  const std::vector<std::uint64_t> seeds = {1};
#else
  const std::vector<std::uint64_t> seeds = {1, 2, 3};
#endif
  std::printf("8 cm tag, 640x480, fx 600, blur 0.6 px, noise 2 grey levels; mean of %zu seeds\n",
              seeds.size());
  std::printf("                       corners only            refined on the image\n");
  std::printf("dist[m] angle[deg]  pos[mm] rot[deg] corner[px]  pos[mm] rot[deg]\n");
  double near_err = 0, far_err = 0;
  for (double d : {0.5, 1.0, 1.5, 2.0}) {
    for (double angle : {0.0, 15.0, 30.0, 45.0, 60.0}) {
      double p = 0, a = 0, c = 0, ip = 0, ia = 0;
      int n = 0;
      for (std::uint64_t seed : seeds) {
        const PoseError e = measureOnce(d, angle, seed);
        if (!e.detected) continue;
        p += e.position, a += e.angle, c += e.corner, ++n;
        ip += e.image_position, ia += e.image_angle;
        if (d <= 1.5) {
          EXPECT_LE(e.image_position, 0.005) << d << " m, " << angle << " deg, seed " << seed;
          EXPECT_LE(e.image_angle * 180 / M_PI, 0.5) << d << " m, " << angle << " deg";
        }
      }
      if (n == 0) {
        std::printf("%5.1f %8.0f      not detected\n", d, angle);
        EXPECT_TRUE(d > 1.5 && angle > 45) << "not detected at " << d << " m, " << angle << " deg";
        continue;
      }
      std::printf("%5.1f %8.0f %10.2f %8.3f %9.3f %10.2f %8.3f\n", d, angle, 1000 * p / n,
                  a / n * 180 / M_PI, c / n, 1000 * ip / n, ia / n * 180 / M_PI);
      if (d == 0.5) near_err += ip / n;
      if (d == 2.0) far_err += ip / n;
    }
  }
  EXPECT_LT(near_err, far_err);
}

namespace {

// A render of tag 17 at 1 m, 20 deg, and its ground truth.
struct OneTag {
  CameraIntrinsics K = camera();
  TagPlacement tag;
  TagRender render;
  explicit OneTag(double angle_deg = 20, double blur = 0.6, double distance = 1.0) {
    tag.id = 17;
    tag.X_CameraTag = facing(distance, angle_deg * M_PI / 180, -0.05 * distance, 0.04 * distance);
    TagRenderOptions ro;
    ro.seed = 4;
    ro.blur_sigma = blur;
    render = renderTags({tag}, K, ro);
  }
  double positionError(const Eigen::Isometry3d& X) const {
    return (X.translation() - tag.X_CameraTag.translation()).norm();
  }
  double angleErrorDeg(const Eigen::Isometry3d& X) const {
    return baseplan::rotationDistance(X.linear(), tag.X_CameraTag.linear()) * 180 / M_PI;
  }
};

}  // namespace

TEST(TagImageRefine, ConvergesToTheSamePoseFromPerturbedStarts) {
  const OneTag s;
  const TagImageRefinement from_truth =
      refineTagPoseOnImage(s.render.image, 17, 0.08, s.tag.X_CameraTag, s.K);
  ASSERT_TRUE(from_truth.ok()) << from_truth.message;
  EXPECT_LT(s.positionError(from_truth.X_CameraTag), 0.001);
  EXPECT_LT(s.angleErrorDeg(from_truth.X_CameraTag), 0.2);
  EXPECT_LT(from_truth.rms_residual, from_truth.initial_rms_residual);
  // Starts about half a pixel off at the corners: turned in the image plane, tilted, shifted.
  const Eigen::Isometry3d starts[] = {
      s.tag.X_CameraTag * Eigen::AngleAxisd(0.014, Eigen::Vector3d::UnitZ()),
      s.tag.X_CameraTag * Eigen::AngleAxisd(0.05, Eigen::Vector3d(1, 1, 0).normalized()),
      Eigen::Translation3d(0.0008, -0.0006, 0.01) * s.tag.X_CameraTag};
  for (const Eigen::Isometry3d& start : starts) {
    const TagImageRefinement r = refineTagPoseOnImage(s.render.image, 17, 0.08, start, s.K);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_LT((r.X_CameraTag.translation() - from_truth.X_CameraTag.translation()).norm(), 1e-4);
    EXPECT_LT(baseplan::rotationDistance(r.X_CameraTag.linear(), from_truth.X_CameraTag.linear()) *
                  180 / M_PI,
              0.02);
  }
}

TEST(TagImageRefine, FitsTheBlurOfTheImage) {
  // Without a blur the render still averages each pixel's area (a 1 px box: variance 1/12 px^2,
  // standard deviation 0.29 px); more blur, a larger fitted blur.
  double previous = 0;
  for (double blur : {0.0, 0.6, 1.2}) {
    const OneTag s(20, blur);
    const TagImageRefinement r =
        refineTagPoseOnImage(s.render.image, 17, 0.08, s.tag.X_CameraTag, s.K);
    ASSERT_TRUE(r.ok()) << r.message;
    if (blur == 0) {
      EXPECT_NEAR(r.blur_px, std::sqrt(1.0 / 12), 0.05);
    }
    EXPECT_GT(r.blur_px, previous + 0.2) << blur;
    previous = r.blur_px;
    EXPECT_LT(s.angleErrorDeg(r.X_CameraTag), 0.2) << blur;
  }
}

TEST(TagImageRefine, ALargeTagIsSampled) {
  // At 0.3 m the tag and its white cell cover about 200 x 200 px: sampled every k-th pixel to
  // about max_pixels, as precise as from every pixel.
  const OneTag s(20, 0.6, 0.3);
  const TagImageRefinement sampled =
      refineTagPoseOnImage(s.render.image, 17, 0.08, s.tag.X_CameraTag, s.K);
  TagImageRefineOptions all;
  all.max_pixels = 1000000;
  const TagImageRefinement every =
      refineTagPoseOnImage(s.render.image, 17, 0.08, s.tag.X_CameraTag, s.K, all);
  ASSERT_TRUE(sampled.ok()) << sampled.message;
  ASSERT_TRUE(every.ok()) << every.message;
  EXPECT_LE(sampled.pixels, 2 * TagImageRefineOptions{}.max_pixels);
  EXPECT_GT(every.pixels, 3 * sampled.pixels);
  EXPECT_LT(s.positionError(sampled.X_CameraTag), 0.0005);
  EXPECT_LT(s.angleErrorDeg(sampled.X_CameraTag), 0.1);
  EXPECT_LT(s.positionError(every.X_CameraTag), 0.0005);
  EXPECT_LT(s.angleErrorDeg(every.X_CameraTag), 0.1);
}

TEST(TagImageRefine, RobustToASmallOccluder) {
  OneTag s(0);
  // A grey disc (the background's level) over about a tenth of the tag's area.
  const Eigen::Vector2d c = s.K.project(s.tag.X_CameraTag * Eigen::Vector3d(0.015, 0.01, 0));
  cv::circle(s.render.image, cv::Point(int(c.x()), int(c.y())), 8, cv::Scalar(110), cv::FILLED);
  const TagDetection exact{17, 0, 0, s.render.tags[0].corners};
  const TagPose pose = estimateTagPose(exact, s.K, {}, s.render.image);
  ASSERT_TRUE(pose.image_used);
  EXPECT_TRUE(pose.image.ok()) << pose.image.message;
  EXPECT_LT(s.positionError(pose.X_CameraTag), 0.002);
  EXPECT_LT(s.angleErrorDeg(pose.X_CameraTag), 0.5);
}

TEST(TagImageRefine, StatusesAndBadInput) {
  const OneTag s;
  // Nothing to see: a blank image at the tag's pose, a pose outside the image.
  const cv::Mat blank(s.render.image.size(), CV_8UC1, cv::Scalar(128));
  const TagImageRefinement none = refineTagPoseOnImage(blank, 17, 0.08, s.tag.X_CameraTag, s.K);
  EXPECT_EQ(none.status, TagImageRefinement::Status::LowContrast) << none.message;
  EXPECT_TRUE(none.X_CameraTag.isApprox(s.tag.X_CameraTag));
  const Eigen::Isometry3d outside = Eigen::Translation3d(3, 0, 0) * s.tag.X_CameraTag;
  const TagImageRefinement out = refineTagPoseOnImage(s.render.image, 17, 0.08, outside, s.K);
  EXPECT_EQ(out.status, TagImageRefinement::Status::TooFewPixels) << out.message;
  EXPECT_TRUE(out.X_CameraTag.isApprox(outside));
  // A start far off (5 cm): rejected, not silently moved.
  const Eigen::Isometry3d far = Eigen::Translation3d(0.05, 0, 0) * s.tag.X_CameraTag;
  const TagImageRefinement moved = refineTagPoseOnImage(s.render.image, 17, 0.08, far, s.K);
  EXPECT_FALSE(moved.ok());
  EXPECT_TRUE(moved.X_CameraTag.isApprox(far));
  // Bad input.
  using baseplan::InputError;
  const auto& X = s.tag.X_CameraTag;
  EXPECT_THROW(refineTagPoseOnImage(cv::Mat(), 17, 0.08, X, s.K), InputError);
  EXPECT_THROW(refineTagPoseOnImage(cv::Mat(480, 640, CV_16UC1), 17, 0.08, X, s.K), InputError);
  EXPECT_THROW(refineTagPoseOnImage(cv::Mat(240, 320, CV_8UC1), 17, 0.08, X, s.K), InputError);
  EXPECT_THROW(refineTagPoseOnImage(s.render.image, 587, 0.08, X, s.K), InputError);
  EXPECT_THROW(refineTagPoseOnImage(s.render.image, 17, 0.0, X, s.K), InputError);
  EXPECT_THROW(refineTagPoseOnImage(s.render.image, 17, 0.08, facing(-1.0, 0), s.K), InputError);
  TagImageRefineOptions bad;
  bad.max_corner_shift = 0;
  EXPECT_THROW(refineTagPoseOnImage(s.render.image, 17, 0.08, X, s.K, bad), InputError);
  TagPoseOptions bad_pose;
  bad_pose.image_refine.inner_margin = -1;
  EXPECT_THROW(estimateTagPose(TagDetection{}, s.K, bad_pose, s.render.image), InputError);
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
