#pragma once
// k-th order intersections of the trays' base regions (paper section V-C, V-E), each with its stop
// position and its success probability under base positioning error.
//
// Given one RegionMask per tray on one BaseGrid, enumerates the intersections of every subset of
// k trays, k = 1 .. max_order (the paper's λ), level by level (Apriori style): a k-subset is
// visited only if all of its (k-1)-subsets were kept, so no superset of an empty intersection is
// ever formed, and, with prune_thin (default), no superset of an intersection refused by the rule
// in a way that every superset must be refused too: radius < sigma (the inscribed radius can only
// shrink under AND), or, for the probability rule, the highest P over the intersection < p_min (P
// can only shrink under AND, at every point).
//
// Each visited non-empty intersection carries its inscribed circle (inscribed_circle.h), its
// centroid, and, when it passes the radius rule or the probability rule is in use, its success
// map (success_probability.h): the argmax cell of P over the intersection (ties: nearest the
// inscribed centre) and P at the inscribed centre, at the centroid stop and at the argmax.
//
// Acceptance rule (IntersectionOptions::rule):
//  - kRadius (default, the paper's): accepted when inscribed_radius >= sigma;
//  - kProbability: accepted when P at the stop position >= p_min.
// Stop position (IntersectionOptions::placement): the inscribed centre (default, the paper's) or
// the argmax of P — the argmax only when it beats the centre by at least placement_margin, since
// the model's own error against the real (off-grid) predicate is of the order of 0.01
// (success_probability.h: measured up to 0.012; on paper_exp1 / paper_row9 up to 0.0104 at
// 2,000 Monte Carlo trials): a smaller modelled gain cannot be told from the model's error, and
// moving the stop for it moved the Monte Carlo success either way by up to 0.005 (issue 13's
// table: 15 of 66 stops with gains of 0.0005-0.003 came out lower than at the centre).
// `accepted` (alias `robust`) says whether the rule accepts it, `refusal` why not.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "baseplan/grid/base_grid.h"
#include "baseplan/plan/inscribed_circle.h"
#include "baseplan/plan/success_probability.h"

namespace baseplan::plan {

/// One tray's base region as planning input. Intersections read the id and the mask; the plan
/// (plan.h) also the base yaw that faces the tray and the objects picked at its stop.
struct TrayMask {
  int tray_id = 0;           ///< caller's tray id (unique)
  grid::RegionMask mask;     ///< on the scenario's BaseGrid
  double yaw = 0.0;          ///< base yaw that faces this tray, Map [rad]
  std::vector<int> objects;  ///< object indices (in the tray) to pick at this tray's stop
};

/// Which intersections may be stops (see the top of this header).
enum class AcceptanceRule { kRadius, kProbability };
/// Where the base stops in an accepted intersection.
enum class StopPlacement { kInscribedCentre, kMaxProbability };
const char* toString(AcceptanceRule r);  ///< "radius", "probability"
const char* toString(StopPlacement p);   ///< "inscribed_centre", "max_probability"
/// Parse the names of toString (case-insensitive). Throw InputError otherwise.
AcceptanceRule parseAcceptanceRule(const std::string& text);
StopPlacement parseStopPlacement(const std::string& text);

/// Most trays one plan can visit: the intersections and the stop selection hold a set of trays
/// as the bits of one 64-bit word (Intersection::tray_bits). A larger task is planned in parts
/// (e.g. one plan per aisle, each naming its trays in the scenario's target_trays).
inline constexpr int kMaxPlanTrays = 64;

struct Intersection {
  std::vector<int> trays;          ///< tray ids, ascending
  std::uint64_t tray_bits = 0;     ///< bit i set for the i-th TrayMask of the input
  grid::RegionMask mask;           ///< AND of the trays' masks
  double inscribed_radius = 0;     ///< [m]
  Eigen::Vector2d centre{0, 0};    ///< inscribed circle centre, Map [m]
  Eigen::Vector2d centroid{0, 0};  ///< mean of member cell centres, Map [m]
  /// The naive stop: the centroid, or the member cell nearest to it when the centroid's cell is
  /// not a member. Map [m]
  Eigen::Vector2d naive_position{0, 0};
  int cell_count = 0;
  CellBox box;  ///< tight bounding box of the members (grid cells)
  /// Success probabilities (success_probability.h); NaN when not evaluated (an intersection the
  /// radius rule refuses is not evaluated).
  double p_centre = std::numeric_limits<double>::quiet_NaN();  ///< at the inscribed centre
  double p_naive = std::numeric_limits<double>::quiet_NaN();   ///< at naive_position
  double p_max = std::numeric_limits<double>::quiet_NaN();     ///< at max_position
  Eigen::Vector2d max_position{0, 0};  ///< centre of the member cell of highest P, Map [m]
  /// The stop position per IntersectionOptions::placement: max_position or the centre
  Eigen::Vector2d position{0, 0};
  double p_position = std::numeric_limits<double>::quiet_NaN();  ///< P at position
  /// Distance from `position` to the nearest non-member square [m] (clearance(), a lower bound of
  /// the free radius, which inscribed_radius overstates by up to 0.21 step on diagonals).
  double clearance = 0;
  bool robust = false;  ///< accepted by the rule (the paper's name; see `refusal`)
  std::string refusal;  ///< why the rule refuses it; empty when accepted
};

struct IntersectionOptions {
  double sigma = 0.10;     ///< base positioning uncertainty [m] (the paper's σ̄, mean deviation)
  int max_order = 0;       ///< λ: largest k visited; 0 = number of trays
  bool prune_thin = true;  ///< do not extend intersections whose every superset must be refused
  AcceptanceRule rule = AcceptanceRule::kRadius;
  double p_min = 0.95;  ///< kProbability: least P at the stop position, in (0, 1]
  StopPlacement placement = StopPlacement::kInscribedCentre;
  /// max_probability: the argmax replaces the inscribed centre only when P there is at least this
  /// much higher (see above); 0: always the argmax. In [0, 1].
  double placement_margin = 0.005;
  double kernel_extent = 5.0;  ///< Gaussian cut at this many s (>= 4), success_probability.h
  InscribedCircleOptions circle;

  std::string validate() const;
  /// The success model of these options (sigma, kernel_extent).
  SuccessModelOptions successModel() const;
};

struct IntersectionResult {
  enum class Status { kOk, kNoRobust };  ///< kNoRobust: not a single accepted intersection
  Status status = Status::kOk;
  std::string message;
  /// Every visited non-empty intersection, ordered by k, then lexicographically by input index.
  std::vector<Intersection> intersections;
  int visited = 0;          ///< subsets whose AND was formed (including empty ones)
  int empty = 0;            ///< of those, empty
  int thin = 0;             ///< non-empty but refused by the rule
  int max_order_found = 0;  ///< largest k with an accepted intersection
  AcceptanceRule rule = AcceptanceRule::kRadius;  ///< the rule applied
  double explore_s = 0;     ///< wall time forming the ANDs and bookkeeping [s]
  double circles_s = 0;     ///< wall time in the inscribed circles [s]
  double success_s = 0;     ///< wall time in the success maps [s]

  /// Indices (into intersections) of the accepted ones.
  std::vector<int> robustIndices() const;
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(IntersectionResult::Status status);

/// Enumerates the intersections. Throws InputError on invalid options, more than kMaxPlanTrays
/// trays, duplicate tray ids or masks whose size differs from grid.size().
IntersectionResult enumerateIntersections(const grid::BaseGrid& grid,
                                          const std::vector<TrayMask>& trays,
                                          const IntersectionOptions& options = {});

}  // namespace baseplan::plan
