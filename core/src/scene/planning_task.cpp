#include "baseplan/scene/planning_task.h"

#include "planning_task_yaml.h"

namespace baseplan::scene {

void PlanningTask::overrideWith(const PlanningTask& o) {
  if (o.rule) rule = o.rule;
  if (o.p_min) p_min = o.p_min;
  if (o.plan_p_min) plan_p_min = o.plan_p_min;
  if (o.placement) placement = o.placement;
  if (o.placement_margin) placement_margin = o.placement_margin;
  if (o.objective) objective = o.objective;
  if (o.base_speed) base_speed = o.base_speed;
  if (o.stop_overhead) stop_overhead = o.stop_overhead;
  if (o.recovery_time) recovery_time = o.recovery_time;
}

}  // namespace baseplan::scene

namespace baseplan::detail {

const std::set<std::string>& planningTaskKeys() {
  static const std::set<std::string> keys{"rule",      "p_min",     "plan_p_min",
                                          "placement", "placement_margin", "objective", "base_speed",
                                          "stop_overhead", "recovery_time"};
  return keys;
}

void readPlanningTask(const YamlReader& r, const YAML::Node& n, const std::string& f,
                      scene::PlanningTask& t) {
  if (n["rule"]) t.rule = r.choice(n["rule"], f + ".rule", {"radius", "probability"});
  if (n["p_min"]) {
    const double p = r.number(n["p_min"], f + ".p_min");
    if (!(p > 0 && p <= 1)) r.fail(f + ".p_min", "a probability in (0, 1]", showYaml(n["p_min"]));
    t.p_min = p;
  }
  if (n["plan_p_min"]) {
    const double p = r.number(n["plan_p_min"], f + ".plan_p_min");
    if (!(p >= 0 && p <= 1))
      r.fail(f + ".plan_p_min", "a probability in [0, 1]", showYaml(n["plan_p_min"]));
    t.plan_p_min = p;
  }
  if (n["placement"])
    t.placement =
        r.choice(n["placement"], f + ".placement", {"inscribed_centre", "max_probability"});
  if (n["placement_margin"]) {
    const double m = r.number(n["placement_margin"], f + ".placement_margin");
    if (!(m >= 0 && m <= 1))
      r.fail(f + ".placement_margin", "a probability difference in [0, 1]",
             showYaml(n["placement_margin"]));
    t.placement_margin = m;
  }
  if (n["objective"])
    t.objective = r.choice(n["objective"], f + ".objective",
                           {"fewest_stops", "most_robust", "expected_time"});
  if (n["base_speed"]) t.base_speed = r.positive(n["base_speed"], f + ".base_speed");
  if (n["stop_overhead"]) t.stop_overhead = r.nonNegative(n["stop_overhead"], f + ".stop_overhead");
  if (n["recovery_time"]) t.recovery_time = r.nonNegative(n["recovery_time"], f + ".recovery_time");
}

}  // namespace baseplan::detail
