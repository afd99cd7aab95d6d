#include "baseplan/plan/distance.h"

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

Eigen::MatrixXd FloorMapDistance::matrix(const std::vector<Eigen::Vector2d>& p) const {
  const int n = static_cast<int>(p.size());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) {
    const std::vector<Eigen::Vector2d> targets(p.begin() + i + 1, p.end());
    const std::vector<FloorPath> paths = map_->shortestPaths(p[i], targets);
    for (int j = i + 1; j < n; ++j) d(i, j) = d(j, i) = paths[j - i - 1].length;
  }
  return d;
}

std::vector<Eigen::Vector2d> FloorMapDistance::path(const Eigen::Vector2d& a,
                                                    const Eigen::Vector2d& b) const {
  return map_->shortestPath(a, b).polyline;
}

}  // namespace baseplan::plan
