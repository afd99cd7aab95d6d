#pragma once
// The grid of candidate base positions and bit masks over it: the plain data between region
// computation (core/region) and sequencing (core/plan).
//
// One BaseGrid per scenario: an axis-aligned grid in the Map frame (x forward, y left, z up, REP 103)
// covering every tray's reachable area. Every tray's and object's region is a RegionMask on that
// same grid, so intersections are element-wise ANDs. Base yaw is not a grid dimension: each tray is
// approached with one fixed yaw (facing it); the base turns in place between trays at one stop.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace baseplan::grid {

/// Most cells a base grid may have (masks hold one byte per cell and object).
inline constexpr int kMaxGridCells = 20000000;

struct BaseGrid {
  double origin_x = 0.0;  ///< Map x of the centre of cell (0, 0) [m]
  double origin_y = 0.0;  ///< Map y of the centre of cell (0, 0) [m]
  double step = 0.02;     ///< cell size [m]
  int nx = 0;             ///< number of columns (along Map x)
  int ny = 0;             ///< number of rows (along Map y)

  int size() const { return nx * ny; }
  /// Row-major cell index: iy * nx + ix.
  int index(int ix, int iy) const { return iy * nx + ix; }
  int ix(int index) const { return index % nx; }
  int iy(int index) const { return index / nx; }
  /// Map-frame position of a cell centre [m].
  Eigen::Vector2d cellCentre(int index) const {
    return {origin_x + step * ix(index), origin_y + step * iy(index)};
  }
  Eigen::Vector2d cellCentre(int ix, int iy) const {
    return {origin_x + step * ix, origin_y + step * iy};
  }
  /// The cell whose centre is nearest the Map point p [m] (the cell holding p); -1 outside the
  /// grid.
  int cellAt(const Eigen::Vector2d& p) const;
  /// Empty when valid.
  std::string validate() const;
};

/// A set of cells of a BaseGrid: one byte per cell (0 or 1), row-major as BaseGrid::index.
struct RegionMask {
  std::vector<std::uint8_t> cells;

  RegionMask() = default;
  explicit RegionMask(int size, bool value = false) : cells(size, value ? 1 : 0) {}

  int size() const { return static_cast<int>(cells.size()); }
  bool test(int index) const { return cells[index] != 0; }
  void set(int index, bool value = true) { cells[index] = value ? 1 : 0; }
  /// Number of cells in the set.
  int count() const;
  bool empty() const { return count() == 0; }
  /// Element-wise AND, in place. Sizes must match.
  RegionMask& operator&=(const RegionMask& other);
  /// Element-wise OR, in place. Sizes must match.
  RegionMask& operator|=(const RegionMask& other);
  bool operator==(const RegionMask& other) const { return cells == other.cells; }
};

RegionMask operator&(RegionMask a, const RegionMask& b);

/// The d-th 4-neighbour of cell c in a fixed order (d = 0..3: -x, +x, -y, +y); -1 off the grid.
int neighbourCell(const BaseGrid& grid, int c, int d);
/// Whether cell c lies next to (is a 4-neighbour of) a cell of `mask`.
bool nextToMask(const BaseGrid& grid, const RegionMask& mask, int c);

/// The mask `mask` of grid `from` on grid `to` (same step): every member cell of `from` sets the
/// cell of `to` whose centre is nearest its centre (when inside `to`). For grids shifted by whole
/// cells, as the grids of the same trays perceived twice.
RegionMask resampleMask(const RegionMask& mask, const BaseGrid& from, const BaseGrid& to);
RegionMask operator|(RegionMask a, const RegionMask& b);

}  // namespace baseplan::grid
