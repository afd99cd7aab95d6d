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

RegionMask resampleMask(const RegionMask& mask, const BaseGrid& from, const BaseGrid& to) {
  RegionMask out(to.size());
  for (int c = 0; c < from.size() && c < mask.size(); ++c) {
    if (!mask.test(c)) continue;
    const Eigen::Vector2d p = from.cellCentre(c);
    const long ix = std::lround((p.x() - to.origin_x) / to.step);
    const long iy = std::lround((p.y() - to.origin_y) / to.step);
    if (ix >= 0 && iy >= 0 && ix < to.nx && iy < to.ny)
      out.set(to.index(static_cast<int>(ix), static_cast<int>(iy)));
  }
  return out;
}

}  // namespace baseplan::grid
