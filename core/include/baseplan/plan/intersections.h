#pragma once
// k-th order intersections of the trays' base regions (paper section V-C, V-E).
//
// Given one RegionMask per tray on one BaseGrid, enumerates the intersections of every subset of
// k trays, k = 1 .. max_order (the paper's λ), level by level (Apriori style): a k-subset is
// visited only if all of its (k-1)-subsets were kept, so no superset of an empty intersection is
// ever formed, and, with prune_thin (default), no superset of an intersection whose inscribed
// radius is below sigma (the inscribed radius can only shrink under AND). Each visited intersection
// carries its inscribed circle (see inscribed_circle.h for the exact definition) and a `robust`
// flag (radius >= sigma).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "baseplan/plan/inscribed_circle.h"
#include "baseplan/grid/base_grid.h"

namespace baseplan::plan {

/// One tray's base region as planning input. Intersections read the id and the mask; the plan
/// (plan.h) also the base yaw that faces the tray and the objects picked at its stop.
struct TrayMask {
  int tray_id = 0;           ///< caller's tray id (unique)
  grid::RegionMask mask;     ///< on the scenario's BaseGrid
  double yaw = 0.0;          ///< base yaw that faces this tray, Map [rad]
  std::vector<int> objects;  ///< object indices (in the tray) to pick at this tray's stop
};

struct Intersection {
  std::vector<int> trays;          ///< tray ids, ascending
  std::uint64_t tray_bits = 0;     ///< bit i set for the i-th TrayMask of the input
  grid::RegionMask mask;         ///< AND of the trays' masks
  double inscribed_radius = 0;     ///< [m]
  Eigen::Vector2d centre{0, 0};    ///< inscribed circle centre, Map [m]
  Eigen::Vector2d centroid{0, 0};  ///< mean of member cell centres, Map [m]
  int cell_count = 0;
  CellBox box;          ///< tight bounding box of the members (grid cells)
  bool robust = false;  ///< inscribed_radius >= sigma
};

struct IntersectionOptions {
  double sigma = 0.10;     ///< base positioning uncertainty [m] (the paper's σ̄)
  int max_order = 0;       ///< λ: largest k visited; 0 = number of trays
  bool prune_thin = true;  ///< do not extend intersections with radius < sigma
  InscribedCircleOptions circle;

  std::string validate() const;
};

struct IntersectionResult {
  enum class Status { kOk, kNoRobust };  ///< kNoRobust: not a single robust intersection
  Status status = Status::kOk;
  std::string message;
  /// Every visited non-empty intersection, ordered by k, then lexicographically by input index.
  std::vector<Intersection> intersections;
  int visited = 0;          ///< subsets whose AND was formed (including empty ones)
  int empty = 0;            ///< of those, empty
  int thin = 0;             ///< non-empty but radius < sigma
  int max_order_found = 0;  ///< largest k with a robust intersection
  double explore_s = 0;     ///< wall time forming the ANDs and bookkeeping [s]
  double circles_s = 0;     ///< wall time in the inscribed circles [s]

  /// Indices (into intersections) of the robust ones.
  std::vector<int> robustIndices() const;
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(IntersectionResult::Status status);

/// Enumerates the intersections. Throws InputError on invalid options, more than 64 trays,
/// duplicate tray ids or masks whose size differs from grid.size().
IntersectionResult enumerateIntersections(const grid::BaseGrid& grid,
                                          const std::vector<TrayMask>& trays,
                                          const IntersectionOptions& options = {});

}  // namespace baseplan::plan
