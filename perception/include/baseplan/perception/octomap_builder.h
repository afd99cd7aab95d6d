#pragma once
// Builds an OctoMap occupancy tree from depth frames with their sensor poses: each valid pixel
// becomes a ray from the camera origin to its 3D point; the end voxel is marked occupied and the
// voxels along the ray free (octomap's insertPointCloud). Saves and loads binary `.bt` files.
//
// Frames: points and the tree are in `World`, the frame of X_WorldCamera (camera optical frame).
// Units m. Depth images follow depth_image.h (CV_32FC1 metres, NaN invalid; NaN pixels carve
// nothing).

#include <octomap/OcTree.h>

#include <opencv2/core.hpp>

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "baseplan/perception/camera_intrinsics.h"

namespace baseplan::perception {

struct OctoMapOptions {
  double resolution = 0.01;  ///< leaf voxel edge [m]
  double max_range =
      3.0;  ///< rays are truncated here (end voxel not marked occupied) [m]; <= 0: no limit
  int pixel_stride = 1;                    ///< use every n-th pixel in u and v (1 = all)
  double prob_hit = 0.7, prob_miss = 0.4;  ///< octomap sensor model
  std::string validate() const;
};

/// Accumulates depth frames into an octomap::OcTree.
class OctoMapBuilder {
 public:
  /// Throws InputError on invalid options.
  explicit OctoMapBuilder(const OctoMapOptions& options = {});

  /// Inserts one depth frame seen from X_WorldCamera. Returns the number of rays inserted.
  /// Throws InputError when the image type or size does not match the intrinsics.
  int insertDepth(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                  const Eigen::Isometry3d& X_WorldCamera);

  /// The tree (World frame). Leaves may be pruned (merged) where eight children agree.
  const octomap::OcTree& tree() const { return *tree_; }
  octomap::OcTree& tree() { return *tree_; }
  int frameCount() const { return frames_; }
  const OctoMapOptions& options() const { return options_; }

 private:
  OctoMapOptions options_;
  std::unique_ptr<octomap::OcTree> tree_;
  int frames_ = 0;
};

/// Writes `tree` as a binary `.bt` file (maximum-likelihood occupancy, as octomap's writeBinary;
/// the tree itself is not changed). Throws InputError when the file cannot be written.
void saveOcTree(const octomap::OcTree& tree, const std::string& path);

/// Reads a binary `.bt` file. Throws InputError when the file is missing, not an OcTree binary file
/// or truncated.
std::unique_ptr<octomap::OcTree> loadOcTree(const std::string& path);

}  // namespace baseplan::perception
