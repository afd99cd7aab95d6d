#include "baseplan/grid/base_grid.h"

#include <cassert>
#include <cmath>

namespace baseplan::grid {

std::string BaseGrid::validate() const {
  if (!(step > 0) || !std::isfinite(step)) return "step: expected a positive number of metres";
  if (nx <= 0 || ny <= 0) return "nx, ny: expected positive cell counts";
  if (static_cast<double>(nx) * ny > kMaxGridCells)
    return "nx, ny: expected at most " + std::to_string(kMaxGridCells) + " cells, got " +
           std::to_string(nx) + " x " + std::to_string(ny);
  if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) return "origin: expected finite numbers";
  return {};
}

int RegionMask::count() const {
  int n = 0;
  for (std::uint8_t c : cells) n += c != 0;
  return n;
}

RegionMask& RegionMask::operator&=(const RegionMask& other) {
  assert(other.cells.size() == cells.size());
  for (size_t i = 0; i < cells.size(); ++i) cells[i] = cells[i] & other.cells[i];
  return *this;
}

RegionMask& RegionMask::operator|=(const RegionMask& other) {
  assert(other.cells.size() == cells.size());
  for (size_t i = 0; i < cells.size(); ++i) cells[i] = cells[i] | other.cells[i];
  return *this;
}

RegionMask operator&(RegionMask a, const RegionMask& b) { return a &= b; }
RegionMask operator|(RegionMask a, const RegionMask& b) { return a |= b; }

int BaseGrid::cellAt(const Eigen::Vector2d& p) const {
  const double fx = std::round((p.x() - origin_x) / step),
               fy = std::round((p.y() - origin_y) / step);
  if (!(fx >= 0 && fy >= 0 && fx < nx && fy < ny)) return -1;  // NaN too
  return index(static_cast<int>(fx), static_cast<int>(fy));
}

int neighbourCell(const BaseGrid& grid, int c, int d) {
  static constexpr int dx[4] = {-1, 1, 0, 0}, dy[4] = {0, 0, -1, 1};
  const int jx = grid.ix(c) + dx[d], jy = grid.iy(c) + dy[d];
  return jx < 0 || jy < 0 || jx >= grid.nx || jy >= grid.ny ? -1 : grid.index(jx, jy);
}

bool nextToMask(const BaseGrid& grid, const RegionMask& mask, int c) {
  for (int d = 0; d < 4; ++d)
    if (const int n = neighbourCell(grid, c, d); n >= 0 && mask.test(n)) return true;
  return false;
}

RegionMask resampleMask(const RegionMask& mask, const BaseGrid& from, const BaseGrid& to) {
  RegionMask out(to.size());
  for (int c = 0; c < from.size() && c < mask.size(); ++c) {
    if (!mask.test(c)) continue;
    if (const int k = to.cellAt(from.cellCentre(c)); k >= 0) out.set(k);
  }
  return out;
}

}  // namespace baseplan::grid
