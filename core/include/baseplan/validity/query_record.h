#pragma once
// What a checker's answers depended on, recorded while they are given
// (ConfigurationChecker::setRecord): for a cache that must know when the answers would change.
//
// A query that finds a collision depends only on the scene primitive it hit: the answer holds while
// that primitive is there, unchanged (hits(), by the checker's primitive index). A query that finds
// no collision depends on every primitive that meets the robot shapes it tested: it holds while the
// primitives meeting those shapes are the same. The record keeps the union of those shapes'
// axis-aligned boxes on a 2.5D column map — square xy bins of bin() metres, each with up to
// kRangesPerBin disjoint z ranges — which contains them all (conservative). So when the primitives
// meeting the column map and the hit primitives are unchanged, every recorded answer is unchanged.
//
// Several z ranges per bin keep apart what one range would join: the robot's base near the floor
// (under a bench top) and its arm above the bench, whose single range [0, arm] would meet the
// bench and every tray on it. A box overlapping or touching a bin's range joins it; when a bin
// would hold more ranges than kRangesPerBin, the two with the smallest gap between them are joined
// (the covered volume only grows).
//
// Frames: Map. Units: m. Not thread-safe: one record per thread, merged afterwards.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace baseplan::validity {

class QueryRecord {
 public:
  static constexpr int kRangesPerBin = 4;

  /// One z range of a non-empty bin: xy indices (Map x = ix * bin ... (ix + 1) * bin) and the
  /// range [m]. A bin with several ranges gives several columns with the same (ix, iy).
  struct Column {
    int ix = 0, iy = 0;
    double zlo = 0.0, zhi = 0.0;
  };

  explicit QueryRecord(double bin = 0.05) : bin_(bin) {}

  double bin() const { return bin_; }
  bool empty() const { return ranges_ == 0 && hits_.empty(); }

  /// A query without collision tested a shape within the box [lo, hi].
  void addFree(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    const int x0 = index(lo.x()), x1 = index(hi.x()), y0 = index(lo.y()), y1 = index(hi.y());
    reserve(x0, x1, y0, y1);
    for (int iy = y0; iy <= y1; ++iy) {
      const std::size_t row = static_cast<std::size_t>(iy - iy0_) * nx_;
      for (int ix = x0; ix <= x1; ++ix) addRange(row + (ix - ix0_), lo.z(), hi.z());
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
        addRange(static_cast<std::size_t>(c.iy - iy0_) * nx_ + (c.ix - ix0_), c.zlo, c.zhi);
      } else {
        addFree(Eigen::Vector3d(c.ix * other.bin_, c.iy * other.bin_, c.zlo),
                Eigen::Vector3d((c.ix + 1) * other.bin_, (c.iy + 1) * other.bin_, c.zhi));
      }
    }
    for (int h : other.hits_) addHit(h);
  }

  /// Whether the box [lo, hi] meets the recorded volume (shares a bin one of whose z ranges it
  /// overlaps).
  bool meets(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
    if (ranges_ == 0) return false;
    const int x0 = std::max(index(lo.x()), ix0_), x1 = std::min(index(hi.x()), ix0_ + nx_ - 1);
    const int y0 = std::max(index(lo.y()), iy0_), y1 = std::min(index(hi.y()), iy0_ + ny_ - 1);
    for (int iy = y0; iy <= y1; ++iy)
      for (int ix = x0; ix <= x1; ++ix) {
        const std::size_t k = static_cast<std::size_t>(iy - iy0_) * nx_ + (ix - ix0_);
        for (int r = 0; r < count_[k]; ++r) {
          const Range& z = z_[k * kRangesPerBin + r];
          if (lo.z() <= z.hi && hi.z() >= z.lo) return true;
        }
      }
    return false;
  }

  /// The primitives found in collision, in the order first hit.
  const std::vector<int>& hits() const { return hits_; }

  /// The non-empty bins' ranges, row by row (iy, then ix), each bin's from low to high.
  std::vector<Column> columns() const {
    std::vector<Column> out;
    out.reserve(ranges_);
    for (int iy = 0; iy < ny_; ++iy)
      for (int ix = 0; ix < nx_; ++ix) {
        const std::size_t k = static_cast<std::size_t>(iy) * nx_ + ix;
        for (int r = 0; r < count_[k]; ++r) {
          const Range& z = z_[k * kRangesPerBin + r];
          out.push_back({ix + ix0_, iy + iy0_, z.lo, z.hi});
        }
      }
    return out;
  }

  /// A record holding exactly `columns` (of bin size `bin`) and `hits`.
  static QueryRecord fromColumns(double bin, const std::vector<Column>& columns,
                                 const std::vector<int>& hits) {
    QueryRecord r(bin);
    for (const Column& c : columns) {
      r.reserve(c.ix, c.ix, c.iy, c.iy);
      r.addRange(static_cast<std::size_t>(c.iy - r.iy0_) * r.nx_ + (c.ix - r.ix0_), c.zlo, c.zhi);
    }
    for (int h : hits) r.addHit(h);
    return r;
  }

 private:
  struct Range {
    double lo, hi;
  };

  int index(double v) const { return static_cast<int>(std::floor(v / bin_)); }

  // Joins [lo, hi] to bin k's ranges (kept sorted and disjoint, at most kRangesPerBin).
  void addRange(std::size_t k, double lo, double hi) {
    Range* z = &z_[k * kRangesPerBin];
    int n = count_[k];
    if (n == 0) {
      z[0] = {lo, hi};
      count_[k] = 1;
      ++ranges_;
      return;
    }
    // The ranges [first, last) that [lo, hi] overlaps or touches become one.
    int first = 0;
    while (first < n && z[first].hi < lo) ++first;
    int last = first;
    while (last < n && z[last].lo <= hi) ++last;
    if (last > first) {
      z[first] = {std::min(lo, z[first].lo), std::max(hi, z[last - 1].hi)};
      const int removed = last - first - 1;
      for (int r = last; r < n; ++r) z[r - removed] = z[r];
      count_[k] = static_cast<unsigned char>(n - removed);
      ranges_ -= removed;
      return;
    }
    // A new range at position `first`; over capacity, the closest two neighbours are joined.
    Range all[kRangesPerBin + 1];
    for (int r = 0; r < first; ++r) all[r] = z[r];
    all[first] = {lo, hi};
    for (int r = first; r < n; ++r) all[r + 1] = z[r];
    ++n;
    if (n > kRangesPerBin) {
      int best = 0;
      for (int r = 1; r + 1 < n; ++r)
        if (all[r + 1].lo - all[r].hi < all[best + 1].lo - all[best].hi) best = r;
      all[best].hi = all[best + 1].hi;
      for (int r = best + 1; r + 1 < n; ++r) all[r] = all[r + 1];
      --n;
    } else {
      ++ranges_;
    }
    for (int r = 0; r < n; ++r) z[r] = all[r];
    count_[k] = static_cast<unsigned char>(n);
  }

  // Grows the dense bins to cover [x0, x1] x [y0, y1] (with room to spare).
  void reserve(int x0, int x1, int y0, int y1) {
    if (nx_ > 0 && x0 >= ix0_ && x1 < ix0_ + nx_ && y0 >= iy0_ && y1 < iy0_ + ny_) return;
    constexpr int kSpare = 16;
    const int nx0 = nx_ > 0 ? std::min(ix0_, x0 - kSpare) : x0 - kSpare;
    const int ny0 = ny_ > 0 ? std::min(iy0_, y0 - kSpare) : y0 - kSpare;
    const int nx1 = nx_ > 0 ? std::max(ix0_ + nx_ - 1, x1 + kSpare) : x1 + kSpare;
    const int ny1 = ny_ > 0 ? std::max(iy0_ + ny_ - 1, y1 + kSpare) : y1 + kSpare;
    const int nnx = nx1 - nx0 + 1, nny = ny1 - ny0 + 1;
    std::vector<Range> z(static_cast<std::size_t>(nnx) * nny * kRangesPerBin);
    std::vector<unsigned char> count(static_cast<std::size_t>(nnx) * nny, 0);
    for (int iy = 0; iy < ny_; ++iy)
      for (int ix = 0; ix < nx_; ++ix) {
        const std::size_t from = static_cast<std::size_t>(iy) * nx_ + ix;
        const std::size_t to =
            static_cast<std::size_t>(iy + iy0_ - ny0) * nnx + (ix + ix0_ - nx0);
        count[to] = count_[from];
        for (int r = 0; r < kRangesPerBin; ++r)
          z[to * kRangesPerBin + r] = z_[from * kRangesPerBin + r];
      }
    z_.swap(z);
    count_.swap(count);
    ix0_ = nx0;
    iy0_ = ny0;
    nx_ = nnx;
    ny_ = nny;
  }

  double bin_;
  int ix0_ = 0, iy0_ = 0, nx_ = 0, ny_ = 0;
  std::vector<Range> z_;               // per bin, kRangesPerBin slots; the first count_ are used
  std::vector<unsigned char> count_;   // ranges per bin
  std::size_t ranges_ = 0;             // ranges over all bins
  std::vector<int> hits_;
  std::vector<char> hit_flags_;
};

}  // namespace baseplan::validity
