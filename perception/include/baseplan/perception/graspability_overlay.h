#pragma once
// Inspection images of a graspability result: the depth as grey (near = bright), the ROI outline,
// and each grasp drawn as its two finger footprints (red) joined by the closing axis (green).

#include <opencv2/core.hpp>

#include "baseplan/perception/graspability.h"

namespace baseplan::perception {

/// A CV_8UC3 BGR overlay of `result` on `depth` (CV_32FC1 [m]); `roi` (CV_8UC1, may be empty) is
/// outlined in yellow. Finger footprints use the hand's masks at result.px_per_m.
cv::Mat drawGraspabilityOverlay(const cv::Mat& depth, const GraspabilityResult& result,
                                const HandModel& hand, const cv::Mat& roi = {});

/// The pixels of both finger footprints of grasp `g` (the hand's collision mask at g's rotation and
/// result.px_per_m, centred at g's pixel), clipped to nothing: may lie outside the image.
PixelOffsets fingerPixels(const ImageGrasp& g, const GraspabilityResult& result,
                          const HandModel& hand);

}  // namespace baseplan::perception
