// The session's perception overlays (session/session_overlays.h) on the bundled sessions' images:
//  - tags: the pose axes' origin, projected with the intrinsics from the estimated tag pose, lies
//    within 1 px of the detector's own centre pixel, and is painted with the axis colour; the id
//    labels are painted nowhere on a tag;
//  - boxes: the colour bar row for a depth has the colour of the image's pixels at that depth;
//  - grasps: every grasp of a dropped group has the dropped colour at its centre, which no pixel
//    has when nothing is dropped; the groups a grasp is marked by are the perceived bin's targets.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <set>

#include "baseplan/io/session.h"
#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/graspability.h"
#include "baseplan/perception/tag_detector.h"
#include "baseplan/perception/tag_pose.h"
#include "baseplan/session/session_overlays.h"
#include "baseplan/session/session_perception.h"
#include "test_utils/test_paths.h"

namespace baseplan::session {
namespace {

using namespace perception;

cv::Point rounded(const Eigen::Vector2d& p) {
  return {static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))};
}

std::vector<cv::Point2f> quad(const TagDetection& d) {
  std::vector<cv::Point2f> q;
  for (const auto& c : d.corners)
    q.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()));
  return q;
}

TEST(SessionOverlays, TagAxesStartAtTheDetectedCentreAndLabelsStayOffTheTags) {
  const std::string dir = ::baseplan::test::sourcePath("data/sessions/demo_regular");
  const CameraIntrinsics K = loadCameraIntrinsics(dir + "/camera.yaml");
  const cv::Mat grey = cv::imread(dir + "/tray1/tags.png", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(grey.empty());
  const TagDetector detector;
  const std::vector<TagDetection> detections = detector.detect(grey);
  ASSERT_FALSE(detections.empty());
  TagPoseOptions po;
  po.tag_size = 0.08;  // demo_regular's tags
  std::vector<TagPose> poses;
  for (const TagDetection& d : detections) poses.push_back(estimateTagPose(d, K, po, grey));
  const cv::Mat overlay = drawTagOverlay(grey, detections, detections[0].id, poses, K, 0.06);
  ASSERT_EQ(overlay.size(), grey.size());
  for (size_t i = 0; i < detections.size(); ++i) {
    std::array<Eigen::Vector2d, 4> axes;
    ASSERT_TRUE(projectAxes(poses[i].X_CameraTag, K, 0.06, axes));
    // The tag frame's origin is the tag centre: its projection is the detector's centre pixel.
    EXPECT_LT((axes[0] - detections[i].centre).norm(), 1.0)
        << "tag " << detections[i].id << ": axes at " << axes[0].transpose() << ", centre "
        << detections[i].centre.transpose();
    // Drawn there (z last) and towards the x end in red.
    EXPECT_EQ(overlay.at<cv::Vec3b>(rounded(axes[0])), kAxisZ);
    const Eigen::Vector2d towards_x = axes[0] + 0.8 * (axes[1] - axes[0]);
    EXPECT_EQ(overlay.at<cv::Vec3b>(rounded(towards_x)), kAxisX);
  }
  // Label pixels exist, and none lies on a tag.
  int label_pixels = 0, on_a_tag = 0;
  for (int v = 0; v < overlay.rows; ++v)
    for (int u = 0; u < overlay.cols; ++u) {
      if (overlay.at<cv::Vec3b>(v, u) != kTagLabel) continue;
      ++label_pixels;
      for (const TagDetection& d : detections)
        on_a_tag += cv::pointPolygonTest(quad(d), cv::Point2f(u, v), false) >= 0;
    }
  EXPECT_GT(label_pixels, 20);
  EXPECT_EQ(on_a_tag, 0);
  // The old overlay's label colour sat at the tag centre; a label box never meets the corners'
  // bounding box, also for a tag touching the image's top edge (the label goes below).
  TagDetection top = detections[0];
  for (auto& c : top.corners) c.y() -= top.corners[0].y() - 1.0;
  const cv::Rect box = tagLabelBox(top, cv::Size(60, 16), grey.size());
  const cv::Rect tag = cv::boundingRect(quad(top));
  EXPECT_TRUE((box & tag).empty()) << box << " vs " << tag;
  EXPECT_GE(box.y, tag.y + tag.height);
}

TEST(SessionOverlays, ColourBarRowsHaveTheImageColoursOfTheirDepth) {
  CameraIntrinsics K;
  K.width = 120, K.height = 90, K.fx = K.fy = 100, K.cx = 60, K.cy = 45;
  cv::Mat depth(K.height, K.width, CV_32FC1);
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u)
      depth.at<float>(v, u) = static_cast<float>(0.8 + 0.4 * v / (depth.rows - 1));
  depth.at<float>(3, 3) = std::nanf("");
  const cv::Mat bgr = drawBoxOverlay(depth, {}, {}, Eigen::Isometry3d::Identity(), K);
  ASSERT_EQ(bgr.cols, depth.cols + kColourBarPanel);
  ASSERT_EQ(bgr.rows, depth.rows);
  const DepthRange range = validDepthRange(depth);
  EXPECT_NEAR(range.near_m, 0.8, 1e-6);
  EXPECT_NEAR(range.far_m, 1.2, 1e-6);
  for (int v = 0; v < depth.rows; ++v) {
    const cv::Vec3b bar = bgr.at<cv::Vec3b>(v, depth.cols + (kColourBarLeft + kColourBarRight) / 2);
    EXPECT_EQ(bgr.at<cv::Vec3b>(v, 40), bar) << "row " << v;
    EXPECT_EQ(depthColour(depth.at<float>(v, 40), range), bar) << "row " << v;
  }
  // Near is viridis' bright end, far its dark end; invalid depth is black.
  const cv::Vec3b near = bgr.at<cv::Vec3b>(0, 40), far = bgr.at<cv::Vec3b>(depth.rows - 1, 40);
  EXPECT_GT(near[1] + near[2], far[1] + far[2]);
  EXPECT_EQ(bgr.at<cv::Vec3b>(3, 3), cv::Vec3b(0, 0, 0));

  // A box: its edges red, its id written (white) at its top centre.
  FittedCuboid box;
  box.X_TrayBox.translation() = Eigen::Vector3d(0, 0, 0.9);
  box.size = Eigen::Vector3d(0.2, 0.15, 0.1);
  const cv::Mat with = drawBoxOverlay(depth, {box}, {"box7"}, Eigen::Isometry3d::Identity(), K);
  const Eigen::Vector2d top = K.project(Eigen::Vector3d(0, 0, 0.85));
  int white = 0;
  for (int v = -6; v <= 6; ++v)
    for (int u = -16; u <= 16; ++u)
      white += with.at<cv::Vec3b>(rounded(top) + cv::Point(u, v)) == cv::Vec3b(255, 255, 255);
  EXPECT_GT(white, 10);
  EXPECT_NE(bgr.at<cv::Vec3b>(rounded(top)), with.at<cv::Vec3b>(rounded(top)));
}

TEST(SessionOverlays, DroppedGraspsHaveTheDroppedColour) {
  const std::string dir = ::baseplan::test::sourcePath("data/sessions/demo_random");
  const CameraIntrinsics K = loadCameraIntrinsics(dir + "/camera.yaml");
  DepthLoadOptions load;
  load.scale = 0.001;
  const cv::Mat depth = loadDepth(dir + "/bin1/depth_0.png", K, load);
  GraspabilityOptions g;
  const GraspabilityResult result = evaluateGraspability(depth, K, g);
  ASSERT_GE(result.grasps.size(), 4u);
  auto countDropped = [](const cv::Mat& m) {
    int n = 0;
    for (int v = 0; v < m.rows; ++v)
      for (int u = 0; u < m.cols; ++u) n += m.at<cv::Vec3b>(v, u) == kDroppedGrasp;
    return n;
  };
  const cv::Mat none = drawGraspOverlay(depth, result, g.hand, {}, {});
  EXPECT_EQ(none.rows, depth.rows + kGraspLegendHeight);
  // Nothing dropped: the dropped colour only in the legend's sample.
  EXPECT_EQ(countDropped(none(cv::Rect(0, 0, depth.cols, depth.rows))), 0);
  EXPECT_GT(countDropped(none(cv::Rect(0, depth.rows, depth.cols, kGraspLegendHeight))), 0);
  // The last kept grasp drawn keeps its blue centre.
  EXPECT_EQ(none.at<cv::Vec3b>(rounded({result.grasps.back().u, result.grasps.back().v})),
            kKeptGraspCentre);
  std::vector<bool> dropped(result.grasps.size(), false);
  for (size_t i = 0; i < dropped.size(); i += 2) dropped[i] = true;
  const cv::Mat marked = drawGraspOverlay(depth, result, g.hand, {}, dropped);
  for (size_t i = 0; i < dropped.size(); ++i) {
    if (!dropped[i]) continue;
    EXPECT_EQ(marked.at<cv::Vec3b>(rounded({result.grasps[i].u, result.grasps[i].v})),
              kDroppedGrasp)
        << "grasp " << i;
  }
  EXPECT_GT(countDropped(marked(cv::Rect(0, 0, depth.cols, depth.rows))), 0);
}

TEST(SessionOverlays, GraspsAreMarkedByThePerceivedBinsGroups) {
  io::Session s = io::loadSession(::baseplan::test::sourcePath("data/sessions/demo_random"));
  s.recordings.resize(1);  // bin1
  SessionPerceptionOptions o;
  o.threads = 1;
  SessionPerception p = perceiveSession(s, o);
  ASSERT_EQ(p.trays.size(), 1u);
  TrayPerception& t = p.trays[0];
  ASSERT_TRUE(t.ok) << t.message;
  ASSERT_EQ(t.grasp_views.size(), s.recordings[0].depth_frames.size());
  std::set<std::string> targets;
  for (const scene::TrayObject& object : p.scenario.trays[p.scenario.trayIndex(t.tray_id)].objects)
    targets.insert(object.id);
  // Every grasp's group is one of the bin's targets (those of merged grasps, grouped by another
  // capture's copy, may differ: allow a few).
  size_t grasps = 0, in_targets = 0;
  for (const GraspCaptureView& view : t.grasp_views) {
    ASSERT_EQ(view.group_ids.size(), view.result.grasps.size());
    for (const std::string& id : view.group_ids) {
      ++grasps;
      in_targets += targets.count(id);
    }
  }
  ASSERT_GT(grasps, 0u);
  EXPECT_GE(in_targets, grasps * 9 / 10) << in_targets << " of " << grasps;
  // Dropping the first grasp's group marks exactly that group's grasps in its capture.
  const GraspCaptureView& view = t.grasp_views[0];
  ASSERT_FALSE(view.group_ids.empty());
  const std::string group = view.group_ids[0];
  markDroppedGrasps(t, {group});
  const cv::Mat& image = t.overlays[view.overlay].second;
  for (size_t i = 0; i < view.result.grasps.size(); ++i) {
    if (view.group_ids[i] != group) continue;
    EXPECT_EQ(image.at<cv::Vec3b>(rounded({view.result.grasps[i].u, view.result.grasps[i].v})),
              kDroppedGrasp)
        << i;
  }
}

}  // namespace
}  // namespace baseplan::session
