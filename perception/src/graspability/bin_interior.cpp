#include "baseplan/perception/bin_interior.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "baseplan/common/error.h"
#include "baseplan/perception/depth_image.h"

namespace baseplan::perception {
namespace {

double quantileOf(std::vector<float>& v, double p) {
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(p * v.size()));
  std::nth_element(v.begin(), v.begin() + i, v.end());
  return v[i];
}

cv::Mat disc(int r) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1}); }

}  // namespace

std::string BinInteriorOptions::validate() const {
  std::ostringstream s;
  if (!(rim_quantile > 0 && rim_quantile <= 1))
    s << "rim_quantile must be in (0, 1], got " << rim_quantile;
  else if (!(rim_band > 0))
    s << "rim_band must be > 0 [m], got " << rim_band;
  else if (!(floor_quantile >= 0 && floor_quantile < 1))
    s << "floor_quantile must be in [0, 1), got " << floor_quantile;
  else if (!(floor_band > 0))
    s << "floor_band must be > 0 [m], got " << floor_band;
  else if (!(min_floor_fraction >= 0 && min_floor_fraction <= 1))
    s << "min_floor_fraction must be in [0, 1], got " << min_floor_fraction;
  else if (!(open_radius >= 0))
    s << "open_radius must be >= 0 [m], got " << open_radius;
  else if (!(margin >= 0))
    s << "margin must be >= 0 [m], got " << margin;
  else if (!(object_height >= 0))
    s << "object_height must be >= 0 [m], got " << object_height;
  return s.str();
}

BinInterior findBinInterior(const cv::Mat& depth, const CameraIntrinsics& intrinsics,
                            const Eigen::Isometry3d& X_WorldCamera,
                            const BinInteriorOptions& options) {
  const std::string src = "findBinInterior";
  checkDepthImage(depth, intrinsics, src);
  if (const std::string e = options.validate(); !e.empty())
    throw InputError::field(src, "options", "valid options", e);

  BinInterior out;
  out.height = cv::Mat(depth.size(), CV_32FC1, cv::Scalar(NAN));
  std::vector<float> heights, depths;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const float z = depth.at<float>(v, u);
      if (!(std::isfinite(z) && z > 0)) continue;
      const float h = static_cast<float>((X_WorldCamera * intrinsics.backProject(u, v, z)).z());
      out.height.at<float>(v, u) = h;
      heights.push_back(h);
      depths.push_back(z);
    }
  out.mask = cv::Mat::zeros(depth.size(), CV_8UC1);
  out.rim = cv::Mat::zeros(depth.size(), CV_8UC1);
  out.objects = cv::Mat::zeros(depth.size(), CV_8UC1);
  if (heights.empty()) {
    out.status = BinInterior::Status::NoValidDepth;
    out.message = "no valid depth pixel";
    return out;
  }
  out.rim_height = quantileOf(heights, options.rim_quantile);
  const double floor_guess = quantileOf(heights, options.floor_quantile);
  const double px_per_m = intrinsics.fx / quantileOf(depths, 0.5);
  // NaN compares false, so invalid pixels are neither rim nor floor.
  out.rim = out.height > (out.rim_height - options.rim_band);
  cv::Mat floor = (out.height > floor_guess - options.floor_band) &
                  (out.height < floor_guess + options.floor_band);
  const int ro = static_cast<int>(std::lround(options.open_radius * px_per_m));
  if (ro > 0) cv::morphologyEx(floor, floor, cv::MORPH_OPEN, disc(ro));
  // Floor regions of at least min_floor_fraction of the largest one; the interior is their convex
  // hull (parts touching the walls split the visible floor into several regions).
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(floor, labels, stats, centroids, 8, CV_32S);
  int best_area = 0;
  for (int l = 1; l < n; ++l) best_area = std::max(best_area, stats.at<int>(l, cv::CC_STAT_AREA));
  if (best_area == 0) {
    out.status = BinInterior::Status::NoFloor;
    out.message = "no bin floor region (heights within " + std::to_string(options.floor_band) +
                  " m of " + std::to_string(floor_guess) + " m)";
    return out;
  }
  cv::Mat kept = cv::Mat::zeros(depth.size(), CV_8UC1);
  int floor_area = 0;
  for (int l = 1; l < n; ++l)
    if (stats.at<int>(l, cv::CC_STAT_AREA) >= options.min_floor_fraction * best_area) {
      kept.setTo(255, labels == l);
      floor_area += stats.at<int>(l, cv::CC_STAT_AREA);
    }
  std::vector<cv::Point> points, hull;
  cv::findNonZero(kept, points);
  cv::convexHull(points, hull);
  cv::fillConvexPoly(out.mask, hull, cv::Scalar(255));
  const int rm = static_cast<int>(std::lround(options.margin * px_per_m));
  if (rm > 0) cv::erode(out.mask, out.mask, disc(rm));
  out.area = cv::countNonZero(out.mask);
  std::vector<float> inside;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u)
      if (out.mask.at<uint8_t>(v, u) && std::isfinite(out.height.at<float>(v, u)))
        inside.push_back(out.height.at<float>(v, u));
  out.floor_height = inside.empty() ? 0 : quantileOf(inside, 0.05);
  out.objects = out.mask & (out.height > out.floor_height + options.object_height);
  out.rim &= ~out.mask;  // tall parts inside the bin are not rim
  std::ostringstream msg;
  msg << "interior of " << out.area << " px (hull of " << floor_area << " floor px), rim at "
      << out.rim_height << " m, floor at " << out.floor_height << " m";
  out.message = msg.str();
  return out;
}

const char* toString(BinInterior::Status status) {
  switch (status) {
    case BinInterior::Status::Ok:
      return "ok";
    case BinInterior::Status::NoValidDepth:
      return "no_valid_depth";
    case BinInterior::Status::NoFloor:
      return "no_floor";
  }
  return "?";
}

}  // namespace baseplan::perception
