#pragma once
// Synthetic depth images by exact per-pixel ray casting of a RenderScene (boxes and cylinders),
// with optional Gaussian depth noise and dropped pixels, and the ground truth of each render.
//
// Depth convention (as everywhere in perception): cv::Mat CV_32FC1, metres, z along the optical
// axis (not the ray length), NaN where nothing is hit or a pixel is dropped.
// Camera frame: optical (x right, y down, z forward). Pixel (u, v) centre at (u, v).

#include <opencv2/core.hpp>

#include <Eigen/Geometry>
#include <cstdint>
#include <string>

#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/render_scene.h"

namespace baseplan::perception {

struct DepthRenderOptions {
  double noise_sigma = 0.0;       ///< std dev of Gaussian noise added to z [m]
  double dropped_fraction = 0.0;  ///< fraction of hit pixels set to NaN, in [0, 1)
  double min_range = 0.05;        ///< hits closer than this (z) are ignored [m]
  double max_range = 10.0;        ///< hits farther than this (z) are NaN [m]
  std::uint64_t seed = 1;         ///< seeds the noise and the dropped pixels
  std::string validate() const;
};

struct DepthRender {
  cv::Mat depth;       ///< CV_32FC1 [m], NaN = no hit or dropped
  cv::Mat ids;         ///< CV_32SC1, primitive id hit (before dropping/noise), kNoHitId where none
  cv::Mat true_depth;  ///< CV_32FC1 [m], noiseless, no dropped pixels, NaN = no hit
  RenderScene scene;   ///< the primitives rendered, with their poses (ground truth)
  Eigen::Isometry3d X_WorldCamera = Eigen::Isometry3d::Identity();
  int hit_pixels = 0;      ///< pixels that hit a primitive
  int dropped_pixels = 0;  ///< of those, how many were set to NaN
};

/// Renders `scene` seen by a camera with `intrinsics` at pose X_WorldCamera (camera optical frame
/// in the scene's world frame). Throws InputError on invalid intrinsics or options.
/// Cost: primitives are culled per pixel block by their projected bounding spheres.
DepthRender renderDepth(const RenderScene& scene, const CameraIntrinsics& intrinsics,
                        const Eigen::Isometry3d& X_WorldCamera,
                        const DepthRenderOptions& options = {});

/// A camera pose looking from `eye` at `target` (both in World) with the image "up" direction as
/// close as possible to `up` (the camera's -y). Throws InputError when eye == target or up is
/// parallel to the viewing direction.
Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

}  // namespace baseplan::perception
