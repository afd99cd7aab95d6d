#pragma once
// Pose of a square tag from its four detected corners: IPPE square PnP (SOLVEPNP_IPPE_SQUARE, with
// SQPnP as a further start) refined with Ceres on the reprojection error; given the image as well,
// then refined on every pixel of the tag (tag_image_refine.h), which fixes the tilt of a tag seen
// head-on that four corners leave loose (measured: 2.5 deg -> 0.08 deg at 1 m, see
// test_tag_pose.cpp).
//
// Tag frame: origin at the tag centre, x to the printed tag's right, y to its top, z out of the
// printed face (towards a camera that sees it). Corner k of a detection (TagDetection::corners) is
// at tagCorner(k, size): (-s/2,-s/2), (s/2,-s/2), (s/2,s/2), (-s/2,s/2) [m], z = 0.
// Camera frame: optical (x right, y down, z forward).

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/tag_detector.h"
#include "baseplan/perception/tag_image_refine.h"

namespace baseplan::perception {

struct TagPoseOptions {
  double tag_size = 0.08;              ///< edge of the tag's black square (apriltag's tag_size) [m]
  bool refine = true;                  ///< refine the IPPE pose with Ceres
  int max_iterations = 50;             ///< Ceres iterations
  bool refine_on_image = true;         ///< with an image: refine on its pixels
  TagImageRefineOptions image_refine;  ///< options of that refinement
  std::string validate() const;
};

struct TagPose {
  int id = -1;
  Eigen::Isometry3d X_CameraTag = Eigen::Isometry3d::Identity();
  double rms_reprojection_error = 0;  ///< of the corner pose over the 4 corners [px], after refine
  double ippe_rms_reprojection_error = 0;  ///< of the kept IPPE solution alone [px]
  bool refined = false;
  /// The refinement on the image, when estimateTagPose was given one (status Refined: X_CameraTag
  /// is its pose; otherwise the corner pose was kept and the message says why).
  bool image_used = false;
  TagImageRefinement image;
};

/// Corner k (0..3, detection order) of a tag of edge `size` in the tag frame [m].
Eigen::Vector3d tagCorner(int k, double size);

/// Estimates the tag's pose from a detection seen with `intrinsics`: the IPPE square solutions and
/// SQPnP's (cv::solvePnPGeneric), each refined with Ceres (options.refine), the one of least
/// reprojection error kept. Throws InputError on invalid
/// intrinsics or options, or corners that admit no pose in front of the camera.
TagPose estimateTagPose(const TagDetection& detection, const CameraIntrinsics& intrinsics,
                        const TagPoseOptions& options = {});

/// As above, then (options.refine_on_image) refined on `image`, the CV_8UC1 grey image the tag
/// was detected in. Throws InputError as above and as refineTagPoseOnImage does.
TagPose estimateTagPose(const TagDetection& detection, const CameraIntrinsics& intrinsics,
                        const TagPoseOptions& options, const cv::Mat& image);

}  // namespace baseplan::perception
