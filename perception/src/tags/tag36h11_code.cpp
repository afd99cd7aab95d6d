#include "tag36h11_code.h"

#include <memory>

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/common/image_u8.h>
#include <apriltag/tag36h11.h>
}

#include "baseplan/common/error.h"

namespace baseplan::perception {
namespace {

struct FamilyDeleter {
  void operator()(apriltag_family_t* f) const { tag36h11_destroy(f); }
};
struct ImageDeleter {
  void operator()(image_u8_t* im) const { image_u8_destroy(im); }
};

}  // namespace

Tag36h11Code tag36h11Code(int id, const std::string& source, const std::string& field) {
  std::unique_ptr<apriltag_family_t, FamilyDeleter> family(tag36h11_create());
  if (id < 0 || id >= static_cast<int>(family->ncodes))
    throw InputError::field(source, field,
                            "a tag36h11 id in 0.." + std::to_string(family->ncodes - 1),
                            std::to_string(id));
  std::unique_ptr<image_u8_t, ImageDeleter> image(apriltag_to_image(family.get(), id));
  Tag36h11Code code;
  code.width_at_border = family->width_at_border;
  code.cells = cv::Mat(image->height, image->width, CV_8UC1);
  for (int r = 0; r < image->height; ++r)
    for (int c = 0; c < image->width; ++c)
      code.cells.at<uint8_t>(r, c) = image->buf[r * image->stride + c];
  return code;
}

}  // namespace baseplan::perception
