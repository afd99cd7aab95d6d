#pragma once
// Owning handles for the AprilTag library's C objects (private to perception/src/tags).

#include <memory>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/common/image_u8.h>
#include <apriltag/tag36h11.h>
}

namespace baseplan::perception {

struct AprilTagFamilyDeleter {
  void operator()(apriltag_family_t* f) const { tag36h11_destroy(f); }
};
struct AprilTagImageDeleter {
  void operator()(image_u8_t* im) const { image_u8_destroy(im); }
};
/// tag36h11_create()'s family, destroyed with tag36h11_destroy().
using Tag36h11Family = std::unique_ptr<apriltag_family_t, AprilTagFamilyDeleter>;
/// image_u8_create()'s image, destroyed with image_u8_destroy().
using AprilTagImage = std::unique_ptr<image_u8_t, AprilTagImageDeleter>;

}  // namespace baseplan::perception
