#include "baseplan/perception/tag_detector.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/common/image_u8.h>
#include <apriltag/common/zarray.h>
#include <apriltag/tag36h11.h>
}

#include "apriltag_handles.h"
#include "baseplan/common/error.h"

namespace baseplan::perception {

struct TagDetector::Impl {
  // The family must outlive the detector (the detector does not free it): declared first, so it is
  // destroyed last.
  Tag36h11Family family;
  AprilTagDetector detector;
};

TagDetectorOptions TagDetectorOptions::reference() {
  TagDetectorOptions o;
  o.quad_decimate = 1.0f;
  o.refine_edges = false;
  return o;
}

std::string TagDetectorOptions::validate() const {
  std::ostringstream s;
  if (!(quad_decimate >= 1.0f))
    s << "quad_decimate must be >= 1, got " << quad_decimate;
  else if (!(quad_sigma >= 0.0f))
    s << "quad_sigma must be >= 0 [px], got " << quad_sigma;
  else if (!(decode_sharpening >= 0.0))
    s << "decode_sharpening must be >= 0, got " << decode_sharpening;
  else if (threads < 1)
    s << "threads must be >= 1, got " << threads;
  else if (max_hamming < 0 || max_hamming > 3)
    s << "max_hamming must be in 0..3, got " << max_hamming;
  return s.str();
}

TagDetector::TagDetector(const TagDetectorOptions& options) : options_(options) {
  if (const std::string e = options.validate(); !e.empty())
    throw InputError::field("TagDetector", "options", "valid detector options", e);
  impl_ = std::make_unique<Impl>();
  impl_->family.reset(tag36h11_create());
  impl_->detector.reset(apriltag_detector_create());
  if (!impl_->family || !impl_->detector) throw std::runtime_error("apriltag: allocation failed");
  apriltag_detector_t* td = impl_->detector.get();
  td->quad_decimate = options.quad_decimate;
  td->quad_sigma = options.quad_sigma;
  td->refine_edges = options.refine_edges;
  td->decode_sharpening = options.decode_sharpening;
  td->nthreads = options.threads;
  apriltag_detector_add_family_bits(td, impl_->family.get(), options.max_hamming);
}

TagDetector::~TagDetector() = default;
TagDetector::TagDetector(TagDetector&&) noexcept = default;
TagDetector& TagDetector::operator=(TagDetector&&) noexcept = default;

std::vector<TagDetection> TagDetector::detect(const cv::Mat& image) const {
  if (image.empty())
    throw InputError::field("TagDetector::detect", "image", "a non-empty grey image",
                            "an empty image");
  cv::Mat grey;
  if (image.type() == CV_8UC1)
    grey = image;
  else if (image.type() == CV_8UC3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else
    throw InputError::field("TagDetector::detect", "image", "CV_8UC1 (or CV_8UC3 BGR)",
                            "OpenCV type " + std::to_string(image.type()));
  AprilTagImage im(
      image_u8_create(static_cast<unsigned>(grey.cols), static_cast<unsigned>(grey.rows)));
  for (int y = 0; y < grey.rows; ++y)
    std::copy(grey.ptr<uint8_t>(y), grey.ptr<uint8_t>(y) + grey.cols, im->buf + y * im->stride);
  AprilTagDetections found(apriltag_detector_detect(impl_->detector.get(), im.get()));
  std::vector<TagDetection> out;
  for (int i = 0; i < zarray_size(found.get()); ++i) {
    apriltag_detection_t* d = nullptr;
    zarray_get(found.get(), i, &d);
    TagDetection t;
    t.id = d->id;
    t.hamming = d->hamming;
    t.decision_margin = d->decision_margin;
    // apriltag puts the centre of pixel (0, 0) at (0.5, 0.5); ours (CameraIntrinsics) at (0, 0).
    for (int k = 0; k < 4; ++k)
      t.corners[k] = {d->p[k][0] - kApriltagPixelOffset, d->p[k][1] - kApriltagPixelOffset};
    t.centre = {d->c[0] - kApriltagPixelOffset, d->c[1] - kApriltagPixelOffset};
    Eigen::Matrix3d H;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) H(r, c) = MATD_EL(d->H, r, c);
    Eigen::Matrix3d shift = Eigen::Matrix3d::Identity();
    shift(0, 2) = shift(1, 2) = -kApriltagPixelOffset;
    t.H = shift * H;
    out.push_back(t);
  }
  std::sort(out.begin(), out.end(), [](const TagDetection& a, const TagDetection& b) {
    if (a.id != b.id) return a.id < b.id;
    if (a.corners[0].x() != b.corners[0].x()) return a.corners[0].x() < b.corners[0].x();
    return a.corners[0].y() < b.corners[0].y();
  });
  return out;
}

}  // namespace baseplan::perception
