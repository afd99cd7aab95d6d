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

/// Shortest paths on a FloorMap (see floor_map.h: 8-connected Dijkstra + string pulling). matrix()
/// runs one Dijkstra per point (except the last) and mirrors the lower triangle.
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
