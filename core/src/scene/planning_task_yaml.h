#pragma once
// Internal (not installed): reading a PlanningTask from YAML, shared by the scenario and session
// loaders.

#include <set>
#include <string>

#include "../common/yaml_reader.h"
#include "baseplan/scene/planning_task.h"

namespace baseplan::detail {

/// The YAML keys of a PlanningTask (for the loaders' checkKeys).
const std::set<std::string>& planningTaskKeys();

/// Reads the PlanningTask keys present in mapping `n` (field name `f` for errors) into `t`.
void readPlanningTask(const YamlReader& r, const YAML::Node& n, const std::string& f,
                      scene::PlanningTask& t);

}  // namespace baseplan::detail
