#include "point_cloud_pcl.h"

#include <cmath>
#include <limits>

#include "baseplan/perception/depth_image.h"

namespace baseplan::perception {

pcl::PointCloud<pcl::PointXYZ> depthToCloud(const cv::Mat& depth, const CameraIntrinsics& K) {
  checkDepthImage(depth, K, "depthToCloud");
  pcl::PointCloud<pcl::PointXYZ> cloud(K.width, K.height);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.is_dense = true;
  for (int v = 0; v < K.height; ++v) {
    const float* row = depth.ptr<float>(v);
    for (int u = 0; u < K.width; ++u) {
      pcl::PointXYZ& p = cloud.at(u, v);
      const float z = row[u];
      if (!std::isfinite(z)) {
        p.x = p.y = p.z = nan;
        cloud.is_dense = false;
        continue;
      }
      const Eigen::Vector3d p_C = K.backProject(u, v, z);
      p.x = static_cast<float>(p_C.x());
      p.y = static_cast<float>(p_C.y());
      p.z = z;
    }
  }
  return cloud;
}

pcl::PointCloud<pcl::PointXYZ> transformCloud(const pcl::PointCloud<pcl::PointXYZ>& in,
                                              const Eigen::Isometry3d& X_WorldCamera) {
  pcl::PointCloud<pcl::PointXYZ> out = in;
  for (auto& p : out.points) {
    if (!std::isfinite(p.z)) continue;
    const Eigen::Vector3d q = X_WorldCamera * Eigen::Vector3d(p.x, p.y, p.z);
    p.x = static_cast<float>(q.x());
    p.y = static_cast<float>(q.y());
    p.z = static_cast<float>(q.z());
  }
  return out;
}

}  // namespace baseplan::perception
