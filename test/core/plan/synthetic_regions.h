#pragma once
// Synthetic base regions for the core/plan tests and benchmarks: discs, ellipses and the
// paper_row9-like layout (9 trays in a row, 0.5 m apart), on a BaseGrid.

#include <Eigen/Core>
#include <cmath>
#include <random>
#include <vector>

#include "baseplan/grid/base_grid.h"

namespace baseplan::test {

/// Cells whose centre lies in the ellipse (centre c, semi-axes a along its x, b along its y, axis
/// rotated by yaw).
inline grid::RegionMask ellipseMask(const grid::BaseGrid& g, const Eigen::Vector2d& c, double a,
                                      double b, double yaw = 0.0) {
  grid::RegionMask m(g.size());
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  for (int i = 0; i < g.size(); ++i) {
    const Eigen::Vector2d d = g.cellCentre(i) - c;
    const double u = cy * d.x() + sy * d.y(), v = -sy * d.x() + cy * d.y();
    if ((u * u) / (a * a) + (v * v) / (b * b) <= 1.0) m.set(i);
  }
  return m;
}

inline grid::RegionMask discMask(const grid::BaseGrid& g, const Eigen::Vector2d& c, double r) {
  return ellipseMask(g, c, r, r);
}

/// The paper_row9-like scenario: 9 trays along Map x, 0.5 m apart (tray i at x = 0.5 i, y = 0),
/// approached from -y (base yaw +pi/2). Grid 350 x 150 cells of 0.02 m from (-1.5, -2.0).
struct Row9 {
  grid::BaseGrid grid{-1.5, -2.0, 0.02, 350, 150};
  static constexpr int kTrays = 9;
  static constexpr double kSpacing = 0.5;
  static constexpr double kYaw = M_PI / 2;
  Eigen::Vector2d trayCentre(int i) const { return {kSpacing * i, 0.0}; }
  /// Centre of tray i's region: 0.6 m in front of the tray.
  Eigen::Vector2d regionCentre(int i) const { return trayCentre(i) + Eigen::Vector2d(0.0, -0.6); }
  /// Tray i's region: an ellipse of semi-axes 0.38 m (along the row) and 0.30 m.
  grid::RegionMask trayMask(int i) const {
    return ellipseMask(grid, regionCentre(i), 0.38, 0.30);
  }
  /// Object j (0..11, 3 rows x 4 columns, 0.09 m x 0.08 m pitch) of tray i: its own region is the
  /// ellipse that the object's offset in the tray shifts sideways and that shrinks for deeper
  /// objects.
  Eigen::Vector2d objectOffset(int j) const {
    return {-0.135 + 0.09 * (j % 4), -0.08 + 0.08 * (j / 4)};
  }
  grid::RegionMask objectMask(int i, int j) const {
    const Eigen::Vector2d o = objectOffset(j);
    return ellipseMask(grid, regionCentre(i) + Eigen::Vector2d(o.x(), 0.0),
                       0.50 + 0.2 * (0.08 - o.y()), 0.30 + 0.25 * (0.08 - o.y()));
  }
  Eigen::Vector2d start() const { return {-1.0, -1.5}; }
  Eigen::Vector2d goal() const { return {5.0, -1.5}; }
};

}  // namespace baseplan::test
