#include "baseplan/perception/hand_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "baseplan/common/error.h"

namespace baseplan::perception {
namespace {

bool positive(double x) { return std::isfinite(x) && x > 0; }

bool lessYX(const cv::Point& a, const cv::Point& b) {
  return a.y < b.y || (a.y == b.y && a.x < b.x);
}

void sortUnique(PixelOffsets& p) {
  std::sort(p.begin(), p.end(), lessYX);
  p.erase(std::unique(p.begin(), p.end()), p.end());
}

// Half extent (in px) of a region `length_m` long that covers 2h + 1 pixels.
int halfExtent(double length_m, double px_per_m) {
  return std::max(0, static_cast<int>(std::lround((length_m * px_per_m - 1.0) / 2.0)));
}

}  // namespace

std::string HandModel::validate() const {
  std::ostringstream s;
  if (!positive(opening_width))
    s << "opening_width must be > 0 [m], got " << opening_width;
  else if (!positive(finger_width))
    s << "finger_width must be > 0 [m], got " << finger_width;
  else if (!positive(finger_thickness))
    s << "finger_thickness must be > 0 [m], got " << finger_thickness;
  else if (!(contact_width >= 0 && contact_width <= finger_width))
    s << "contact_width must be in [0, finger_width] [m], got " << contact_width;
  else if (!std::isfinite(insertion_depth) || insertion_depth < 0)
    s << "insertion_depth must be >= 0 [m], got " << insertion_depth;
  return s.str();
}

PixelOffsets digitalSegment(int half, double angle) {
  // The half t >= 0, made 4-connected (a diagonal step gets the pixel (next.x, prev.y) in between,
  // so Minkowski sums of two segments have no holes), then mirrored: the segment is point
  // symmetric, and angle + pi gives the same set.
  const double c = std::cos(angle), s = std::sin(angle);
  PixelOffsets half_segment{{0, 0}};
  for (int k = 1; k <= 2 * half; ++k) {
    const double t = 0.5 * k;
    const cv::Point q(static_cast<int>(std::lround(t * c)), static_cast<int>(std::lround(t * s)));
    const cv::Point p = half_segment.back();
    if (q == p) continue;
    if (q.x != p.x && q.y != p.y) half_segment.emplace_back(q.x, p.y);
    half_segment.push_back(q);
  }
  PixelOffsets out;
  for (const auto& p : half_segment) {
    out.push_back(p);
    out.push_back(-p);
  }
  sortUnique(out);
  return out;
}

PixelOffsets minkowskiSum(const PixelOffsets& a, const PixelOffsets& b) {
  PixelOffsets out;
  out.reserve(a.size() * b.size());
  for (const auto& p : a)
    for (const auto& q : b) out.push_back(p + q);
  sortUnique(out);
  return out;
}

HandMasks makeHandMasks(const HandModel& hand, double theta, double px_per_m) {
  if (const std::string e = hand.validate(); !e.empty())
    throw InputError::field("makeHandMasks", "hand", "a valid hand model", e);
  if (!positive(px_per_m))
    throw InputError::field("makeHandMasks", "px_per_m", "> 0", std::to_string(px_per_m));
  HandMasks m;
  m.theta = theta;
  m.half_opening = halfExtent(hand.opening_width, px_per_m);
  m.half_width = halfExtent(hand.finger_width, px_per_m);
  m.half_contact_width = halfExtent(hand.contact_width, px_per_m);
  m.half_thickness = halfExtent(hand.finger_thickness, px_per_m);
  const double d = m.half_opening + 1 + m.half_thickness;  // finger centre along u [px]
  m.finger_offset = {static_cast<int>(std::lround(d * std::cos(theta))),
                     static_cast<int>(std::lround(d * std::sin(theta)))};
  m.seg_u_opening = digitalSegment(m.half_opening, theta);
  m.seg_u_thickness = digitalSegment(m.half_thickness, theta);
  m.seg_v_width = digitalSegment(m.half_width, theta + M_PI / 2);
  m.seg_v_contact = digitalSegment(m.half_contact_width, theta + M_PI / 2);
  m.contact = minkowskiSum(m.seg_u_opening, m.seg_v_contact);
  m.finger = minkowskiSum(m.seg_u_thickness, m.seg_v_width);
  m.collision.clear();
  for (const auto& p : m.finger) {
    m.collision.push_back(p + m.finger_offset);
    m.collision.push_back(p - m.finger_offset);
  }
  sortUnique(m.collision);
  return m;
}

cv::Mat offsetsToKernel(const PixelOffsets& offsets, cv::Point* anchor) {
  int r = 0;
  for (const auto& p : offsets) r = std::max({r, std::abs(p.x), std::abs(p.y)});
  cv::Mat k = cv::Mat::zeros(2 * r + 1, 2 * r + 1, CV_8UC1);
  for (const auto& p : offsets) k.at<uint8_t>(p.y + r, p.x + r) = 1;
  if (anchor) *anchor = {r, r};
  return k;
}

}  // namespace baseplan::perception
