#pragma once
// Fitting boxes standing on a tray floor from one depth image: crop the points to the tray
// interior, find the floor plane (RANSAC, perpendicular to the tray z), segment the objects above
// it by region growing on the pixel grid (neighbours join only when their heights above the floor
// differ by less than `edge_height_step`, so touching boxes split at the gap or height step between
// them), then per segment: top face (points near the segment's top height; a segment whose flat
// pixels are mostly below it is a slope, not a box, and refused), footprint rectangle
// (min-area rectangle of the top face's outline), height to the floor, and a Ceres refinement of
// (x, y, yaw, length, width, height) on robust (Huber) point-to-surface residuals.
//
// Frames: Tray (see render_scene.h: origin at the centre of the inner floor surface, z up);
// X_TrayCamera the camera optical frame in the tray frame. Units m, rad.
//
// Splitting boxes of equal height that touch side by side needs the gap between them to be seen:
// a gap of >= 3 mm viewed within about 15 degrees of vertical at about 0.6 m (1 px ~ 1.1 mm) splits
// reliably; a perfect zero gap between equal-height boxes cannot be told from one larger box.

#include <opencv2/core.hpp>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "baseplan/perception/camera_intrinsics.h"

namespace baseplan::perception {

struct CuboidFitOptions {
  double crop_margin = 0.01;           ///< crop this far inside the tray's inner walls [m]
  double max_height = 0.3;             ///< ignore points higher than this above the tray frame [m]
  double floor_search_height = 0.015;  ///< floor RANSAC uses points with |z| below this [m]
  double floor_threshold = 0.004;      ///< floor RANSAC inlier distance [m]
  int min_floor_points = 200;  ///< fewer floor points: assume the floor is z = 0 (status says so)
  double min_object_height = 0.008;  ///< points at least this high above the floor are objects [m]
  double edge_height_step =
      0.005;                   ///< neighbouring pixels farther apart in height are not joined [m]
  int normal_step = 3;         ///< surface normals from neighbours +-this many pixels away
  double max_flat_tilt = 0.6;  ///< flat (top-face) pixels: normal within this of the floor's [rad]
  double attach_margin =
      0.012;  ///< non-flat pixels join a top face whose footprint is this close [m]
  int min_segment_pixels = 150;  ///< segments with fewer flat (top-face) pixels are ignored
  double top_band = 0.008;       ///< top face: points within this of the segment's top height [m]
  /// Least share of a segment's flat pixels within top_band of its top height. A box top has all of
  /// them there (1.0 on every box of the tests, the real capture included); a smooth slope seen
  /// through the crop (a tilted board, or a tray floor under a wrong tray pose) has few (0.11 for
  /// a flat image 0.5 rad off the tray floor) and is refused instead of fitted as a thin box.
  double min_top_fraction = 0.5;
  bool refine = true;            ///< Ceres refinement of each box
  double huber_delta = 0.002;    ///< robust loss scale [m]
  int max_refine_iterations = 50;
  std::string validate() const;
};

/// One fitted box in the tray frame.
struct FittedCuboid {
  Eigen::Isometry3d X_TrayBox =
      Eigen::Isometry3d::Identity();  ///< box centre; z along the floor normal;
                                      ///< x along the longer side; yaw in (-pi/2, pi/2]
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< length >= width (x, y), height (z) [m]
  int point_count = 0;                             ///< points of the segment
  int top_point_count = 0;                         ///< of which on the top face
  double rms_residual = 0;  ///< RMS point-to-surface distance after the fit [m]
};

enum class CuboidFitStatus {
  kOk,         ///< at least one box fitted
  kNoPoints,   ///< no valid depth inside the tray
  kNoObjects,  ///< floor found, nothing above it
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(CuboidFitStatus status);

struct CuboidFitResult {
  CuboidFitStatus status = CuboidFitStatus::kNoPoints;
  std::string message;
  std::vector<FittedCuboid> cuboids;  ///< sorted by x, then y, of their centres
  Eigen::Vector4d floor_plane_Tray =
      Eigen::Vector4d(0, 0, 1, 0);  ///< floor a x + b y + c z + d = 0, normal up
  bool floor_fitted = false;        ///< false: too few floor points, z = 0 assumed
  int cropped_points = 0;           ///< valid points inside the tray crop
  int floor_inliers = 0;
  int object_points = 0;  ///< points above the floor
  int segment_count = 0;  ///< segments (before the size filter)
  int sloped_segments = 0;  ///< segments refused by min_top_fraction
};

/// Fits the boxes on the floor of a tray of inner size tray_inner_size (x, y) [m] seen in `depth`
/// (CV_32FC1 metres, NaN invalid) by a camera with `intrinsics` at X_TrayCamera. Throws InputError
/// on an image that does not match the intrinsics or invalid options/size.
CuboidFitResult fitCuboids(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                           const Eigen::Isometry3d& X_TrayCamera,
                           const Eigen::Vector2d& tray_inner_size,
                           const CuboidFitOptions& options = {});

/// For scenes without a tray (boxes on a floor or table): fits the dominant plane of the whole
/// image (RANSAC, `plane_threshold`), puts a floor frame on it under the image centre, and runs
/// fitCuboids with a crop of `region_size` (x, y) [m] around it. X_FloorCamera (out, optional)
/// receives that frame.
CuboidFitResult fitCuboidsOnDominantPlane(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                                          const Eigen::Vector2d& region_size = {4.0, 4.0},
                                          double plane_threshold = 0.02,
                                          const CuboidFitOptions& options = {},
                                          Eigen::Isometry3d* X_FloorCamera = nullptr);

}  // namespace baseplan::perception
