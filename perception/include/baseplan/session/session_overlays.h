#pragma once
// The perception overlays of a session (overlays/*.png in plan_session's output, shown in
// report.html), each readable on its own:
//  - tags: every detection outlined (the tray's own tag green, others red), the pose of each tag
//    used for the tray drawn as axes projected with the intrinsics (x red, y green, z blue; the
//    tag frame of perception/tag_pose.h), and an "id N" label beside the tag, never on it;
//  - boxes: the depth colour-mapped (viridis: near yellow, far violet) with a colour bar in metres
//    on the right, each fitted box's edges and its id (the tray object "<tray>/box<k>");
//  - grasps: the depth in grey, the bin interior outlined, grasps whose group was kept as a target
//    (fingers red, closing axis green, centre blue) and grasps of dropped groups (grasp groups
//    reachable from no base position; all magenta), with a legend strip below.
// Images are CV_8UC3 BGR. Pixels: (u right, v down), the camera optical frame (x right, y down,
// z forward). Units m.

#include <opencv2/core.hpp>

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/cuboid_fit.h"
#include "baseplan/perception/graspability.h"
#include "baseplan/perception/hand_model.h"
#include "baseplan/perception/tag_detector.h"
#include "baseplan/perception/tag_pose.h"

namespace baseplan::session {

/// Colours (BGR) the overlays use; tests read them back.
inline const cv::Vec3b kAxisX{0, 0, 255}, kAxisY{0, 255, 0}, kAxisZ{255, 0, 0};
inline const cv::Vec3b kTagLabel{0, 215, 255};
inline const cv::Vec3b kKeptGraspCentre{255, 0, 0};
inline const cv::Vec3b kDroppedGrasp{255, 0, 255};

/// Pixels (u, v) of a frame's origin and of the ends of its x, y, z axes of `length` [m], the
/// frame given in the camera (X_CameraFrame). false when a point is not in front of the camera.
bool projectAxes(const Eigen::Isometry3d& X_CameraFrame, const perception::CameraIntrinsics& K,
                 double length, std::array<Eigen::Vector2d, 4>& pixels);

/// The box (in pixels) where a detection's label of `text_size` goes: above the tag's corners'
/// bounding box, or below it when there is no room above, or left of it otherwise; it never
/// overlaps that bounding box.
cv::Rect tagLabelBox(const perception::TagDetection& detection, const cv::Size& text_size,
                     const cv::Size& image_size);

/// Tag overlay of a grey image (CV_8UC1): detections, the poses `tag_poses` as axes of
/// `axis_length` [m], labels (see above). `tray_tag_id` is the tray's own tag.
cv::Mat drawTagOverlay(const cv::Mat& grey, const std::vector<perception::TagDetection>& detections,
                       int tray_tag_id, const std::vector<perception::TagPose>& tag_poses,
                       const perception::CameraIntrinsics& K, double axis_length);

/// Near and far valid depth of an image (CV_32FC1 [m]; NaN and 0 invalid): the colour range.
struct DepthRange {
  double near_m = 0.0;
  double far_m = 0.0;
};
DepthRange validDepthRange(const cv::Mat& depth);

/// Width [px] of the colour bar panel drawBoxOverlay adds on the right.
constexpr int kColourBarPanel = 90;
/// The bar's columns inside that panel (from the depth image's right edge) and its rows: top row
/// = near_m, bottom row (image rows - 1) = far_m, linear in between.
constexpr int kColourBarLeft = 8, kColourBarRight = 26;

/// The viridis colour of depth z in `range` (near = index 255, far = index 0).
cv::Vec3b depthColour(double z, const DepthRange& range);

/// Box overlay: depth colours (invalid black), a colour bar panel on the right (kColourBarPanel
/// px, labelled with near/far in m), each box of `boxes` (tray frame, X_TrayCamera the camera in
/// the tray) drawn with its id `ids[i]` at its projected top centre.
cv::Mat drawBoxOverlay(const cv::Mat& depth, const std::vector<perception::FittedCuboid>& boxes,
                       const std::vector<std::string>& ids, const Eigen::Isometry3d& X_TrayCamera,
                       const perception::CameraIntrinsics& K);

/// Height [px] of the legend strip drawGraspOverlay adds below the image.
constexpr int kGraspLegendHeight = 24;

/// Grasp overlay of one capture: `dropped[i]` marks result.grasps[i] as a grasp of a dropped group
/// (empty: none dropped). The image is the depth's size plus the legend strip below.
cv::Mat drawGraspOverlay(const cv::Mat& depth, const perception::GraspabilityResult& result,
                         const perception::HandModel& hand, const cv::Mat& roi,
                         const std::vector<bool>& dropped);

}  // namespace baseplan::session
