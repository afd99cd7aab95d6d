#pragma once
// Owning handles for the AprilTag library's C objects (private to perception/src/tags).

#include <memory>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/common/image_u8.h>
#include <apriltag/common/zarray.h>
#include <apriltag/tag36h11.h>
}

namespace baseplan::perception {

// One deleter, overloaded per C type, each overload calling the library's own destroy function (a
// zarray_t is always the detections of apriltag_detector_detect(): the only zarray baseplan owns).
struct AprilTagDeleter {
  void operator()(apriltag_detector_t* d) const { apriltag_detector_destroy(d); }
  void operator()(apriltag_family_t* f) const { tag36h11_destroy(f); }
  void operator()(image_u8_t* im) const { image_u8_destroy(im); }
  void operator()(zarray_t* z) const { apriltag_detections_destroy(z); }
};
/// apriltag_detector_create()'s detector.
using AprilTagDetector = std::unique_ptr<apriltag_detector_t, AprilTagDeleter>;
/// tag36h11_create()'s family (the only family baseplan uses).
using Tag36h11Family = std::unique_ptr<apriltag_family_t, AprilTagDeleter>;
/// image_u8_create()'s (or apriltag_to_image()'s) image.
using AprilTagImage = std::unique_ptr<image_u8_t, AprilTagDeleter>;
/// apriltag_detector_detect()'s detections (destroyed with apriltag_detections_destroy()).
using AprilTagDetections = std::unique_ptr<zarray_t, AprilTagDeleter>;

}  // namespace baseplan::perception
