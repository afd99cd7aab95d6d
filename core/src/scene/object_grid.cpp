#include "baseplan/scene/object_grid.h"

#include <cmath>

#include "baseplan/common/error.h"

namespace baseplan::scene {

namespace {

// To the nearest nanometre (see the header).
double nanometres(double v) { return std::round(v * 1e9) / 1e9; }

}  // namespace

std::string ObjectGrid::validate() const {
  if (rows < 1 || columns < 1) return "rows, columns: expected at least 1 each";
  if (static_cast<long>(rows) * columns > 10000) return "rows * columns: expected at most 10000";
  if (!(pitch.x() >= 0 && pitch.y() >= 0) || !pitch.allFinite())
    return "pitch: expected two non-negative lengths [m]";
  if (!(size.minCoeff() > 0) || !size.allFinite()) return "size: expected three positive lengths [m]";
  return {};
}

std::vector<TrayObject> expandObjectGrid(const ObjectGrid& grid) {
  if (const std::string why = grid.validate(); !why.empty())
    throw InputError("expandObjectGrid: " + why);
  std::vector<TrayObject> out;
  out.reserve(static_cast<std::size_t>(grid.rows) * grid.columns);
  const Eigen::Vector3d p0 = grid.X_TrayFirst.translation();
  for (int row = 0; row < grid.rows; ++row)
    for (int column = 0; column < grid.columns; ++column) {
      TrayObject o;
      o.id = grid.id_prefix + std::to_string(grid.first_number + row * grid.columns + column);
      o.X_TrayObject = grid.X_TrayFirst;
      o.X_TrayObject.translation() =
          Eigen::Vector3d(nanometres(p0.x() + column * grid.pitch.x()),
                          nanometres(p0.y() + row * grid.pitch.y()), p0.z());
      o.size = grid.size;
      out.push_back(std::move(o));
    }
  return out;
}

}  // namespace baseplan::scene
