#pragma once
// Pinhole camera intrinsics (no distortion) and the projection between pixels and camera-frame
// points.
//
// Camera frame: the optical frame (x right, y down, z forward along the optical axis), units m.
// Pixel (u, v): u the column, v the row, the centre of pixel (0, 0) at (0, 0).

#include <Eigen/Core>
#include <string>

namespace baseplan::perception {

struct CameraIntrinsics {
  int width = 0;          ///< image width [px]
  int height = 0;         ///< image height [px]
  double fx = 0, fy = 0;  ///< focal lengths [px]
  double cx = 0, cy = 0;  ///< principal point [px]

  /// Empty when valid; otherwise says which field is wrong.
  std::string validate() const;

  /// The camera-frame point at depth z [m] (along the optical axis) seen at pixel (u, v).
  Eigen::Vector3d backProject(double u, double v, double z) const {
    return {(u - cx) * z / fx, (v - cy) * z / fy, z};
  }

  /// Pixel (u, v) of a camera-frame point with z > 0.
  Eigen::Vector2d project(const Eigen::Vector3d& p_C) const {
    return {fx * p_C.x() / p_C.z() + cx, fy * p_C.y() / p_C.z() + cy};
  }
};

/// Loads intrinsics from a ROS camera_info-style YAML file. Accepted keys:
///  - size: `width`/`height` or `image_width`/`image_height` (positive integers);
///  - focal lengths and principal point, one of: `K` (9 numbers, row-major 3x3 as in
///    sensor_msgs/CameraInfo), `camera_matrix: {data: [9 numbers]}` (camera_calibration's YAML), or
///    the scalars `fx`, `fy`, `cx`, `cy`.
/// Distortion keys are ignored (the model has none). Throws InputError naming the file, field,
/// what was expected and what was found (missing file, missing key, wrong type, invalid values).
CameraIntrinsics loadCameraIntrinsics(const std::string& path);

}  // namespace baseplan::perception
