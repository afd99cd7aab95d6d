#pragma once
// The experiments the tools run on top of a scenario plan (plan_scenario --repeat,
// --compare-schemes, --monte-carlo): median stage timings over repeated planning, the paper's
// Table II comparison of the regular schemes on the same regions, and the Monte Carlo execution
// check of every planned round.
//
// Frames: Map (x forward, y left, z up). Units m, rad, s.

#include <string>
#include <vector>

#include "baseplan/pipeline/scenario_plan.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/plan/execution_check.h"

namespace baseplan::pipeline {

/// Wall time of each sequencing stage [s] (plan::StageTimings without the per-plan detail).
struct StageTimes {
  double explore_s = 0, robust_s = 0, success_s = 0, select_s = 0, route_s = 0;
  double sum() const { return explore_s + robust_s + success_s + select_s + route_s; }
};

struct PlanStageTimings {
  StageTimes largest;  ///< per stage, the largest over the planned rounds
  StageTimes total;    ///< per stage, the sum over the planned rounds
  /// Median over the repetitions of the sum of the stages' largest figures [s] (the whole
  /// sequencing stage of the slowest round, P(x) included).
  double median_sum_s = 0;
  int repeats = 1;  ///< plans the medians are over
};

/// The stage timings of `first` (static schemes: its one planned round) and, with repeat > 1, of
/// repeat - 1 more plans with the same options on the same regions: each figure is the median over
/// the repetitions. Throws InputError for repeat < 1.
PlanStageTimings medianStageTimings(const ScenarioPlan& first, const scene::Scenario& scenario,
                                    const region::RegionSet& regions,
                                    const ScenarioPlanOptions& options, int repeat);

/// One regular scheme planned on the same regions both ways (update_schemes.h).
struct SchemeComparison {
  plan::Scheme scheme = plan::Scheme::kRegAll;
  ScenarioPlan fewest;        ///< UpdateStops::kFewest
  ScenarioPlan static_count;  ///< UpdateStops::kStaticCount
  /// partitionRobustness of the rounds' masks over the fixed partition, averaged over rounds [m].
  double fixed_partition_robustness = 0.0;
};

/// Reg/ALL, Reg/updateR and Reg/updateT planned with `options` (scheme and update_stops
/// overridden) on `regions`; `partition` (tray ids per stop, e.g. one plan's round-0 stops) is the
/// fixed partition that every scheme's masks are measured on.
std::vector<SchemeComparison> compareRegularSchemes(
    const scene::Scenario& scenario, const region::RegionSet& regions,
    const ScenarioPlanOptions& options, const std::vector<std::vector<int>>& partition);

/// The Monte Carlo check of one planned round.
struct RoundExecution {
  int round = 0;
  plan::ExecutionCheck check;
  double seconds = 0.0;  ///< wall time of the check [s]
};

/// plan::checkExecution of every planned round of `plan` (static schemes: round 0 only), with the
/// stop objects as Tray::objects indices and context.graspablePredicate(&seeds) as the off-grid
/// test (`seeds`: the regions `plan` was made from, computed with keep_witnesses). Throws
/// InputError on bad options.
std::vector<RoundExecution> checkScenarioPlanExecution(const ScenarioRegionContext& context,
                                                       const region::RegionSet& seeds,
                                                       const ScenarioPlan& plan,
                                                       const plan::ExecutionCheckOptions& options);

/// plan::planToJson of `plan` (stops with Tray::objects indices) with the scenario's ids beside the
/// indices: per stop "tray_ids" and "object_ids", per tray status "name".
std::string planJsonWithIds(const plan::Plan& plan, const scene::Scenario& scenario);

}  // namespace baseplan::pipeline
