#pragma once
// Back-projection of depth images to 3D points, without PCL types (for core and apps).
// point_cloud_pcl.h gives the same as an organised pcl::PointCloud inside perception.

#include <opencv2/core.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "baseplan/perception/camera_intrinsics.h"

namespace baseplan::perception {

/// Organised back-projection of a depth image (CV_32FC1 [m], NaN invalid): a row-major vector of
/// width*height points, point (u, v) at index v * width + u, p = X_WorldCamera * (x, y, z) with
/// x = (u - cx) z / fx, y = (v - cy) z / fy (camera optical frame), all NaN where the depth is.
/// Throws InputError when the image type or size does not match the intrinsics.
std::vector<Eigen::Vector3f> backProjectDepth(
    const cv::Mat& depth, const CameraIntrinsics& intrinsics,
    const Eigen::Isometry3d& X_WorldCamera = Eigen::Isometry3d::Identity());

/// Only the valid (finite) points of backProjectDepth, in row-major pixel order.
std::vector<Eigen::Vector3f> backProjectValidDepth(
    const cv::Mat& depth, const CameraIntrinsics& intrinsics,
    const Eigen::Isometry3d& X_WorldCamera = Eigen::Isometry3d::Identity());

}  // namespace baseplan::perception
