#pragma once
// Pluggable travel distance between base positions on the floor (Map frame, metres).

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "baseplan/plan/floor_map.h"

namespace baseplan::plan {

class DistanceModel {
 public:
  virtual ~DistanceModel() = default;
  /// Symmetric matrix of travel distances between the points [m]; +inf where no path exists.
  virtual Eigen::MatrixXd matrix(const std::vector<Eigen::Vector2d>& points_Map) const = 0;
  /// The travelled polyline from a to b (first point a, last point b); empty when no path exists.
  /// Its length equals matrix()'s entry for the pair.
  virtual std::vector<Eigen::Vector2d> path(const Eigen::Vector2d& a_Map,
                                            const Eigen::Vector2d& b_Map) const = 0;
  virtual const char* name() const = 0;
};

/// Straight lines (ignores obstacles).
class StraightLineDistance final : public DistanceModel {
 public:
  Eigen::MatrixXd matrix(const std::vector<Eigen::Vector2d>& points_Map) const override;
  std::vector<Eigen::Vector2d> path(const Eigen::Vector2d& a_Map,
                                    const Eigen::Vector2d& b_Map) const override;
  const char* name() const override { return "straight_line"; }
};

/// Shortest paths on a FloorMap (see floor_map.h: 8-connected Dijkstra + string pulling). The path
/// between two points is always searched from the lexicographically smaller one (Map x, then y)
/// and reversed for the other direction, so path(a, b) and path(b, a) are the same polyline and
/// its length is exactly matrix()'s entry (string pulling is not symmetric: searched from the
/// other end a detour can come out up to a few mm different). matrix() runs one Dijkstra per point
/// (except the last) towards the points after it in that order.
class FloorMapDistance final : public DistanceModel {
 public:
  explicit FloorMapDistance(std::shared_ptr<const FloorMap> map);
  Eigen::MatrixXd matrix(const std::vector<Eigen::Vector2d>& points_Map) const override;
  std::vector<Eigen::Vector2d> path(const Eigen::Vector2d& a_Map,
                                    const Eigen::Vector2d& b_Map) const override;
  const char* name() const override { return "floor_map"; }
  const FloorMap& map() const { return *map_; }

 private:
  std::shared_ptr<const FloorMap> map_;
};

}  // namespace baseplan::plan
