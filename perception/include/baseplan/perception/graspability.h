#pragma once
// Fast graspability evaluation on a single depth image (Domae, Okuda, Taguchi, Sumi, Hirai, ICRA
// 2014, as section VII-B of the paper uses it) for a two-finger parallel-jaw hand (HandModel).
//
// For each hand rotation theta and each depth level i (cut depths z_i from the top of the scene
// downwards):
//   object map    O_i = pixels with depth < z_i                     (above the cut plane)
//   obstacle map  C_i = pixels with depth < z_i + insertion_depth   (above the fingertips)
//   graspable     G_i = (contact (*) O_i > 0)  AND  NOT (collision (*) C_i > 0)
// i.e. something to grasp lies between the fingers and nothing lies under either finger down to the
// fingertip depth. Each G_i is smoothed (a Gaussian approximated by three box filters), local
// maxima above min_score become grasps.
//
// Two implementations give the same G_i bit for bit (a test checks this):
//   - Method::MinFilter (default, fast): per rotation, a min filter of the depth image over the
//     contact and the finger masks (separable: a min along u then along v, because each mask is a
//     Minkowski sum of two segments; cv::erode on a 16-bit depth image), then each level is a
//     threshold of those two images: contact (*) O_i > 0  <=>  min_contact(depth) < z_i.
//   - Method::Filter2D (plain reference): binary maps per level convolved with the masks by
//     cv::filter2D, as in the paper.
// Depth is quantised to 0.1 mm (CV_16U) for both, so their comparisons are identical.
//
// Frames and units: depth = cv::Mat CV_32FC1 [m] along the optical axis, invalid = NaN (0 is
// treated as invalid too). Grasps are in the camera optical frame (x right, y down, z forward).
// Gripper frame (see baseplan/grasp/grasp_set.h): x = approach = +z of the camera (straight down
// the optical axis, not along the pixel ray); y = closing axis = (cos theta, sin theta, 0) in the
// camera; z = x cross y. Origin: between the fingertips, at pixel (u, v) back-projected at the
// fingertip depth z_i + insertion_depth. Pixels are converted to metres at that depth, the masks
// use one scale px_per_m = fx / working_depth for the whole image.

#include <opencv2/core.hpp>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "baseplan/grasp/grasp_set.h"
#include "baseplan/perception/camera_intrinsics.h"
#include "baseplan/perception/hand_model.h"

namespace baseplan::perception {

struct GraspabilityOptions {
  enum class Method { MinFilter, Filter2D };

  HandModel hand;
  int num_rotations = 8;    ///< rotations theta = theta_offset + k * 180deg / n, k = 0..n-1
  double theta_offset = 0;  ///< [rad]
  int num_levels = 5;       ///< depth levels from the top down
  double level_step =
      0.01;  ///< distance between cut planes [m]; level i cuts at z_top + (i+1) step
  double top_quantile = 0.005;  ///< z_top = this quantile of the valid depths inside the ROI (skips
                                ///< outliers); 0 = the minimum
  double working_depth = 0;  ///< depth for metres -> pixels [m]; 0 = median valid depth in the ROI
  double smoothing_sigma = 0.01;  ///< Gaussian smoothing of the graspable maps [m]; favours wide
                                  ///< graspable regions over narrow ones (corners)
  double nms_radius = 0.01;       ///< local maxima: largest in a (2r+1)^2 window [m]
  double min_score = 0.5;         ///< smoothed graspability in [0, 1] a maximum must reach
  int max_grasps = 200;           ///< best grasps kept (by score), 0 = all
  /// Invalid pixels count as obstacles (never under a finger). Off: they are treated as far away.
  bool invalid_is_obstacle = false;
  /// Grasp centres are kept only where this CV_8UC1 mask is non-zero (same size as the depth);
  /// empty = everywhere. Obstacles outside the ROI still count.
  cv::Mat roi_mask;
  cv::Rect roi_rect;  ///< used when roi_mask is empty and the rect is non-empty
  Method method = Method::MinFilter;
  /// Threads over the hand rotations (0: all hardware threads); the result does not depend on it.
  int threads = 0;

  std::string validate() const;
};

/// One grasp in image and camera terms.
struct ImageGrasp {
  double u = 0, v = 0;   ///< centre pixel
  double theta = 0;      ///< hand rotation [rad], closing axis (cos, sin) in the image
  int level = 0;         ///< depth level index
  double cut_depth = 0;  ///< z_i [m]
  double score = 0;      ///< smoothed graspability in [0, 1]
  Eigen::Isometry3d X_CameraGrasp = Eigen::Isometry3d::Identity();
  double opening_width = 0;  ///< [m]
};

struct GraspabilityResult {
  enum class Status { Ok, NoValidDepth, NoGrasp };
  Status status = Status::Ok;
  std::string message;
  std::vector<ImageGrasp> grasps;  ///< sorted by score, best first
  double z_top = 0;                ///< top of the scene inside the ROI [m]
  double working_depth = 0;        ///< [m]
  double px_per_m = 0;
  std::vector<double> cut_depths;  ///< z_i [m]
  std::vector<double> thetas;      ///< [rad]
  /// graspable[k * num_levels + i]: the binary map G_i of rotation k (CV_8UC1, 0 / 1), kept only
  /// when requested (keep_maps).
  std::vector<cv::Mat> graspable;
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(GraspabilityResult::Status status);

/// Evaluates graspability on `depth` (CV_32FC1 [m]) seen with `intrinsics`. keep_maps fills
/// result.graspable. Throws InputError on an empty image, a wrong type, a size that differs from
/// the intrinsics, invalid options or an ROI mask of the wrong size/type.
GraspabilityResult evaluateGraspability(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                                        const GraspabilityOptions& options = {},
                                        bool keep_maps = false);

/// The camera-frame gripper pose of a grasp at pixel (u, v), closing angle theta, fingertip depth z
/// (see the frame convention above).
Eigen::Isometry3d graspPoseInCamera(const CameraIntrinsics& intrinsics, double u, double v,
                                    double theta, double z);

/// Tolerances for merging near-duplicate grasps of several captures.
struct GraspUnionOptions {
  double position_tolerance = 0.005;  ///< [m]
  double angle_tolerance = 0.2;       ///< rotation distance [rad]; the hand is symmetric, so a
                                      ///< grasp and its copy turned 180deg about x are the same
  std::string validate() const;
};

/// One capture of the bin: its grasps and the camera pose in the tray frame.
struct GraspCapture {
  std::vector<ImageGrasp> grasps;
  Eigen::Isometry3d X_TrayCamera = Eigen::Isometry3d::Identity();
};

/// The union G = G_1 u ... u G_n of the captures' grasps in the tray frame (X_TrayGrasp =
/// X_TrayCamera X_CameraGrasp), as a GraspSet with X_ObjectGrasp = X_TrayGrasp (object = the tray's
/// contents). A grasp within both tolerances of one already kept (either finger order) is a
/// duplicate: the higher score is kept. Captures are processed in order, grasps by score.
grasp::GraspSet uniteGraspSets(const std::vector<GraspCapture>& captures,
                               const std::string& object_id, const GraspUnionOptions& options = {});

}  // namespace baseplan::perception
