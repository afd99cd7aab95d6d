#pragma once
// How a scenario's (or session's) plan is to be chosen, as plain data from YAML: the acceptance
// rule, stop placement, objective and expected-time parameters of the sequencing stage
// (plan/intersections.h, plan/stop_selection.h, plan/expected_time.h). Unset fields keep the
// planner's defaults (radius rule, inscribed centre, fewest stops; 0.95, 0.5 m/s, 17 s, 30 s).
//
// YAML (scenario: a top-level `task:` mapping; session: inside its `task:` mapping, overriding the
// scenario's field by field):
//   rule: radius            # radius (the paper's r >= sigma) | probability (P >= p_min per stop)
//   p_min: 0.95             # probability rule: least P per stop, in (0, 1]
//   plan_p_min: 0.9         # whole-plan target: product of the stops' P >= this, in [0, 1]
//   placement: inscribed_centre   # inscribed_centre | max_probability
//   placement_margin: 0.005 # max_probability: least gain in P over the centre to move, in [0, 1]
//   objective: fewest_stops       # fewest_stops | most_robust | expected_time
//   base_speed: 0.5         # [m/s] > 0
//   stop_overhead: 17       # [s] >= 0, per stop
//   recovery_time: 30       # [s] >= 0, per failed arrival

#include <optional>
#include <string>

namespace baseplan::scene {

struct PlanningTask {
  std::optional<std::string> rule;
  std::optional<double> p_min;
  std::optional<double> plan_p_min;
  std::optional<std::string> placement;
  std::optional<double> placement_margin;
  std::optional<std::string> objective;
  std::optional<double> base_speed;
  std::optional<double> stop_overhead;
  std::optional<double> recovery_time;

  /// Every field set in `other` replaces this one's.
  void overrideWith(const PlanningTask& other);
};

}  // namespace baseplan::scene
