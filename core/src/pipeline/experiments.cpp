#include "baseplan/pipeline/experiments.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <nlohmann/json.hpp>

#include "baseplan/common/error.h"
#include "baseplan/plan/plan_writer.h"

namespace baseplan::pipeline {
namespace {

constexpr int kStages = 5;

// Per stage the largest and the total over the planned rounds: {largest x5, total x5}.
std::array<double, 2 * kStages> stageFigures(const plan::SchemeResult& scheme) {
  std::array<double, 2 * kStages> a{};
  for (const auto& r : scheme.rounds) {
    if (scheme.static_plan && r.round > 0) continue;
    const auto& tm = r.plan.timings;
    const double v[kStages] = {tm.explore_s, tm.robust_s, tm.success_s, tm.select_s, tm.route_s};
    for (int i = 0; i < kStages; ++i) a[i] = std::max(a[i], v[i]), a[kStages + i] += v[i];
  }
  return a;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

PlanStageTimings medianStageTimings(const ScenarioPlan& first, const scene::Scenario& scenario,
                                    const region::RegionSet& regions,
                                    const ScenarioPlanOptions& options, int repeat) {
  if (repeat < 1)
    throw InputError::field("medianStageTimings", "repeat", ">= 1", std::to_string(repeat));
  std::vector<std::array<double, 2 * kStages>> reps{stageFigures(first)};
  std::vector<double> sums{reps[0][0] + reps[0][1] + reps[0][2] + reps[0][3] + reps[0][4]};
  for (int k = 1; k < repeat; ++k) {
    reps.push_back(stageFigures(planScenario(scenario, regions, options)));
    const auto& a = reps.back();
    sums.push_back(a[0] + a[1] + a[2] + a[3] + a[4]);
  }
  std::array<double, 2 * kStages> med{};
  for (int i = 0; i < 2 * kStages; ++i) {
    std::vector<double> column;
    for (const auto& a : reps) column.push_back(a[i]);
    med[i] = median(column);
  }
  PlanStageTimings out;
  out.largest = {med[0], med[1], med[2], med[3], med[4]};
  out.total = {med[5], med[6], med[7], med[8], med[9]};
  out.median_sum_s = median(sums);
  out.repeats = repeat;
  return out;
}

std::vector<SchemeComparison> compareRegularSchemes(
    const scene::Scenario& scenario, const region::RegionSet& regions,
    const ScenarioPlanOptions& options, const std::vector<std::vector<int>>& partition) {
  std::vector<SchemeComparison> out;
  for (plan::Scheme scheme :
       {plan::Scheme::kRegAll, plan::Scheme::kRegUpdateR, plan::Scheme::kRegUpdateT}) {
    SchemeComparison c;
    c.scheme = scheme;
    ScenarioPlanOptions o = options;
    o.scheme = scheme;
    o.update_stops = plan::UpdateStops::kFewest;
    c.fewest = planScenario(scenario, regions, o);
    o.update_stops = plan::UpdateStops::kStaticCount;
    c.static_count = planScenario(scenario, regions, o);
    for (const auto& r : c.fewest.rounds)
      c.fixed_partition_robustness +=
          partitionRobustness(regions.grid, roundTrayMasks(c.fewest, r.round), partition);
    if (!c.fewest.rounds.empty()) c.fixed_partition_robustness /= c.fewest.rounds.size();
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<RoundExecution> checkScenarioPlanExecution(const ScenarioRegionContext& context,
                                                       const region::RegionSet& seeds,
                                                       const ScenarioPlan& plan,
                                                       const plan::ExecutionCheckOptions& options) {
  const plan::GraspablePredicate graspable = context.graspablePredicate(&seeds);
  std::vector<RoundExecution> out;
  for (const auto& r : plan.rounds) {
    if (plan.static_plan && r.round > 0) continue;
    const auto t0 = std::chrono::steady_clock::now();
    RoundExecution e;
    e.round = r.round;
    e.check = plan::checkExecution(
        withScenarioObjectIndices(r.plan, plan.trays, plan.object_index), graspable, options);
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.push_back(std::move(e));
  }
  return out;
}

std::string planJsonWithIds(const plan::Plan& plan, const scene::Scenario& scenario) {
  using nlohmann::json;
  json j = json::parse(plan::planToJson(plan, -1));
  for (auto& stop : j["stops"]) {
    json ids = json::array(), oids = json::array();
    for (std::size_t k = 0; k < stop["trays"].size(); ++k) {
      const int t = stop["trays"][k].get<int>();
      ids.push_back(scenario.trays.at(t).id);
      json o = json::array();
      for (const auto& idx : stop["objects"][k])
        o.push_back(scenario.trays.at(t).objects.at(idx.get<int>()).id);
      oids.push_back(o);
    }
    stop["tray_ids"] = ids;
    stop["object_ids"] = oids;
  }
  for (auto& t : j["trays"]) t["name"] = scenario.trays.at(t["id"].get<int>()).id;
  return j.dump();
}

}  // namespace baseplan::pipeline
