#pragma once
// The printed pattern of a tag36h11 marker, from the apriltag library (apriltag_to_image). The tag
// renderer and the pose refinement on the image both take it from here, so both see the same code.

#include <opencv2/core.hpp>

#include <string>

namespace baseplan::perception {

struct Tag36h11Code {
  /// CV_8UC1, width x width cells (the white outer cell included), row 0 at the printed tag's top,
  /// column 0 at its left: 0 black, 255 white.
  cv::Mat cells;
  int width_at_border = 0;  ///< cells across the black square (whose edge is the tag's size)
};

/// The code of tag `id`. Throws InputError naming `source` and `field` for an id outside tag36h11.
Tag36h11Code tag36h11Code(int id, const std::string& source, const std::string& field);

}  // namespace baseplan::perception
