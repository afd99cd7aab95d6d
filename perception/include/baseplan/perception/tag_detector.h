#pragma once
// AprilTag tag36h11 detection: an RAII wrapper around the apriltag C library (detector, family,
// image and result array are owned by C++ handles and released on every path).
//
// Pixels: x right, y down, as apriltag reports them (the README of its reference data: origin at
// the top-left pixel). Corners are in apriltag's order p[0..3]: with the tag upright in front of
// the camera (its printed top up in the image), p0 = bottom-left, p1 = bottom-right, p2 =
// top-right, p3 = top-left, i.e. counter-clockwise in the printed tag's (x right, y up) frame.

#include <opencv2/core.hpp>

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace baseplan::perception {

/// apriltag's raw pixel coordinates minus ours [px].
constexpr double kApriltagPixelOffset = 0.5;

/// Detector settings; the defaults are apriltag_detector_create()'s (3.3), threads aside.
struct TagDetectorOptions {
  float quad_decimate = 2.0f;       ///< detect quads on an image decimated by this factor (>= 1)
  float quad_sigma = 0.0f;          ///< Gaussian blur of the image before quads [px], 0 = none
  bool refine_edges = true;         ///< snap quad edges to strong gradients
  double decode_sharpening = 0.25;  ///< sharpening of the decoded bits (>= 0)
  int threads = 1;                  ///< worker threads (>= 1)
  int max_hamming = 2;              ///< bits corrected when decoding, 0..3

  /// The settings AprilTag's reference detections were produced with (upstream test_detection.c):
  /// defaults except quad_decimate = 1 and refine_edges = false.
  static TagDetectorOptions reference();

  std::string validate() const;
};

struct TagDetection {
  int id = -1;
  int hamming = 0;                         ///< bits corrected
  double decision_margin = 0;              ///< apriltag's decoding confidence (higher is better)
  std::array<Eigen::Vector2d, 4> corners;  ///< p[0..3] [px], order above
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< apriltag's c (homography centre) [px]
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();   ///< tag (-1..1) to image (our pixels)
};

/// A tag36h11 detector. Not copyable (owns C handles), movable. detect() is not thread safe on one
/// instance (the C detector keeps state); use one detector per thread.
class TagDetector {
 public:
  /// Throws InputError when the options are invalid.
  explicit TagDetector(const TagDetectorOptions& options = {});
  ~TagDetector();
  TagDetector(TagDetector&&) noexcept;
  TagDetector& operator=(TagDetector&&) noexcept;
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  /// Detects tags in a grey image (CV_8UC1; CV_8UC3 BGR is converted). Returns them sorted by id,
  /// then by corner 0 (x, y). An image without tags gives an empty vector. Throws InputError on an
  /// empty image or another type.
  std::vector<TagDetection> detect(const cv::Mat& image) const;

  const TagDetectorOptions& options() const { return options_; }

 private:
  struct Impl;
  TagDetectorOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace baseplan::perception
