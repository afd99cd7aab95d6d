#include "baseplan/perception/graspability_overlay.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

#include "baseplan/common/error.h"

namespace baseplan::perception {

PixelOffsets fingerPixels(const ImageGrasp& g, const GraspabilityResult& result,
                          const HandModel& hand) {
  const HandMasks m = makeHandMasks(hand, g.theta, result.px_per_m);
  PixelOffsets out;
  const cv::Point c(static_cast<int>(std::lround(g.u)), static_cast<int>(std::lround(g.v)));
  for (const auto& p : m.collision) out.push_back(c + p);
  return out;
}

cv::Mat drawGraspabilityOverlay(const cv::Mat& depth, const GraspabilityResult& result,
                                const HandModel& hand, const cv::Mat& roi) {
  if (depth.empty() || depth.type() != CV_32FC1)
    throw InputError::field("drawGraspabilityOverlay", "depth", "a CV_32FC1 image",
                            depth.empty() ? "an empty image" : "another type");
  // Grey: z_top -> 255, z_top + 0.15 m -> 0; invalid black.
  cv::Mat grey(depth.size(), CV_8UC1, cv::Scalar(0));
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const float z = depth.at<float>(v, u);
      if (std::isfinite(z) && z > 0)
        grey.at<uint8_t>(v, u) =
            cv::saturate_cast<uint8_t>(255.0 * (1.0 - (z - result.z_top) / 0.15));
    }
  cv::Mat out;
  cv::cvtColor(grey, out, cv::COLOR_GRAY2BGR);
  if (!roi.empty()) {
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(roi.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(out, contours, -1, cv::Scalar(0, 255, 255), 1);
  }
  for (const auto& g : result.grasps) {
    for (const auto& p : fingerPixels(g, result, hand))
      if (p.x >= 0 && p.y >= 0 && p.x < out.cols && p.y < out.rows)
        out.at<cv::Vec3b>(p) = cv::Vec3b(0, 0, 255);
    const HandMasks m = makeHandMasks(hand, g.theta, result.px_per_m);
    const cv::Point c(static_cast<int>(std::lround(g.u)), static_cast<int>(std::lround(g.v)));
    cv::line(out, c - m.finger_offset, c + m.finger_offset, cv::Scalar(0, 255, 0), 1);
    cv::circle(out, c, 1, cv::Scalar(255, 0, 0), cv::FILLED);
  }
  return out;
}

}  // namespace baseplan::perception
