#include "baseplan/perception/point_cloud.h"

#include <cmath>
#include <limits>

#include "baseplan/perception/depth_image.h"

namespace baseplan::perception {

std::vector<Eigen::Vector3f> backProjectDepth(const cv::Mat& depth, const CameraIntrinsics& K,
                                              const Eigen::Isometry3d& X_WorldCamera) {
  checkDepthImage(depth, K, "backProjectDepth");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Eigen::Vector3f> out(static_cast<size_t>(K.width) * K.height,
                                   Eigen::Vector3f::Constant(nan));
  const bool identity = X_WorldCamera.isApprox(Eigen::Isometry3d::Identity(), 0.0);
  for (int v = 0; v < K.height; ++v) {
    const float* row = depth.ptr<float>(v);
    for (int u = 0; u < K.width; ++u) {
      const float z = row[u];
      if (!std::isfinite(z)) continue;
      const Eigen::Vector3d p_C = K.backProject(u, v, z);
      out[static_cast<size_t>(v) * K.width + u] =
          (identity ? p_C : X_WorldCamera * p_C).cast<float>();
    }
  }
  return out;
}

std::vector<Eigen::Vector3f> backProjectValidDepth(const cv::Mat& depth, const CameraIntrinsics& K,
                                                   const Eigen::Isometry3d& X_WorldCamera) {
  std::vector<Eigen::Vector3f> all = backProjectDepth(depth, K, X_WorldCamera);
  std::vector<Eigen::Vector3f> out;
  out.reserve(all.size());
  for (const auto& p : all)
    if (std::isfinite(p.z())) out.push_back(p);
  return out;
}

}  // namespace baseplan::perception
