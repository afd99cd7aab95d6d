# Orchestration: from a scenario to regions, floor map and plans; the experiments of the apps.
baseplan_add_module(pipeline
  SOURCES planning_resources.cpp region_cache.cpp region_ik.cpp scenario_regions.cpp
          scenario_floor.cpp scenario_plan.cpp region_spacing_sweep.cpp experiments.cpp
          plan_document.cpp
  PUBLIC baseplan::plan baseplan::region baseplan::scene baseplan::io baseplan::reach baseplan::ik
  PRIVATE nlohmann_json::nlohmann_json ${OCTOMAP_LIBRARIES})
target_include_directories(baseplan_pipeline SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
