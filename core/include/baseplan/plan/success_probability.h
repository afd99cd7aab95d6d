#pragma once
// Success probability of a base stop under base positioning error, for every base position at
// once (the quantity the paper's "inscribed radius >= sigma" rule stands in for).
//
// Error model (the paper's, and execution_check.h's): the base arrives at the planned position x
// plus an isotropic 2D Gaussian error e with per-axis standard deviation s; the deviation |e| is
// then Rayleigh distributed with mean s * sqrt(pi/2), and the paper's sigma (the *average*
// deviation) gives s = sigma / sqrt(pi/2) (sigma = 0.10 m -> s = 0.0798 m). A disc of radius sigma
// catches only 1 - exp(-pi/4) = 54 % of arrivals, which is why r >= sigma does not say how often
// a stop works. Heading (yaw) error is not part of P(x): the Monte Carlo check
// (execution_check.h, ExecutionCheckOptions::yaw_std) applies it; to first order a yaw error d
// moves an object at distance rho from the base by rho * d sideways, i.e. it acts like an extra
// position error of std rho * yaw_std across the line of sight, which would need one anisotropic,
// rotated kernel per stop direction (not separable in Map x/y) and the trays' positions, which
// the plan module does not have.
//
// Region model: a stop succeeds when the arrival lies in the stop's region (the intersection of
// its trays' masks, each the AND of its objects' regions), taken as the union of the member
// cells' squares (side h = grid step) -- the convention of inscribed_circle.h. Then
//
//     P(x) = sum over member cells c of  integral over square(c) of N(y; x, s^2 I) dy
//          = sum_c k(c_x - x_x) k(c_y - x_y),    k(d) = Phi((d + h/2) / s) - Phi((d - h/2) / s),
//
// i.e. for x at a cell centre the 0/1 mask correlated with the separable, cell-integrated
// Gaussian kernel k_j = Phi((j + 1/2) h / s) - Phi((j - 1/2) h / s), j = -R..R (OpenCV
// sepFilter2D). Cells outside the grid are non-members (zero padding, as the inscribed circle's
// false border): an arrival off the grid counts as a failure.
//
// Errors of the grid value against the model's exact value: the kernel is cut at |j| <= R =
// ceil(kernel_extent * s / h) cells; the mass dropped is at most 4 Q((R + 1/2) h / s) <=
// 4 Q(kernel_extent) (Q the Gaussian tail: 1.3e-4 at 4, 1.2e-6 at the default 5), and the
// summation runs in double precision. successProbabilityAt() evaluates the same sum at any point
// without truncation (the brute-force reference and the value at off-centre points such as the
// centroid).
//
// Relation to the region the mask samples, and to the real (off-grid) question "can the robot pick
// everything from here": the region computation decides each cell by the predicate at the cell
// centre (plus growing, region_builder.h), and the model extends that answer to the whole square,
// i.e. it puts the boundary half-way between the last member centre and the first non-member
// centre, anywhere up to h/2 from the true boundary. Where that offset changes sign along the
// boundary (inclined boundaries) the errors cancel to first order; along a stretch where it keeps
// one sign (a boundary nearly parallel to a grid axis) the error is up to (h/2) times the
// Gaussian's line density 1/(sqrt(2 pi) s), i.e. at most h / (2 sqrt(2 pi) s) per boundary
// crossed (0.05 at h = 0.02 m, s = 0.08 m; measured up to 0.012 on discs of 0.10 - 0.40 m,
// test_plan_success_probability). Where the predicate itself is not constant within a cell (thin
// features, holes, IK that fails at some points of a member cell) the model cannot see it;
// plan_scenario --monte-carlo measures the whole, with the off-grid predicate at every arrival.
//
// Units: metres; Map frame (x forward, y left).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "baseplan/grid/base_grid.h"
#include "baseplan/plan/inscribed_circle.h"

namespace baseplan::plan {

struct SuccessModelOptions {
  double sigma = 0.10;         ///< mean positioning deviation (the paper's sigma) [m], >= 0
  double kernel_extent = 5.0;  ///< kernel half-width in units of s, >= 4

  std::string validate() const;
  /// Per-axis standard deviation s = sigma / sqrt(pi/2) [m].
  double axisStd() const;
};

/// P at the centre of every cell of `box`.
struct SuccessMap {
  CellBox box;            ///< the members' box grown by the margin, clipped to the grid
  std::vector<double> p;  ///< row-major over box: P at each cell centre
  int nx = 0;             ///< box width (p.size() = nx * box height)

  /// P at cell (ix, iy) of the grid; 0 outside box (not computed there).
  double at(int ix, int iy) const;
};

/// P for every cell of the members' bounding box grown by `margin` cells (see the file comment;
/// margin 0, the default, is all the stop placement needs; beyond the kernel radius
/// ceil(kernel_extent s / step) P is below the truncation error). `members` must contain every
/// member of `mask` (e.g. boundingBox() or Intersection::box); cells outside it are not read.
/// Throws InputError on a mask/grid size mismatch, invalid options or a negative margin.
SuccessMap successMap(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                      const CellBox& members, const SuccessModelOptions& options = {},
                      int margin = 0);

/// P at an arbitrary Map point by direct summation over the members (no truncation). Same
/// preconditions as successMap().
double successProbabilityAt(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                            const CellBox& members, const Eigen::Vector2d& p_Map,
                            const SuccessModelOptions& options = {});

/// The member cell of highest P.
struct MaxSuccess {
  int cell = -1;  ///< grid index; -1 for an empty mask
  double p = 0.0;
  Eigen::Vector2d position{0, 0};  ///< its centre, Map [m]
};

/// Argmax of the map over the members of `mask` (inside map.box). Ties (P within 1e-12) go to the
/// cell nearest `tie_point_Map` (Euclidean), then to the lowest grid index.
MaxSuccess maxSuccessCell(const grid::BaseGrid& grid, const grid::RegionMask& mask,
                          const SuccessMap& map, const Eigen::Vector2d& tie_point_Map);

}  // namespace baseplan::plan
