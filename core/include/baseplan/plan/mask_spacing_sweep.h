#pragma once
// Tray-layout sweep (paper section V-F): the inscribed radius of the intersection of two
// neighbouring trays' base regions as a function of the tray spacing, and the largest spacing
// whose intersection still has radius >= sigma (the paper found 0.85 m for Fetch at sigma = 0.10
// m).
//
// Plain-data version: the neighbour's region is the given tray region translated by the spacing
// along the row direction (rounded to whole cells), i.e. the region is assumed not to depend on
// the neighbour (collisions with the neighbouring tray are the caller's to include in the mask).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "baseplan/grid/base_grid.h"

namespace baseplan::plan {

struct MaskSpacingSweepOptions {
  double sigma = 0.10;  ///< [m]
  Eigen::Vector2d row_direction{
      1.0, 0.0};                 ///< Map direction from a tray to its neighbour (normalised here)
  std::vector<double> spacings;  ///< [m], >= 0; empty = 0 .. 2 m every grid step

  std::string validate() const;
};

struct MaskSpacingSweep {
  std::vector<double> spacings;  ///< [m], as swept (ascending when generated)
  std::vector<double> radii;  ///< inscribed radius of region ∩ shifted region [m]; 0 when empty
  /// Largest swept spacing such that every swept spacing up to it has radius >= sigma; -1 if none.
  double largest_spacing = -1.0;
};

/// Throws InputError on bad options or a mask/grid size mismatch.
MaskSpacingSweep sweepMaskSpacing(const grid::BaseGrid& grid, const grid::RegionMask& tray_region,
                          const MaskSpacingSweepOptions& options = {});

}  // namespace baseplan::plan
