#pragma once
// Pinhole camera intrinsics (no distortion) and the projection between pixels and camera-frame
// points.
//
// Camera frame: the optical frame (x right, y down, z forward along the optical axis), units m.
// Pixel (u, v): u the column, v the row, the centre of pixel (0, 0) at (0, 0).

#include <Eigen/Core>
#include <string>

namespace baseplan::perception {

/// Limits of a camera image: a side of at most kMaxImageSide pixels and at most kMaxImagePixels
/// pixels (a 16-bit depth image that large is 128 MiB).
inline constexpr int kMaxImageSide = 32767;
inline constexpr long long kMaxImagePixels = 1LL << 26;
/// Largest focal length accepted [px] (a 1 m wide sensor of 1 um pixels at f = 1 m).
inline constexpr double kMaxFocalLength = 1e6;
/// Smallest focal length accepted [px]: even a 179 degree field of view over 640 px needs 2.8 px;
/// below 1 px a pinhole model is no longer a camera (and tag poses degenerate).
inline constexpr double kMinFocalLength = 1.0;

struct CameraIntrinsics {
  int width = 0;          ///< image width [px]
  int height = 0;         ///< image height [px]
  double fx = 0, fy = 0;  ///< focal lengths [px]
  double cx = 0, cy = 0;  ///< principal point [px]

  /// Empty when valid; otherwise says which field is wrong: the size within kMaxImageSide and
  /// kMaxImagePixels, kMinFocalLength <= fx, fy <= kMaxFocalLength, the principal point inside the
  /// image (0 <= cx <= width, 0 <= cy <= height).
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
/// Lens distortion: the model is a pinhole, so the distortion coefficients (`D`, ROS 2's `d`, or
/// `distortion_coefficients: {data: [...]}`, of any `distortion_model`: plumb_bob,
/// rational_polynomial, equidistant) must all be 0; a non-zero one is refused naming the field
/// and its value (never silently dropped): undistort the images first and give the rectified
/// camera's matrix. The YAML is parsed strictly (a duplicate key,
/// a second document, a non-scalar key are refused with the line). Throws InputError naming the
/// file, field, what was expected and what was found (missing or non-regular file, missing key,
/// wrong type, invalid values).
CameraIntrinsics loadCameraIntrinsics(const std::string& path);

/// Same from YAML text; `source` names it in errors.
CameraIntrinsics parseCameraIntrinsics(const std::string& yaml, const std::string& source);

}  // namespace baseplan::perception
