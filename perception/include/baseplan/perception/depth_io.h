#pragma once
// Loading and saving depth images (see depth_image.h for the CV_32FC1 / metres / NaN convention).
//
// Formats read (chosen by content, not by file name, except .npy):
//  - 16-bit unsigned PNG or TIFF, in units of `DepthLoadOptions::scale` metres (default 1 mm);
//  - 32-bit float TIFF, in metres;
//  - NumPy .npy, dtype '<f4' (little-endian float32), C order, shape (H, W) or (H, W, 1), metres;
//  - an organised PCD point cloud (.pcd, by loadDepth only): the points' z, metres (pcd_depth.h).
// 0, NaN, infinities and values outside [min_depth, max_depth] become NaN.

#include <opencv2/core.hpp>

#include <limits>
#include <string>

#include "baseplan/perception/camera_intrinsics.h"

namespace baseplan::perception {

struct DepthLoadOptions {
  double scale = 0.001;    ///< metres per unit of 16-bit images (0.001: millimetres)
  double min_depth = 0.0;  ///< values below become NaN [m]
  double max_depth = std::numeric_limits<double>::infinity();  ///< values above become NaN [m]
  std::string validate() const;
};

/// Loads a depth image as CV_32FC1 metres. Throws InputError when the file is missing, not a
/// regular file, unreadable, larger than the limits (image_file.h: checked from the header before
/// decoding), or has another type (8-bit, colour, 16-bit signed, float64, …), naming the file and
/// the type expected and found.
cv::Mat loadDepth(const std::string& path, const DepthLoadOptions& options = {});

/// Same from the file's bytes; `path` names it in errors and chooses .npy by its extension.
cv::Mat decodeDepth(const std::string& bytes, const std::string& path,
                    const DepthLoadOptions& options = {});

/// As above, and throws InputError unless the image size is intrinsics.width x intrinsics.height.
cv::Mat loadDepth(const std::string& path, const CameraIntrinsics& intrinsics,
                  const DepthLoadOptions& options = {});

/// Reads a .npy float32 array (see the file comment) as a CV_32FC1 image, values unchanged (no NaN
/// conversion). Throws InputError on a bad magic, version, header, dtype, order or shape, a shape
/// over the limits of camera_intrinsics.h, or a data size other than the shape's (checked before
/// anything is allocated).
cv::Mat readNpyFloat32(const std::string& path);

/// Same from the file's bytes; `path` names it in errors.
cv::Mat decodeNpyFloat32(const std::string& bytes, const std::string& path);

/// Writes a CV_32FC1 depth image [m] to a 16-bit PNG in units of `scale` metres (default mm),
/// rounding to the nearest unit; NaN and values <= 0 are written as 0, values above 65535 units
/// throw InputError (they cannot be stored). Written atomically; throws InputError when the file
/// cannot be written.
void saveDepthPng16(const std::string& path, const cv::Mat& depth, double scale = 0.001);

}  // namespace baseplan::perception
