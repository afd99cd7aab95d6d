#pragma once
// Pose of a square tag from its four detected corners: IPPE square PnP (SOLVEPNP_IPPE_SQUARE, with
// SQPnP as a further start) refined with Ceres on the reprojection error.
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

namespace baseplan::perception {

struct TagPoseOptions {
  double tag_size = 0.08;   ///< edge of the tag's black square (apriltag's tag_size) [m]
  bool refine = true;       ///< refine the IPPE pose with Ceres
  int max_iterations = 50;  ///< Ceres iterations
  std::string validate() const;
};

struct TagPose {
  int id = -1;
  Eigen::Isometry3d X_CameraTag = Eigen::Isometry3d::Identity();
  double rms_reprojection_error = 0;       ///< over the 4 corners [px], after refinement
  double ippe_rms_reprojection_error = 0;  ///< of the kept IPPE solution alone [px]
  bool refined = false;
};

/// Corner k (0..3, detection order) of a tag of edge `size` in the tag frame [m].
Eigen::Vector3d tagCorner(int k, double size);

/// Estimates the tag's pose from a detection seen with `intrinsics`: the IPPE square solutions and
/// SQPnP's (cv::solvePnPGeneric), each refined with Ceres (options.refine), the one of least
/// reprojection error kept. Throws InputError on invalid
/// intrinsics or options, or corners that admit no pose in front of the camera.
TagPose estimateTagPose(const TagDetection& detection, const CameraIntrinsics& intrinsics,
                        const TagPoseOptions& options = {});

}  // namespace baseplan::perception
