#include "tag36h11_code.h"

#include "apriltag_handles.h"
#include "baseplan/common/error.h"

namespace baseplan::perception {
Tag36h11Code tag36h11Code(int id, const std::string& source, const std::string& field) {
  Tag36h11Family family(tag36h11_create());
  if (id < 0 || id >= static_cast<int>(family->ncodes))
    throw InputError::field(source, field,
                            "a tag36h11 id in 0.." + std::to_string(family->ncodes - 1),
                            std::to_string(id));
  AprilTagImage image(apriltag_to_image(family.get(), id));
  Tag36h11Code code;
  code.width_at_border = family->width_at_border;
  code.cells = cv::Mat(image->height, image->width, CV_8UC1);
  for (int r = 0; r < image->height; ++r)
    for (int c = 0; c < image->width; ++c)
      code.cells.at<uint8_t>(r, c) = image->buf[r * image->stride + c];
  return code;
}

}  // namespace baseplan::perception
