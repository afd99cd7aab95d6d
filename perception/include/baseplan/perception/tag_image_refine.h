#pragma once
// Tag pose refined on the image itself (direct photometric alignment).
//
// Four corners constrain a tag's tilt poorly when it is seen head-on: tilting a 48 px tag by 1 deg
// moves its corners by about 0.02 px, far below the detector's corner noise. This refinement uses
// every pixel of the tag instead: the tag's known code (black border, 6x6 data cells and the white
// cell around it, from the apriltag library) is modelled on the tag plane at the pose, blurred by a
// Gaussian, and compared with the grey image pixel by pixel. The pose, the black and white grey
// levels and the blur are fitted by Ceres (robust Huber loss, so a few occluded or specular pixels
// do not pull the pose). Every edge of the code contributes, so the tilt is fixed by hundreds of
// edge pixels instead of four corners.
//
// Model of pixel (u, v) [px, our convention: pixel centres at integers, see tag_detector.h]: its
// ray meets the tag plane (z = 0 of the Tag frame, tag_pose.h) at cell coordinates (cu, cv) (cells
// of the code image, column cu to the tag's right, row cv downwards from its top edge, the white
// outer cell included); predicted grey = black + (white - black) * T(cu, cv), where T is the code
// (0 black, 1 white; white beyond the code image) convolved with an isotropic Gaussian of `blur`
// cells. The pixels used are those whose centres fall, at the initial pose, at least
// `inner_margin` cells inside the code image's outer edge (the printed white margin may be no
// wider than one cell); a tag larger than max_pixels is sampled every k-th pixel in both
// directions. Lens distortion is not modelled (CameraIntrinsics is a pinhole).

#include <opencv2/core.hpp>

#include <Eigen/Geometry>
#include <string>

#include "baseplan/perception/camera_intrinsics.h"

namespace baseplan::perception {

struct TagImageRefineOptions {
  double inner_margin =
      0.5;  ///< pixels used lie this far inside the white outer cell's edge [cells]
  double initial_blur = 0.8;      ///< starting blur of the image [px]; fitted
  double huber_scale = 20;        ///< robust loss scale [grey levels]
  int max_iterations = 30;        ///< Ceres iterations
  int min_pixels = 64;            ///< fewer usable pixels: not refined (status TooFewPixels)
  int max_pixels = 8000;          ///< a larger tag is sampled on a regular pixel grid to about this
  double max_corner_shift = 1.5;  ///< a refined pose moving a corner's projection farther than this
                                  ///< from the initial pose's is rejected [px]
  double min_contrast = 16;       ///< fitted white - black below this: rejected [grey levels]
  std::string validate() const;
};

struct TagImageRefinement {
  enum class Status { Refined, TooFewPixels, NotConverged, MovedTooFar, LowContrast };
  Status status = Status::TooFewPixels;
  std::string message;
  Eigen::Isometry3d X_CameraTag =
      Eigen::Isometry3d::Identity();  ///< refined; else the initial pose
  int pixels = 0;                     ///< pixels compared
  double rms_residual = 0;            ///< after the fit [grey levels]
  double initial_rms_residual = 0;    ///< at the initial pose and fitted grey levels [grey levels]
  double black = 0, white = 0;        ///< fitted grey levels of the code's black and white
  double blur_px = 0;                 ///< fitted blur of the image [px]
  double max_corner_shift =
      0;  ///< largest corner move of the refined pose against the initial [px]
  bool ok() const { return status == Status::Refined; }
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(TagImageRefinement::Status status);

/// Refines X_CameraTag_initial (e.g. from estimateTagPose) of tag36h11 `tag_id`, whose black square
/// is `tag_size` wide [m], on `grey` (CV_8UC1, the intrinsics' size). A failed refinement (too few
/// pixels in the image, no convergence, a corner moved more than max_corner_shift, a fitted
/// contrast below min_contrast: no tag there) returns the initial pose with the status and the
/// reason. Throws InputError on an empty image or another
/// type, a size that does not match the intrinsics, an id outside tag36h11, tag_size <= 0, the tag
/// not in front of the camera, or invalid options.
TagImageRefinement refineTagPoseOnImage(const cv::Mat& grey, int tag_id, double tag_size,
                                        const Eigen::Isometry3d& X_CameraTag_initial,
                                        const CameraIntrinsics& intrinsics,
                                        const TagImageRefineOptions& options = {});

}  // namespace baseplan::perception
