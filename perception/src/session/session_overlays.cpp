#include "baseplan/session/session_overlays.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "baseplan/common/error.h"
#include "baseplan/perception/graspability_overlay.h"

namespace baseplan::session {

using namespace perception;

namespace {

cv::Point px(const Eigen::Vector2d& p) {
  return {static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))};
}

cv::Scalar scalar(const cv::Vec3b& c) { return cv::Scalar(c[0], c[1], c[2]); }

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// Text on a black box whose top-left corner is `corner` (LINE_8: the text pixels are exactly
// `colour`).
void label(cv::Mat& bgr, const std::string& text, cv::Point corner, double scale,
           const cv::Vec3b& colour) {
  int base = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &base);
  cv::rectangle(bgr, cv::Rect(corner, cv::Size(size.width + 4, size.height + base + 4)),
                cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(bgr, text, corner + cv::Point(2, size.height + 2), kFont, scale, scalar(colour), 1,
              cv::LINE_8);
}

std::string metres(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f m", v);
  return buffer;
}

}  // namespace

bool projectAxes(const Eigen::Isometry3d& X_CameraFrame, const CameraIntrinsics& K, double length,
                 std::array<Eigen::Vector2d, 4>& pixels) {
  const Eigen::Vector3d points[4] = {X_CameraFrame * Eigen::Vector3d::Zero(),
                                     X_CameraFrame * Eigen::Vector3d(length, 0, 0),
                                     X_CameraFrame * Eigen::Vector3d(0, length, 0),
                                     X_CameraFrame * Eigen::Vector3d(0, 0, length)};
  for (int i = 0; i < 4; ++i) {
    if (!(points[i].z() > 1e-6)) return false;
    pixels[i] = K.project(points[i]);
  }
  return true;
}

cv::Rect tagLabelBox(const TagDetection& d, const cv::Size& text, const cv::Size& image) {
  double lo_u = d.corners[0].x(), hi_u = lo_u, lo_v = d.corners[0].y(), hi_v = lo_v;
  for (const Eigen::Vector2d& c : d.corners) {
    lo_u = std::min(lo_u, c.x()), hi_u = std::max(hi_u, c.x());
    lo_v = std::min(lo_v, c.y()), hi_v = std::max(hi_v, c.y());
  }
  const int gap = 4;
  const int left = std::clamp(static_cast<int>(std::floor(lo_u)), 0,
                              std::max(0, image.width - text.width));
  const int above = static_cast<int>(std::floor(lo_v)) - gap - text.height;
  if (above >= 0) return {left, above, text.width, text.height};
  const int below = static_cast<int>(std::ceil(hi_v)) + gap;
  if (below + text.height <= image.height) return {left, below, text.width, text.height};
  const int beside = static_cast<int>(std::floor(lo_u)) - gap - text.width;
  return {std::max(0, beside), std::clamp(static_cast<int>(lo_v), 0, image.height - 1),
          text.width, text.height};
}

cv::Mat drawTagOverlay(const cv::Mat& grey, const std::vector<TagDetection>& detections,
                       int tray_tag_id, const std::vector<TagPose>& tag_poses,
                       const CameraIntrinsics& K, double axis_length) {
  if (grey.empty() || grey.type() != CV_8UC1)
    throw InputError::field("drawTagOverlay", "grey", "a CV_8UC1 image", "another image");
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  for (const TagDetection& d : detections) {
    const bool mine = d.id == tray_tag_id;
    for (int k = 0; k < 4; ++k)
      cv::line(bgr, px(d.corners[k]), px(d.corners[(k + 1) % 4]),
               mine ? cv::Scalar(0, 200, 0) : cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
  }
  for (const TagPose& pose : tag_poses) {
    std::array<Eigen::Vector2d, 4> p;
    if (!projectAxes(pose.X_CameraTag, K, axis_length, p)) continue;
    const cv::Vec3b colours[3] = {kAxisX, kAxisY, kAxisZ};
    for (int a = 0; a < 3; ++a) cv::line(bgr, px(p[0]), px(p[a + 1]), scalar(colours[a]), 2);
  }
  // Labels last, beside each tag: nothing is painted over a tag's face but its axes.
  for (const TagDetection& d : detections) {
    const std::string text = "id " + std::to_string(d.id) + (d.id == tray_tag_id ? " (tray)" : "");
    int base = 0;
    const cv::Size t = cv::getTextSize(text, kFont, 0.45, 1, &base);
    const cv::Rect box = tagLabelBox(d, cv::Size(t.width + 4, t.height + base + 4), bgr.size());
    label(bgr, text, box.tl(), 0.45, kTagLabel);
  }
  return bgr;
}

DepthRange validDepthRange(const cv::Mat& depth) {
  DepthRange r;
  bool any = false;
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const float z = depth.at<float>(v, u);
      if (!(std::isfinite(z) && z > 0)) continue;
      r.near_m = any ? std::min(r.near_m, static_cast<double>(z)) : z;
      r.far_m = any ? std::max(r.far_m, static_cast<double>(z)) : z;
      any = true;
    }
  return r;
}

cv::Vec3b depthColour(double z, const DepthRange& range) {
  const double span = range.far_m - range.near_m;
  const int index =
      span > 0 ? std::clamp(static_cast<int>(std::lround(255.0 * (range.far_m - z) / span)), 0, 255)
               : 255;
  cv::Mat one(1, 1, CV_8UC1, cv::Scalar(index)), colour;
  cv::applyColorMap(one, colour, cv::COLORMAP_VIRIDIS);
  return colour.at<cv::Vec3b>(0, 0);
}

cv::Mat drawBoxOverlay(const cv::Mat& depth, const std::vector<FittedCuboid>& boxes,
                       const std::vector<std::string>& ids, const Eigen::Isometry3d& X_TrayCamera,
                       const CameraIntrinsics& K) {
  if (depth.empty() || depth.type() != CV_32FC1)
    throw InputError::field("drawBoxOverlay", "depth", "a CV_32FC1 image", "another image");
  if (ids.size() != boxes.size())
    throw InputError::field("drawBoxOverlay", "ids", std::to_string(boxes.size()) + " ids",
                            std::to_string(ids.size()));
  const DepthRange range = validDepthRange(depth);
  // One colour-map lookup per index, the same as depthColour.
  cv::Mat indices(1, 256, CV_8UC1), lut;
  for (int i = 0; i < 256; ++i) indices.at<uint8_t>(0, i) = static_cast<uint8_t>(i);
  cv::applyColorMap(indices, lut, cv::COLORMAP_VIRIDIS);
  const double span = range.far_m - range.near_m;
  auto indexOf = [&](double z) {
    return span > 0
               ? std::clamp(static_cast<int>(std::lround(255.0 * (range.far_m - z) / span)), 0, 255)
               : 255;
  };
  cv::Mat bgr(depth.rows, depth.cols + kColourBarPanel, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int v = 0; v < depth.rows; ++v)
    for (int u = 0; u < depth.cols; ++u) {
      const float z = depth.at<float>(v, u);
      if (std::isfinite(z) && z > 0) bgr.at<cv::Vec3b>(v, u) = lut.at<cv::Vec3b>(0, indexOf(z));
    }
  // Colour bar: row r shows the depth near + span * r / (rows - 1).
  for (int r = 0; r < depth.rows; ++r) {
    const double z = range.near_m + (depth.rows > 1 ? span * r / (depth.rows - 1) : 0.0);
    for (int c = kColourBarLeft; c < kColourBarRight; ++c)
      bgr.at<cv::Vec3b>(r, depth.cols + c) = lut.at<cv::Vec3b>(0, indexOf(z));
  }
  const int text_x = depth.cols + kColourBarRight + 3;
  cv::putText(bgr, "depth", cv::Point(text_x, depth.rows / 2), kFont, 0.4,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  cv::putText(bgr, metres(range.near_m), cv::Point(text_x, 12), kFont, 0.35,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  cv::putText(bgr, metres(range.far_m), cv::Point(text_x, depth.rows - 4), kFont, 0.35,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);

  cv::Mat image = bgr(cv::Rect(0, 0, depth.cols, depth.rows));  // boxes stay off the bar
  const Eigen::Isometry3d X_CameraTray = X_TrayCamera.inverse();
  const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                            {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (size_t b = 0; b < boxes.size(); ++b) {
    std::vector<cv::Point> corners;
    bool visible = true;
    for (int i = 0; i < 8 && visible; ++i) {
      const Eigen::Vector3d s((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
      const Eigen::Vector3d c = X_CameraTray * (boxes[b].X_TrayBox * s.cwiseProduct(boxes[b].size));
      visible = c.z() > 1e-6;
      if (visible) corners.push_back(px(K.project(c)));
    }
    if (!visible) continue;
    for (const auto& e : edges)
      cv::line(image, corners[e[0]], corners[e[1]], cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
    const Eigen::Vector3d top =
        X_CameraTray * (boxes[b].X_TrayBox * Eigen::Vector3d(0, 0, 0.5 * boxes[b].size.z()));
    if (top.z() > 1e-6) {
      int base = 0;
      const cv::Size t = cv::getTextSize(ids[b], kFont, 0.4, 1, &base);
      const cv::Point c = px(K.project(top));
      label(image, ids[b], c - cv::Point(t.width / 2 + 2, t.height / 2 + 2), 0.4,
            cv::Vec3b(255, 255, 255));
    }
  }
  return bgr;
}

cv::Mat drawGraspOverlay(const cv::Mat& depth, const GraspabilityResult& result,
                         const HandModel& hand, const cv::Mat& roi,
                         const std::vector<bool>& dropped) {
  if (!dropped.empty() && dropped.size() != result.grasps.size())
    throw InputError::field("drawGraspOverlay", "dropped",
                            std::to_string(result.grasps.size()) + " flags",
                            std::to_string(dropped.size()));
  GraspabilityResult none = result;
  none.grasps.clear();
  const cv::Mat base = drawGraspabilityOverlay(depth, none, hand, roi);  // grey depth + interior
  cv::Mat out(base.rows + kGraspLegendHeight, base.cols, CV_8UC3, cv::Scalar(0, 0, 0));
  base.copyTo(out(cv::Rect(0, 0, base.cols, base.rows)));
  cv::Mat image = out(cv::Rect(0, 0, base.cols, base.rows));
  auto isDropped = [&](size_t i) { return !dropped.empty() && dropped[i]; };
  int kept = 0, gone = 0;
  // Kept grasps first, dropped ones on top (so a dropped grasp is never hidden by a kept one).
  for (int pass = 0; pass < 2; ++pass)
    for (size_t i = 0; i < result.grasps.size(); ++i) {
      const bool d = isDropped(i);
      if (d != (pass == 1)) continue;
      (d ? gone : kept) += 1;
      const ImageGrasp& g = result.grasps[i];
      for (const cv::Point& p : fingerPixels(g, result, hand))
        if (p.x >= 0 && p.y >= 0 && p.x < image.cols && p.y < image.rows)
          image.at<cv::Vec3b>(p) = d ? kDroppedGrasp : cv::Vec3b(0, 0, 255);
      const HandMasks m = makeHandMasks(hand, g.theta, result.px_per_m);
      const cv::Point c(static_cast<int>(std::lround(g.u)), static_cast<int>(std::lround(g.v)));
      cv::line(image, c - m.finger_offset, c + m.finger_offset,
               d ? scalar(kDroppedGrasp) : cv::Scalar(0, 255, 0), 1);
      cv::circle(image, c, d ? 2 : 1, d ? scalar(kDroppedGrasp) : scalar(kKeptGraspCentre),
                 cv::FILLED);
    }
  // Legend: a sample of each kind and its count.
  const int y = base.rows + kGraspLegendHeight / 2;
  cv::line(out, {6, y}, {26, y}, cv::Scalar(0, 255, 0), 1);
  cv::rectangle(out, cv::Rect(4, y - 4, 3, 9), cv::Scalar(0, 0, 255), cv::FILLED);
  cv::rectangle(out, cv::Rect(25, y - 4, 3, 9), cv::Scalar(0, 0, 255), cv::FILLED);
  cv::circle(out, {16, y}, 1, scalar(kKeptGraspCentre), cv::FILLED);
  cv::putText(out, "kept: " + std::to_string(kept), {34, y + 5}, kFont, 0.4,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  const int x = 140;
  cv::line(out, {x, y}, {x + 20, y}, scalar(kDroppedGrasp), 1);
  cv::circle(out, {x + 10, y}, 2, scalar(kDroppedGrasp), cv::FILLED);
  cv::putText(out, "dropped, group unreachable: " + std::to_string(gone),
              {x + 28, y + 5}, kFont, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return out;
}

}  // namespace baseplan::session
