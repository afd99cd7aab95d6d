#include "baseplan/perception/camera_intrinsics.h"

#include <cmath>

namespace baseplan::perception {

std::string CameraIntrinsics::validate() const {
  if (width <= 0 || height <= 0)
    return "width and height: expected positive, got " + std::to_string(width) + " x " +
           std::to_string(height);
  if (!(fx > 0) || !(fy > 0) || !std::isfinite(fx) || !std::isfinite(fy))
    return "fx, fy: expected positive focal lengths, got " + std::to_string(fx) + ", " +
           std::to_string(fy);
  if (!std::isfinite(cx) || !std::isfinite(cy)) return "cx, cy: expected finite numbers";
  return {};
}

}  // namespace baseplan::perception
