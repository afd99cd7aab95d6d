#include "baseplan/plan/distance.h"

#include <algorithm>
#include <limits>

#include "baseplan/common/error.h"

namespace baseplan::plan {

Eigen::MatrixXd StraightLineDistance::matrix(const std::vector<Eigen::Vector2d>& p) const {
  const int n = static_cast<int>(p.size());
  Eigen::MatrixXd d(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) d(i, j) = (p[i] - p[j]).norm();
  return d;
}

std::vector<Eigen::Vector2d> StraightLineDistance::path(const Eigen::Vector2d& a,
                                                        const Eigen::Vector2d& b) const {
  return {a, b};
}

FloorMapDistance::FloorMapDistance(std::shared_ptr<const FloorMap> map) : map_(std::move(map)) {
  if (!map_) throw InputError::field("FloorMapDistance", "map", "a floor map", "null");
}

namespace {
// The order in which a pair's path is searched: from the lexicographically smaller point.
bool lexLess(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
}
}  // namespace

Eigen::MatrixXd FloorMapDistance::matrix(const std::vector<Eigen::Vector2d>& p) const {
  const int n = static_cast<int>(p.size());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return lexLess(p[a], p[b]); });
  for (int k = 0; k + 1 < n; ++k) {
    std::vector<Eigen::Vector2d> targets;
    for (int j = k + 1; j < n; ++j) targets.push_back(p[order[j]]);
    const std::vector<FloorPath> paths = map_->shortestPaths(p[order[k]], targets);
    for (int j = k + 1; j < n; ++j)
      d(order[k], order[j]) = d(order[j], order[k]) = paths[j - k - 1].length;
  }
  return d;
}

std::vector<Eigen::Vector2d> FloorMapDistance::path(const Eigen::Vector2d& a,
                                                    const Eigen::Vector2d& b) const {
  if (!lexLess(b, a)) return map_->shortestPath(a, b).polyline;
  std::vector<Eigen::Vector2d> poly = map_->shortestPath(b, a).polyline;
  std::reverse(poly.begin(), poly.end());
  return poly;
}

}  // namespace baseplan::plan
