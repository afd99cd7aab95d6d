#pragma once
// The depth image convention of baseplan::perception and checks on it.
//
// A depth image is a cv::Mat of type CV_32FC1: z along the camera's optical axis in metres (not the
// ray length), invalid pixels NaN (loaders turn 0, NaN and out-of-range values into NaN).
// A grey image is CV_8UC1. Rows are v (down), columns u (right), as in CameraIntrinsics.

#include <opencv2/core.hpp>

#include <string>

#include "baseplan/perception/camera_intrinsics.h"

namespace baseplan::perception {

/// OpenCV's name of an image's element type: "CV_32FC1", "CV_16UC3", … (for messages).
std::string cvTypeName(const cv::Mat& m);

/// Throws InputError ("<source>: depth image: expected …, got …") unless `depth` is a non-empty
/// CV_32FC1 image.
void checkDepthImage(const cv::Mat& depth, const std::string& source);

/// As above and also requires depth.cols == intrinsics.width and depth.rows == intrinsics.height
/// (and valid intrinsics).
void checkDepthImage(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                     const std::string& source);

/// Number of finite (valid) pixels of a CV_32FC1 depth image.
int countValidDepth(const cv::Mat& depth);

}  // namespace baseplan::perception
