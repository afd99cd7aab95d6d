#pragma once
// Readers for the calibration files of autolab_core / Dex-Net datasets (e.g. the PhoXi bin images
// in
// ../shared/data/depth): `.intr` camera intrinsics (a flat JSON object with _fx, _fy, _cx, _cy,
// _width, _height) and `.tf` rigid transforms (text: from-frame, to-frame, translation, then the
// three rows of the rotation; p_to = R p_from + t).

#include <Eigen/Geometry>
#include <string>

#include "baseplan/perception/camera_intrinsics.h"

namespace baseplan::perception {

/// Reads an autolab_core `.intr` file. Throws InputError when the file is missing, a key is absent
/// or not a number, or the intrinsics are invalid.
CameraIntrinsics loadAutolabIntrinsics(const std::string& path);

/// Reads an autolab_core `.tf` file as X_ToFrom (the pose of the from-frame in the to-frame).
/// Throws InputError when the file is missing, malformed or the rotation is not orthonormal (1e-4).
Eigen::Isometry3d loadAutolabTransform(const std::string& path);

}  // namespace baseplan::perception
