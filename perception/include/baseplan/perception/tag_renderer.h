#pragma once
// Synthetic grey images of tag36h11 markers for tests and demos, with their ground truth.
//
// Each tag is rendered from the apriltag library's own tag image (tag36h11_create() +
// apriltag_to_image: the 8x8-cell black-bordered code plus one white cell around it), with
// `extra_white_cells` more white cells around that, placed on the plane z = 0 of its Tag frame (see
// tag_pose.h: x right, y up on the printed tag, z out of the face) at X_CameraTag, and warped into
// the image with the perspective homography of its projected corners (supersampled, then
// area-averaged), then blurred and with Gaussian noise (seeded).

#include <opencv2/core.hpp>

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "baseplan/perception/camera_intrinsics.h"

namespace baseplan::perception {

struct TagPlacement {
  int id = 0;          ///< tag36h11 id (0..586)
  double size = 0.08;  ///< edge of the black square [m]
  Eigen::Isometry3d X_CameraTag = Eigen::Isometry3d::Identity();
};

struct TagRenderOptions {
  int background = 110;       ///< grey level of the background, 0..255
  int extra_white_cells = 1;  ///< white margin beyond the library's one cell [cells], >= 0
  int supersampling = 4;      ///< rendering resolution factor, 1..8
  double blur_sigma = 0.6;    ///< Gaussian blur after rendering [px], 0 = none
  double noise_sigma = 2.0;   ///< Gaussian grey-level noise, 0 = none
  std::uint64_t seed = 1;     ///< seeds the noise
  std::string validate() const;
};

struct TagGroundTruth {
  int id = 0;
  double size = 0;
  Eigen::Isometry3d X_CameraTag = Eigen::Isometry3d::Identity();
  std::array<Eigen::Vector2d, 4> corners;  ///< projected corners [px], TagDetection order
};

struct TagRender {
  cv::Mat image;  ///< CV_8UC1, intrinsics' size
  std::vector<TagGroundTruth> tags;
};

/// Renders the tags (later ones drawn over earlier ones). Throws InputError on invalid intrinsics
/// or options, an id outside tag36h11, a size <= 0 or a tag (with its margin) not wholly in front
/// of the camera (z > 0.01 m).
TagRender renderTags(const std::vector<TagPlacement>& tags, const CameraIntrinsics& intrinsics,
                     const TagRenderOptions& options = {});

}  // namespace baseplan::perception
