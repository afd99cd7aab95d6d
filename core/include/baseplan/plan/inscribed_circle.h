#pragma once
// Largest inscribed circle of a region mask on a BaseGrid (paper section V-D: the most robust base
// position is the centre of the intersection's inscribed circle).
//
// Definition used throughout core/plan. Let d(c) be the Euclidean distance, in cells, from the
// centre of member cell c to the centre of the nearest non-member cell, where every cell outside
// the grid counts as a non-member (the mask is padded with a false border). The region is taken as
// the union of its member cells' squares, so the boundary edge facing the nearest non-member cell
// lies half a cell before that cell's centre:
//
//     radius = step * (max_c d(c) - 1/2),   centre = cell centre of the maximising cell.
//
// d is computed exactly with OpenCV's distanceTransform (DIST_L2, DIST_MASK_PRECISE, an exact
// Euclidean transform) on the mask's bounding box plus a one-cell false border.
// Accuracy: if the mask samples a continuous region at the cell centres, that region's boundary
// lies anywhere between the last member centre and the first non-member centre, so the radius is
// within ±step/2 of the continuous region's inscribed radius at that centre (and the centre is
// restricted to cell centres unless sub-cell refinement is on). A single isolated cell has radius
// step/2. Ties (several cells with the same max d, within 1e-4 cell) are broken towards the
// mask's centroid, then by the lowest cell index, so the result is deterministic.
//
// Convention and its bias: the radius measures from the nearest non-member cell's *centre* minus
// half a cell, which is the distance to that cell's square only when the two cells are aligned
// along a grid axis. Along a diagonal the square's corner is step * sqrt(2)/2 nearer than its
// centre, so the radius exceeds the distance to the nearest non-member square by up to
// (sqrt(2) - 1)/2 step = 0.207 step (4.1 mm at step 0.02 m): it is *not* a lower bound of the
// clearance. The paper's rule r >= sigma is kept on this radius (so its plans stay reproducible);
// clearance() gives the exact distance to the nearest non-member square, a lower bound that the
// plan reports beside the radius for every stop.

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <string>

#include "baseplan/grid/base_grid.h"

namespace baseplan::plan {

struct InscribedCircleOptions {
  /// Refines the centre by a parabolic fit of d over the maximising cell and its two neighbours
  /// along x and along y (offset clamped to ±step/2, so the centre stays in the maximising cell).
  /// The radius stays the maximising cell's (a distance field peaks as a cone, which a parabola
  /// does not model, so no refined radius is claimed). Off by default: the centre then is exactly
  /// a member cell centre.
  bool subcell_refine = false;

  std::string validate() const { return {}; }
};

/// Inclusive cell bounds [x0, x1] x [y0, y1]; empty when x0 > x1 or y0 > y1.
struct CellBox {
  int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
  bool empty() const { return x0 > x1 || y0 > y1; }
  CellBox intersect(const CellBox& o) const {
    return {std::max(x0, o.x0), std::min(x1, o.x1), std::max(y0, o.y0), std::min(y1, o.y1)};
  }
};

struct InscribedCircle {
  bool found = false;   ///< false when the mask is empty (radius 0, centre NaN)
  double radius = 0.0;  ///< [m], per the definition above
  Eigen::Vector2d centre{
      Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN())};  ///< Map [m]
  int cell = -1;  ///< BaseGrid index of the maximising cell
  Eigen::Vector2d centroid{Eigen::Vector2d::Constant(
      std::numeric_limits<double>::quiet_NaN())};  ///< Map [m], mean of member cell centres
  int cell_count = 0;                              ///< number of member cells
  CellBox box;                                     ///< tight bounding box of the members
};

/// Largest inscribed circle of `mask` on `grid`. Throws InputError when mask.size() != grid.size()
/// or the grid is invalid.
InscribedCircle inscribedCircle(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                                const InscribedCircleOptions& options = {});

/// The tight bounding box of the mask's members (empty box for an empty mask).
CellBox boundingBox(const grid::BaseGrid& grid, const grid::RegionMask& mask);

/// inscribedCircle() looking only at the cells in `box`, which must contain every member (cells
/// outside it are not read). Same result as inscribedCircle() when that holds.
InscribedCircle inscribedCircleInBox(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                                     const CellBox& box,
                                     const InscribedCircleOptions& options = {});

/// Distance [m] from a Map point to the nearest point outside the union of the member cells'
/// squares (cells outside the grid count as non-members); 0 when the point lies in no member
/// square. Throws InputError on a mask/grid size mismatch.
double clearance(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                 const Eigen::Vector2d& p_Map);

/// Member cell nearest to a Map point (Euclidean between cell centres; lowest index on ties), or -1
/// for an empty mask.
int nearestMemberCell(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                      const Eigen::Vector2d& p_Map);

}  // namespace baseplan::plan
