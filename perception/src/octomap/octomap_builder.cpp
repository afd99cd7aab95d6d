#include "baseplan/perception/octomap_builder.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/scene/octree_file.h"
#include "baseplan/perception/depth_image.h"

namespace baseplan::perception {

std::string OctoMapOptions::validate() const {
  if (!(resolution > 0) || !std::isfinite(resolution))
    return "resolution: expected a positive number, got " + std::to_string(resolution);
  if (!std::isfinite(max_range))
    return "max_range: expected a finite number, got " + std::to_string(max_range);
  if (pixel_stride < 1) return "pixel_stride: expected >= 1, got " + std::to_string(pixel_stride);
  if (!(prob_hit > 0.5 && prob_hit < 1))
    return "prob_hit: expected in (0.5, 1), got " + std::to_string(prob_hit);
  if (!(prob_miss > 0 && prob_miss < 0.5))
    return "prob_miss: expected in (0, 0.5), got " + std::to_string(prob_miss);
  return {};
}

OctoMapBuilder::OctoMapBuilder(const OctoMapOptions& options) : options_(options) {
  if (auto e = options.validate(); !e.empty()) throw InputError("OctoMapBuilder: options." + e);
  tree_ = std::make_unique<octomap::OcTree>(options.resolution);
  tree_->setProbHit(options.prob_hit);
  tree_->setProbMiss(options.prob_miss);
}

int OctoMapBuilder::insertDepth(const cv::Mat& depth, const CameraIntrinsics& K,
                                const Eigen::Isometry3d& X_WorldCamera) {
  checkDepthImage(depth, K, "OctoMapBuilder::insertDepth");
  octomap::Pointcloud cloud;
  const int s = options_.pixel_stride;
  cloud.reserve(static_cast<size_t>(K.width / s + 1) * (K.height / s + 1));
  for (int v = 0; v < K.height; v += s) {
    const float* row = depth.ptr<float>(v);
    for (int u = 0; u < K.width; u += s) {
      const float z = row[u];
      if (!std::isfinite(z) || z <= 0) continue;
      const Eigen::Vector3d p = X_WorldCamera * K.backProject(u, v, z);
      cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                      static_cast<float>(p.z()));
    }
  }
  const Eigen::Vector3d o = X_WorldCamera.translation();
  // discretize = true: rays to points of the same end voxel are cast once (much faster, same map).
  tree_->insertPointCloud(cloud, octomap::point3d(float(o.x()), float(o.y()), float(o.z())),
                          options_.max_range > 0 ? options_.max_range : -1.0, false, true);
  ++frames_;
  return static_cast<int>(cloud.size());
}

void saveOcTree(const octomap::OcTree& tree, const std::string& path) {
  writeFileAtomic(path, [&](std::ostream& out) {
    if (!tree.writeBinaryConst(out) || !out.good())
      throw InputError::field(path, "file", "a writable .bt path", "write failed");
  });
}

std::unique_ptr<octomap::OcTree> loadOcTree(const std::string& path) {
  return scene::readOcTreeFile(path);
}

}  // namespace baseplan::perception
