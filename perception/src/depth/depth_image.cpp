#include "baseplan/perception/depth_image.h"

#include <cmath>

#include "baseplan/common/error.h"

namespace baseplan::perception {

std::string cvTypeName(const cv::Mat& m) {
  static const char* depths[] = {"8U", "8S", "16U", "16S", "32S", "32F", "64F", "16F"};
  return std::string("CV_") + depths[m.depth()] + "C" + std::to_string(m.channels());
}

void checkDepthImage(const cv::Mat& depth, const std::string& source) {
  if (depth.empty())
    throw InputError::field(source, "depth image", "a non-empty CV_32FC1 image", "an empty image");
  if (depth.type() != CV_32FC1)
    throw InputError::field(source, "depth image type", "CV_32FC1 (float metres)",
                            cvTypeName(depth));
}

void checkDepthImage(const cv::Mat& depth, const CameraIntrinsics& K, const std::string& source) {
  if (auto e = K.validate(); !e.empty()) throw InputError(source + ": intrinsics: " + e);
  checkDepthImage(depth, source);
  if (depth.cols != K.width || depth.rows != K.height)
    throw InputError::field(
        source, "depth image size",
        std::to_string(K.width) + " x " + std::to_string(K.height) + " (the intrinsics)",
        std::to_string(depth.cols) + " x " + std::to_string(depth.rows));
}

int countValidDepth(const cv::Mat& depth) {
  int n = 0;
  for (int v = 0; v < depth.rows; ++v) {
    const float* row = depth.ptr<float>(v);
    for (int u = 0; u < depth.cols; ++u) n += std::isfinite(row[u]) ? 1 : 0;
  }
  return n;
}

}  // namespace baseplan::perception
