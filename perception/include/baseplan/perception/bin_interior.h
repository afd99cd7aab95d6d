#pragma once
// The interior of a bin seen from above in a depth image, found from heights (the bin's rim is
// often partly outside the image or unmeasured, so it is not relied on): the floor is the pixels
// within floor_band of a low height quantile (the visible bin floor around the parts), opened to
// remove specks; its connected regions of at least min_floor_fraction of the largest one are kept
// (parts touching the walls split the visible floor); the interior is the convex hull of those
// regions, shrunk by `margin`. The rim (reported for checks) is the pixels higher than rim height -
// rim_band, the rim height a high height quantile.
//
// Heights: z of the back-projected pixels in a World frame whose z is up and whose xy plane is
// roughly the bin floor (e.g. the PhoXi dataset's phoxi_to_world.tf). Depth: CV_32FC1 [m], NaN
// invalid.

#include <opencv2/core.hpp>

#include <Eigen/Geometry>
#include <string>

#include "baseplan/perception/camera_intrinsics.h"

namespace baseplan::perception {

struct BinInteriorOptions {
  double rim_quantile = 0.99;        ///< the rim height is this quantile of the valid heights
  double rim_band = 0.03;            ///< pixels higher than rim height - rim_band are rim [m]
  double floor_quantile = 0.1;       ///< the floor height is first guessed as this height quantile
  double floor_band = 0.012;         ///< floor pixels lie within this distance of the guess [m]
  double min_floor_fraction = 0.05;  ///< smallest floor region kept, relative to the largest
  double open_radius = 0.003;   ///< morphological opening of the floor mask (removes specks) [m]
  double margin = 0.0;          ///< shrink the interior by this distance [m]
  double object_height = 0.01;  ///< `objects`: interior pixels this much above the floor [m]
  std::string validate() const;
};

struct BinInterior {
  enum class Status { Ok, NoValidDepth, NoFloor };
  Status status = Status::Ok;
  std::string message;
  cv::Mat mask;             ///< CV_8UC1, 255 inside the bin (margin applied)
  cv::Mat objects;          ///< CV_8UC1, 255 inside and higher than floor_height + object_height
  cv::Mat rim;              ///< CV_8UC1, 255 on rim pixels
  cv::Mat height;           ///< CV_32FC1 heights [m], NaN invalid
  double rim_height = 0;    ///< [m]
  double floor_height = 0;  ///< 5 % quantile of the heights inside the interior [m]
  int area = 0;             ///< pixels in mask
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(BinInterior::Status status);

/// Finds the bin interior in `depth` seen with `intrinsics` from X_WorldCamera. Pixels per metre
/// for the radii: fx / median depth. Throws InputError on an empty image, wrong type, size mismatch
/// or invalid options.
BinInterior findBinInterior(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                            const Eigen::Isometry3d& X_WorldCamera,
                            const BinInteriorOptions& options = {});

}  // namespace baseplan::perception
