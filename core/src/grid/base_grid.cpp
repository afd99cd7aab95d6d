#include "baseplan/grid/base_grid.h"

#include <cassert>
#include <cmath>

namespace baseplan::grid {

std::string BaseGrid::validate() const {
  if (!(step > 0) || !std::isfinite(step)) return "step: expected a positive number of metres";
  if (nx <= 0 || ny <= 0) return "nx, ny: expected positive cell counts";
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

}  // namespace baseplan::grid
