#pragma once
// What a checker's answers depended on, recorded while they are given
// (ConfigurationChecker::setRecord): for a cache that must know when the answers would change.
//
// A query that finds a collision depends only on the scene primitive it hit: the answer holds while
// that primitive is there, unchanged (hits(), by the checker's primitive index). A query that finds
// no collision depends on every primitive that meets the robot shapes it tested: it holds while the
// primitives meeting those shapes are the same. The record keeps the union of those shapes'
// axis-aligned boxes on a 2.5D column map — square xy bins of bin() metres, each with the z range
// covered — which contains them all (conservative). So when the primitives meeting the column
// map and the hit primitives are unchanged, every recorded answer is unchanged.
//
// Frames: Map. Units: m. Not thread-safe: one record per thread, merged afterwards.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace baseplan::validity {

class QueryRecord {
 public:
  /// One non-empty bin: xy indices (Map x = ix * bin ... (ix + 1) * bin) and its z range [m].
  struct Column {
    int ix = 0, iy = 0;
    double zlo = 0.0, zhi = 0.0;
  };

  explicit QueryRecord(double bin = 0.05) : bin_(bin) {}

  double bin() const { return bin_; }
  bool empty() const { return columns_ == 0 && hits_.empty(); }

  /// A query without collision tested a shape within the box [lo, hi].
  void addFree(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    const int x0 = index(lo.x()), x1 = index(hi.x()), y0 = index(lo.y()), y1 = index(hi.y());
    reserve(x0, x1, y0, y1);
    for (int iy = y0; iy <= y1; ++iy) {
      const std::size_t row = static_cast<std::size_t>(iy - iy0_) * nx_;
      for (int ix = x0; ix <= x1; ++ix) {
        const std::size_t k = row + (ix - ix0_);
        if (zlo_[k] > zhi_[k]) ++columns_;
        zlo_[k] = std::min(zlo_[k], lo.z());
        zhi_[k] = std::max(zhi_[k], hi.z());
      }
    }
  }

  /// A query found a collision with the checker's primitive `primitive`.
  void addHit(int primitive) {
    if (primitive < 0) return;
    if (static_cast<std::size_t>(primitive) >= hit_flags_.size())
      hit_flags_.resize(primitive + 1, 0);
    if (!hit_flags_[primitive]) {
      hit_flags_[primitive] = 1;
      hits_.push_back(primitive);
    }
  }

  void merge(const QueryRecord& other) {
    for (const Column& c : other.columns()) {
      if (other.bin_ == bin_) {
        reserve(c.ix, c.ix, c.iy, c.iy);
        const std::size_t k = static_cast<std::size_t>(c.iy - iy0_) * nx_ + (c.ix - ix0_);
        if (zlo_[k] > zhi_[k]) ++columns_;
        zlo_[k] = std::min(zlo_[k], c.zlo);
        zhi_[k] = std::max(zhi_[k], c.zhi);
      } else {
        addFree(Eigen::Vector3d(c.ix * other.bin_, c.iy * other.bin_, c.zlo),
                Eigen::Vector3d((c.ix + 1) * other.bin_, (c.iy + 1) * other.bin_, c.zhi));
      }
    }
    for (int h : other.hits_) addHit(h);
  }

  /// Whether the box [lo, hi] meets the recorded volume (shares a bin whose z range it overlaps).
  bool meets(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
    if (columns_ == 0) return false;
    const int x0 = std::max(index(lo.x()), ix0_), x1 = std::min(index(hi.x()), ix0_ + nx_ - 1);
    const int y0 = std::max(index(lo.y()), iy0_), y1 = std::min(index(hi.y()), iy0_ + ny_ - 1);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) {
        const std::size_t k = static_cast<std::size_t>(iy - iy0_) * nx_ + (ix - ix0_);
        if (zlo_[k] <= zhi_[k] && lo.z() <= zhi_[k] && hi.z() >= zlo_[k]) return true;
      }
    return false;
  }

  /// The primitives found in collision, in the order first hit.
  const std::vector<int>& hits() const { return hits_; }

  /// The non-empty bins, row by row (iy, then ix).
  std::vector<Column> columns() const {
    std::vector<Column> out;
    out.reserve(columns_);
    for (int iy = 0; iy < ny_; ++iy)
      for (int ix = 0; ix < nx_; ++ix) {
        const std::size_t k = static_cast<std::size_t>(iy) * nx_ + ix;
        if (zlo_[k] <= zhi_[k]) out.push_back({ix + ix0_, iy + iy0_, zlo_[k], zhi_[k]});
      }
    return out;
  }

  /// A record holding exactly `columns` (of bin size `bin`) and `hits`.
  static QueryRecord fromColumns(double bin, const std::vector<Column>& columns,
                                 const std::vector<int>& hits) {
    QueryRecord r(bin);
    for (const Column& c : columns) {
      r.reserve(c.ix, c.ix, c.iy, c.iy);
      const std::size_t k = static_cast<std::size_t>(c.iy - r.iy0_) * r.nx_ + (c.ix - r.ix0_);
      if (r.zlo_[k] > r.zhi_[k]) ++r.columns_;
      r.zlo_[k] = std::min(r.zlo_[k], c.zlo);
      r.zhi_[k] = std::max(r.zhi_[k], c.zhi);
    }
    for (int h : hits) r.addHit(h);
    return r;
  }

 private:
  int index(double v) const { return static_cast<int>(std::floor(v / bin_)); }

  // Grows the dense bins to cover [x0, x1] x [y0, y1] (with room to spare).
  void reserve(int x0, int x1, int y0, int y1) {
    if (nx_ > 0 && x0 >= ix0_ && x1 < ix0_ + nx_ && y0 >= iy0_ && y1 < iy0_ + ny_) return;
    constexpr int kSpare = 16;
    const int nx0 = nx_ > 0 ? std::min(ix0_, x0 - kSpare) : x0 - kSpare;
    const int ny0 = ny_ > 0 ? std::min(iy0_, y0 - kSpare) : y0 - kSpare;
    const int nx1 = nx_ > 0 ? std::max(ix0_ + nx_ - 1, x1 + kSpare) : x1 + kSpare;
    const int ny1 = ny_ > 0 ? std::max(iy0_ + ny_ - 1, y1 + kSpare) : y1 + kSpare;
    const int nnx = nx1 - nx0 + 1, nny = ny1 - ny0 + 1;
    std::vector<double> zlo(static_cast<std::size_t>(nnx) * nny, kEmptyLo),
        zhi(static_cast<std::size_t>(nnx) * nny, kEmptyHi);
    for (int iy = 0; iy < ny_; ++iy)
      for (int ix = 0; ix < nx_; ++ix) {
        const std::size_t from = static_cast<std::size_t>(iy) * nx_ + ix;
        const std::size_t to =
            static_cast<std::size_t>(iy + iy0_ - ny0) * nnx + (ix + ix0_ - nx0);
        zlo[to] = zlo_[from];
        zhi[to] = zhi_[from];
      }
    zlo_.swap(zlo);
    zhi_.swap(zhi);
    ix0_ = nx0;
    iy0_ = ny0;
    nx_ = nnx;
    ny_ = nny;
  }

  static constexpr double kEmptyLo = std::numeric_limits<double>::infinity();
  static constexpr double kEmptyHi = -std::numeric_limits<double>::infinity();

  double bin_;
  int ix0_ = 0, iy0_ = 0, nx_ = 0, ny_ = 0;
  std::vector<double> zlo_, zhi_;  // per bin; empty when zlo > zhi
  std::size_t columns_ = 0;        // non-empty bins
  std::vector<int> hits_;
  std::vector<char> hit_flags_;
};

}  // namespace baseplan::validity
