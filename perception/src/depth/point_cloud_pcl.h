#pragma once
// Perception-internal: depth images as organised PCL clouds. Exposes PCL types, so only
// perception's sources and tests include it (they need PCL on their include path); core and apps
// use point_cloud.h instead.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <opencv2/core.hpp>

#include <Eigen/Geometry>

#include "baseplan/perception/camera_intrinsics.h"

namespace baseplan::perception {

/// Organised cloud (width x height) of a depth image in the camera optical frame; points of
/// invalid (NaN) pixels are NaN and is_dense is false when any is. Same formula as
/// backProjectDepth. Throws InputError when the image type or size does not match the intrinsics.
pcl::PointCloud<pcl::PointXYZ> depthToCloud(const cv::Mat& depth,
                                            const CameraIntrinsics& intrinsics);

/// The cloud with every finite point mapped by X_WorldCamera (NaN points stay NaN; organisation
/// kept).
pcl::PointCloud<pcl::PointXYZ> transformCloud(const pcl::PointCloud<pcl::PointXYZ>& cloud_Camera,
                                              const Eigen::Isometry3d& X_WorldCamera);

}  // namespace baseplan::perception
