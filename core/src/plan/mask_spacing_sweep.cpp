#include "baseplan/plan/mask_spacing_sweep.h"

#include <cmath>

#include "baseplan/common/error.h"
#include "baseplan/plan/inscribed_circle.h"

namespace baseplan::plan {

std::string MaskSpacingSweepOptions::validate() const {
  if (!(sigma >= 0) || !std::isfinite(sigma))
    return "sigma: expected a non-negative number of metres";
  if (!row_direction.allFinite() || row_direction.norm() < 1e-9)
    return "row_direction: expected a non-zero vector";
  for (double s : spacings)
    if (!(s >= 0) || !std::isfinite(s)) return "spacings: expected non-negative numbers of metres";
  return {};
}

MaskSpacingSweep sweepMaskSpacing(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                          const MaskSpacingSweepOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("sweepMaskSpacing: options." + err);
  const std::string gerr = grid.validate();
  if (!gerr.empty()) throw InputError::field("sweepMaskSpacing", "grid", "a valid BaseGrid", gerr);
  if (mask.size() != grid.size())
    throw InputError::field("sweepMaskSpacing", "tray_region", std::to_string(grid.size()) + " cells",
                            std::to_string(mask.size()));
  MaskSpacingSweep out;
  out.spacings = options.spacings;
  if (out.spacings.empty())
    for (int k = 0; k * grid.step <= 2.0 + 1e-9; ++k) out.spacings.push_back(k * grid.step);
  const Eigen::Vector2d u = options.row_direction.normalized();
  bool still_ok = true;
  for (double s : out.spacings) {
    const int dx = static_cast<int>(std::lround(s * u.x() / grid.step));
    const int dy = static_cast<int>(std::lround(s * u.y() / grid.step));
    // Cell (x, y) is in the neighbour's region when (x - dx, y - dy) is in the tray's.
    grid::RegionMask both(grid.size());
    for (int y = 0; y < grid.ny; ++y)
      for (int x = 0; x < grid.nx; ++x) {
        const int sx = x - dx, sy = y - dy;
        if (sx < 0 || sy < 0 || sx >= grid.nx || sy >= grid.ny) continue;
        both.cells[grid.index(x, y)] =
            mask.cells[grid.index(x, y)] & mask.cells[grid.index(sx, sy)];
      }
    const InscribedCircle c = inscribedCircle(grid, both);
    const double r = c.found ? c.radius : 0.0;
    out.radii.push_back(r);
    still_ok = still_ok && r >= options.sigma;
    if (still_ok) out.largest_spacing = s;
  }
  return out;
}

}  // namespace baseplan::plan
