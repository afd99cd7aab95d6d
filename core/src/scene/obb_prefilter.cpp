#include "obb_prefilter.h"

#include <algorithm>
#include <cmath>

namespace baseplan::scene::detail {

Obb Obb::at(const Eigen::Isometry3d& X_MapShape, const Eigen::Vector3d& half) {
  Obb o;
  o.centre = X_MapShape.translation();
  o.axes = X_MapShape.linear();
  o.half = half;
  return o;
}

void Obb::bounds(Eigen::Vector3d& lo, Eigen::Vector3d& hi) const {
  const Eigen::Vector3d r = axes.cwiseAbs() * half;
  lo = centre - r;
  hi = centre + r;
}

bool obbSeparated(const Obb& a, const Obb& b, double margin) {
  // R = A^T B (b's axes in a's frame), t = a-frame offset of b's centre.
  const Eigen::Matrix3d R = a.axes.transpose() * b.axes;
  const Eigen::Vector3d t = a.axes.transpose() * (b.centre - a.centre);
  // |R| plus a small term so that nearly parallel edges (cross products near zero) never make a
  // cross axis look separating through rounding.
  const Eigen::Matrix3d AR = R.cwiseAbs().array() + 1e-12;
  const Eigen::Vector3d& ha = a.half;
  const Eigen::Vector3d& hb = b.half;
  for (int i = 0; i < 3; ++i)  // a's face axes
    if (std::abs(t[i]) > ha[i] + AR.row(i).dot(hb) + margin) return true;
  for (int j = 0; j < 3; ++j)  // b's face axes
    if (std::abs(t.dot(R.col(j))) > AR.col(j).dot(ha) + hb[j] + margin) return true;
  // Edge-edge axes A_i x B_j (length <= 1: a gap along them is a lower bound of the true gap).
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ha[i1] * AR(i2, j) + ha[i2] * AR(i1, j);
      const double rb = hb[j1] * AR(i, j2) + hb[j2] * AR(i, j1);
      const double tl = std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j));
      if (tl > ra + rb + margin) return true;
    }
  }
  return false;
}

bool obbSurelyOverlap(const Obb& a, const Obb& b, double margin) {
  const Eigen::Matrix3d R = a.axes.transpose() * b.axes;
  const Eigen::Vector3d t = a.axes.transpose() * (b.centre - a.centre);
  const Eigen::Matrix3d AR = R.cwiseAbs();
  const Eigen::Vector3d& ha = a.half;
  const Eigen::Vector3d& hb = b.half;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) >= ha[i] + AR.row(i).dot(hb) - margin) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) >= AR.col(j).dot(ha) + hb[j] - margin) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      // The overlap along the unit axis is (ra + rb - tl) / |A_i x B_j|. Exactly parallel edges
      // (length 0) never pass: FCL decides those pairs.
      const double length = std::sqrt(std::max(0.0, 1.0 - R(i, j) * R(i, j)));
      const double ra = ha[i1] * AR(i2, j) + ha[i2] * AR(i1, j);
      const double rb = hb[j1] * AR(i, j2) + hb[j2] * AR(i, j1);
      const double tl = std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j));
      if (tl >= ra + rb - margin * length) return false;
    }
  }
  return true;
}

int ObbScene::add(const Obb& box, std::intptr_t tag) {
  boxes_.push_back(box);
  tags_.push_back(tag);
  Eigen::Vector3d lo, hi;
  box.bounds(lo, hi);
  lo_.push_back(lo);
  hi_.push_back(hi);
  return static_cast<int>(boxes_.size()) - 1;
}

void ObbScene::finish() {
  bins_.clear();
  if (boxes_.empty()) {
    nx_ = ny_ = 0;
    return;
  }
  double x1 = -INFINITY, y1 = -INFINITY;
  x0_ = y0_ = INFINITY;
  for (size_t k = 0; k < boxes_.size(); ++k) {
    x0_ = std::min(x0_, lo_[k].x()), y0_ = std::min(y0_, lo_[k].y());
    x1 = std::max(x1, hi_[k].x()), y1 = std::max(y1, hi_[k].y());
  }
  nx_ = std::max(1, static_cast<int>(std::ceil((x1 - x0_) / bin_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((y1 - y0_) / bin_)));
  bins_.assign(static_cast<size_t>(nx_) * ny_, {});
  for (size_t k = 0; k < boxes_.size(); ++k) {
    const int ix0 = std::clamp(static_cast<int>(std::floor((lo_[k].x() - x0_) / bin_)), 0, nx_ - 1);
    const int ix1 = std::clamp(static_cast<int>(std::floor((hi_[k].x() - x0_) / bin_)), 0, nx_ - 1);
    const int iy0 = std::clamp(static_cast<int>(std::floor((lo_[k].y() - y0_) / bin_)), 0, ny_ - 1);
    const int iy1 = std::clamp(static_cast<int>(std::floor((hi_[k].y() - y0_) / bin_)), 0, ny_ - 1);
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) bins_[iy * nx_ + ix].push_back(static_cast<int>(k));
  }
}

bool ObbScene::mayTouch(const Obb& query, std::intptr_t exclude_tag, double margin,
                        ObbQueryScratch& s) const {
  s.maybe.clear();
  if (boxes_.empty()) return false;
  if (s.stamp.size() != boxes_.size()) {
    s.stamp.assign(boxes_.size(), 0);
    s.query = 0;
  }
  if (++s.query == 0) {  // wrapped: reset the stamps
    std::fill(s.stamp.begin(), s.stamp.end(), 0);
    s.query = 1;
  }
  Eigen::Vector3d lo, hi;
  query.bounds(lo, hi);
  lo.array() -= margin;
  hi.array() += margin;
  const int ix0 = static_cast<int>(std::floor((lo.x() - x0_) / bin_));
  const int ix1 = static_cast<int>(std::floor((hi.x() - x0_) / bin_));
  const int iy0 = static_cast<int>(std::floor((lo.y() - y0_) / bin_));
  const int iy1 = static_cast<int>(std::floor((hi.y() - y0_) / bin_));
  for (int iy = std::max(0, iy0); iy <= std::min(ny_ - 1, iy1); ++iy)
    for (int ix = std::max(0, ix0); ix <= std::min(nx_ - 1, ix1); ++ix)
      for (int k : bins_[iy * nx_ + ix]) {
        if (s.stamp[k] == s.query) continue;
        s.stamp[k] = s.query;
        if (tags_[k] == exclude_tag) continue;
        if ((lo.array() > hi_[k].array()).any() || (hi.array() < lo_[k].array()).any()) continue;
        if (!obbSeparated(query, boxes_[k], margin)) s.maybe.push_back(k);
      }
  std::sort(s.maybe.begin(), s.maybe.end());
  return !s.maybe.empty();
}

}  // namespace baseplan::scene::detail
