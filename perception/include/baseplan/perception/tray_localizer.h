#pragma once
// Tray localisation from AprilTag markers fixed to a tray: each tag's pose (tag_pose.h) composed
// with the tag-to-tray offset X_TagTray, averaged over the tray's visible tags (rotation: chordal
// L2 mean projected onto SO(3); translation: mean), then expressed in the base and map frames:
//   X_CameraTray = mean_k (X_CameraTag_k X_TagTray_k)
//   X_BaseTray   = X_BaseCamera X_CameraTray,   X_MapTray = X_MapBase X_BaseTray.

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/tag_detector.h"
#include "baseplan/perception/tag_pose.h"

namespace baseplan::perception {

/// A tag fixed to the tray.
struct TrayTag {
  double size = 0.08;                                           ///< edge of the black square [m]
  Eigen::Isometry3d X_TagTray = Eigen::Isometry3d::Identity();  ///< tray pose in the tag frame
};

struct TrayLocalizerOptions {
  bool refine = true;  ///< Ceres refinement of each tag pose
  int max_iterations = 50;
  bool refine_on_image = true;  ///< refine each tag pose on the image when localize() has it
  TagImageRefineOptions image_refine;
  std::string validate() const;
};

struct TrayLocalization {
  /// NoUsablePose: the tray's tags were detected, but no detection gave a pose (a degenerate
  /// quadrilateral, or a pose with a corner behind the camera); the reasons are in `message`.
  enum class Status { Ok, NoTagFound, UnknownTagId, NoUsablePose };
  Status status = Status::NoTagFound;
  std::string message;
  Eigen::Isometry3d X_CameraTray = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_BaseTray = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_MapTray = Eigen::Isometry3d::Identity();
  std::vector<TagPose> tag_poses;  ///< poses of the tray's tags that were used
  std::vector<int> unknown_ids;    ///< detected ids that are not this tray's
  std::vector<int> unusable_ids;   ///< this tray's detected ids that gave no pose (skipped)
  double max_position_spread = 0;  ///< largest distance of a tag's tray estimate to the mean [m]
  double max_angle_spread = 0;     ///< largest rotation distance to the mean [rad]
  bool ok() const { return status == Status::Ok; }
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(TrayLocalization::Status status);

/// Mean of rotations: the chordal L2 mean (sum of the matrices projected onto SO(3) by SVD).
/// Throws InputError when `rotations` is empty.
Eigen::Matrix3d averageRotations(const std::vector<Eigen::Matrix3d>& rotations);

class TrayLocalizer {
 public:
  /// tags: the tray's tags by id. Throws InputError when empty or a size <= 0.
  explicit TrayLocalizer(std::map<int, TrayTag> tags, const TrayLocalizerOptions& options = {});

  /// Localises the tray from detections in an image taken with `intrinsics` by a camera at
  /// X_BaseCamera on a base at X_MapBase. Status NoTagFound when `detections` is empty,
  /// UnknownTagId when none of them is one of this tray's tags (their ids in unknown_ids); other
  /// trays' tags beside this tray's are listed in unknown_ids with status Ok. A detection of this
  /// tray's tags whose pose cannot be estimated or refined is skipped (unusable_ids, and why in
  /// `message`); NoUsablePose when that leaves none. Given `image` (the
  /// CV_8UC1 grey image of the detections), each tag pose is also refined on its pixels
  /// (options.refine_on_image, tag_image_refine.h).
  TrayLocalization localize(const std::vector<TagDetection>& detections,
                            const CameraIntrinsics& intrinsics,
                            const Eigen::Isometry3d& X_BaseCamera,
                            const Eigen::Isometry3d& X_MapBase = Eigen::Isometry3d::Identity(),
                            const cv::Mat& image = cv::Mat()) const;

  const std::map<int, TrayTag>& tags() const { return tags_; }

 private:
  std::map<int, TrayTag> tags_;
  TrayLocalizerOptions options_;
};

}  // namespace baseplan::perception
