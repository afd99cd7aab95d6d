// Bindings of core/pipeline: planning resources, the region IK, scenario regions, the floor map,
// scheme planning on a scenario.

#include "bindings.h"

#include <memory>

#include "baseplan/pipeline/plan_document.h"
#include "baseplan/pipeline/planning_resources.h"
#include "baseplan/pipeline/region_cache.h"
#include "baseplan/pipeline/region_ik.h"
#include "baseplan/pipeline/scenario_floor.h"
#include "baseplan/pipeline/scenario_plan.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/region/region_diagnosis.h"

namespace baseplan::python {

namespace {

using namespace pipeline;

void bindPipelineModule(py::module_& m) {
  py::enum_<RegionIk>(m, "RegionIk", "IK used by the region computation (compute_regions --ik).")
      .value("QUERY", RegionIk::kQuery)
      .value("QUERY_NEIGHBOURHOOD", RegionIk::kQueryNeighbourhood)
      .value("QUERY_FILTERED", RegionIk::kQueryFiltered)
      .value("QUERY_REFINED", RegionIk::kQueryRefined)
      .value("KDL", RegionIk::kKdl)
      .value("ANALYTIC", RegionIk::kAnalytic);
  py::class_<RegionIkOptions>(m, "RegionIkOptions", "The region test's IK (make_region_ik).")
      .def(py::init<>())
      .def(py::init([](RegionIk method, int kdl_attempts) {
             return RegionIkOptions{method, kdl_attempts};
           }),
           py::arg("method"), py::arg("kdl_attempts") = 10)
      .def_readwrite("method", &RegionIkOptions::method, "RegionIk")
      .def_readwrite("kdl_attempts", &RegionIkOptions::kdl_attempts, "KDL solves per grasp")
      .def_readwrite("free_joint_step", &RegionIkOptions::free_joint_step,
                     "analytic: free-joint sample spacing [rad]")
      .def_readwrite("border_free_joint_step", &RegionIkOptions::border_free_joint_step,
                     "analytic: the border search's free-joint spacing [rad]; 0: none")
      .def_readwrite("border_scope", &RegionIkOptions::border_scope,
                     "region.BorderScope: the tray regions' rings or every object region's")
      .def_readwrite("reach_position_tolerance", &RegionIkOptions::reach_position_tolerance,
                     "analytic: grasp tolerance at the reach limit, translation [m]; 0: exact")
      .def_readwrite("reach_orientation_tolerance", &RegionIkOptions::reach_orientation_tolerance,
                     "analytic: grasp tolerance at the reach limit, turn [rad]; 0: exact")
      .def("validate", &RegionIkOptions::validate, "Empty string when valid, else what is wrong.");
  m.def("parse_region_ik", &parseRegionIk, py::arg("name"),
        "'query', 'query_neighbourhood', 'query_filtered', 'query_refined', 'kdl' or 'analytic' "
        "as RegionIk.");
  m.def("region_ik_names", &regionIkNames, "Every RegionIk's name.");
  m.def("region_ik_needs_database", &regionIkNeedsDatabase, py::arg("ik"),
        "Whether the RegionIk asks the reachability database (all but ANALYTIC).");
  py::class_<DatabaseOptions>(m, "DatabaseOptions",
                              "Database file to load (or build there when missing, as a cache), "
                              "or the coarse in-memory one to build.")
      .def(py::init<>())
      .def_readwrite("needed", &DatabaseOptions::needed,
                     "False: load or build no database (db stays None), for the analytic IK")
      .def_readwrite("path", &DatabaseOptions::path, "file; empty: build in memory")
      .def_readwrite("path_is_default", &DatabaseOptions::path_is_default,
                     "path is the tool's default cache file, not one the user named")
      .def_readwrite("build_if_missing", &DatabaseOptions::build_if_missing,
                     "build and save a missing file (a cache)")
      .def_readwrite("joint_step", &DatabaseOptions::joint_step, "[rad]")
      .def_readwrite("xyz_resolution", &DatabaseOptions::xyz_resolution, "[m]")
      .def_readwrite("rpy_resolution", &DatabaseOptions::rpy_resolution, "[rad]")
      .def_readwrite("threads", &DatabaseOptions::threads, "build threads (0: all cores)")
      .def("validate", &DatabaseOptions::validate, "Empty string when valid, else what is wrong.");
  py::class_<PlanningResources>(m, "PlanningResources", "The scenario's robot model and database.")
      .def_property_readonly(
          "model",
          [](const PlanningResources& r) {
            return std::const_pointer_cast<robot::RobotModel>(r.model);
          },
          "the robot model")
      .def_property_readonly(
          "db",
          [](const PlanningResources& r) {
            return std::const_pointer_cast<reach::ReachabilityDb>(r.db);
          },
          "the reachability database (None when DatabaseOptions.needed was False)")
      .def_readonly("db_built", &PlanningResources::db_built, "built now (not loaded)")
      .def_readonly("db_seconds", &PlanningResources::db_seconds, "load or build time [s]");
  m.def(
      "load_planning_resources",
      [](const scene::Scenario& s, const DatabaseOptions& o) { return loadPlanningResources(s, o); },
      py::arg("scenario"), py::arg("options") = DatabaseOptions{},
      py::call_guard<py::gil_scoped_release>(),
      "The scenario's robot (torso at its height) and database, loaded or built.");
  m.def(
      "make_region_ik",
      [](const PlanningResources& r, const RegionIkOptions& o) {
        return std::const_pointer_cast<ik::IkSolver>(makeRegionIk(r, o));
      },
      py::arg("resources"), py::arg("options") = RegionIkOptions{},
      "The region test's IK (an ik.IkSolver) for the resources' robot and database.");
  m.def(
      "tray_tasks",
      [](const scene::Scenario& s, const std::vector<grasp::GraspSet>& g) { return trayTasks(s, g); },
      py::arg("scenario"), py::arg("grasps"),
      "The scenario's trays as region.TrayTask (grasps: one GraspSet per global object index).");
  py::class_<ScenarioRegionContext>(
      m, "ScenarioRegionContext",
      "Robot, database, collision scene and IK of a scenario: a complete region problem, as the "
      "C++ apps build it.")
      .def(py::init<const scene::Scenario&, const PlanningResources&, const RegionIkOptions&>(),
           py::arg("scenario"), py::arg("resources"), py::arg("ik") = RegionIkOptions{})
      .def(py::init([](const scene::Scenario& s, const PlanningResources& r, RegionIk ik) {
             return std::make_unique<ScenarioRegionContext>(s, r, RegionIkOptions{ik});
           }),
           py::arg("scenario"), py::arg("resources"), py::arg("ik"))
      .def_property_readonly(
          "problem", [](const ScenarioRegionContext& c) { return c.problem().trays; },
          "the region problem's trays (region.TrayTask list)")
      .def("compute", &ScenarioRegionContext::compute, py::arg("options"),
           py::call_guard<py::gil_scoped_release>(),
           "compute_regions with reach_radius defaulted to the database's reach.")
      .def(
          "explain_empty_regions",
          [](const ScenarioRegionContext& c, region::RegionSet& regions) {
            region::explainEmptyRegions(c.problem(), regions);
            return regions.message;
          },
          py::arg("regions"), py::call_guard<py::gil_scoped_release>(),
          "Appends to regions.message why a region is empty (region.explain_empty_regions, as the "
          "tools do); returns the message.")
      .def(
          "diagnose_unreachable_object",
          [](const ScenarioRegionContext& c, const region::RegionSet& regions, int tray, int object,
             const region::UnreachableObjectOptions& o) {
            return region::diagnoseUnreachableObject(c.problem(), regions, tray, object, o);
          },
          py::arg("regions"), py::arg("tray"), py::arg("object"),
          py::arg("options") = region::UnreachableObjectOptions{},
          py::call_guard<py::gil_scoped_release>(),
          "region.diagnose_unreachable_object on this context's problem (indices as "
          "region.first_unreachable_object gives them).")
      .def("set_grasps", &ScenarioRegionContext::setGrasps, py::arg("grasps"),
           "Replaces the model-based grasps (one GraspSet per global object index).");
  py::class_<RegionCacheOptions>(m, "RegionCacheOptions",
                                 "The region cache (pipeline/region_cache.h).")
      .def(py::init<>())
      .def_readwrite("enabled", &RegionCacheOptions::enabled, "read and write the cache")
      .def_readwrite("dir", &RegionCacheOptions::dir, "cache folder; empty: default_cache_dir()");
  py::class_<RegionCacheReport>(m, "RegionCacheReport",
                                "What compute_regions_cached read, computed and could not store.")
      .def(py::init<>())
      .def_readonly("trays_from_cache", &RegionCacheReport::trays_from_cache, "trays read")
      .def_readonly("trays_computed", &RegionCacheReport::trays_computed, "trays computed now")
      .def_readonly("recomputed", &RegionCacheReport::recomputed,
                    "per tray computed now, why (\"<tray>: no entry\", ...)")
      .def_readonly("dir", &RegionCacheReport::dir, "the cache folder used (empty: disabled)")
      .def_readonly("store_failures", &RegionCacheReport::store_failures,
                    "why trays computed now could not be stored (one line each)")
      .def_readonly("seconds", &RegionCacheReport::seconds, "[s]");
  m.def("default_cache_dir", &defaultCacheDir,
        "$BASEPLAN_CACHE_DIR, else $XDG_CACHE_HOME/baseplan, else ~/.cache/baseplan.");
  m.def(
      "compute_regions_cached",
      [](const ScenarioRegionContext& context, const region::RegionOptions& options,
         const RegionCacheOptions& cache) {
        RegionCacheReport report;
        region::RegionSet regions = computeRegionsCached(context, options, cache, &report);
        return std::make_pair(std::move(regions), std::move(report));
      },
      py::arg("context"), py::arg("options"), py::arg("cache") = RegionCacheOptions{},
      py::call_guard<py::gil_scoped_release>(),
      "context.compute(options) with the trays whose cache entry exists read from the region "
      "cache and the others computed and stored: (RegionSet, RegionCacheReport). The regions "
      "equal a cold compute.");
  m.def("region_cache_log", &regionCacheLog, py::arg("report"),
        "The lines the tools log for a RegionCacheReport.");
  m.def("tray_region_key", &trayRegionKey, py::arg("context"), py::arg("options"), py::arg("tray"),
        "Tray index `tray`'s region cache key (32 hex digits).");
  py::class_<ScenarioFloorOptions>(m, "ScenarioFloorOptions", "Floor map of a scenario.")
      .def(py::init<>())
      .def_readwrite("map", &ScenarioFloorOptions::map, "FloorMapOptions")
      .def_readwrite("octomap_min_z", &ScenarioFloorOptions::octomap_min_z, "[m]")
      .def_readwrite("base_radius", &ScenarioFloorOptions::base_radius,
                     "[m]; nan: the scenario robot's footprint.radius")
      .def_readwrite("robot_height", &ScenarioFloorOptions::robot_height,
                     "[m]; nan: the scenario robot's footprint.height")
      .def_readwrite("base_height", &ScenarioFloorOptions::base_height,
                     "kick space [m]; nan: the scenario robot's footprint.base_top")
      .def_readwrite("upper_body_radius", &ScenarioFloorOptions::upper_body_radius,
                     "[m]; nan: the scenario robot's footprint.upper_body_radius")
      .def_readwrite("margin", &ScenarioFloorOptions::margin, "[m]")
      .def_readwrite("include_trays", &ScenarioFloorOptions::include_trays,
                     "tray footprints are obstacles");
  m.def("scenario_footprint", &scenarioFootprint, py::arg("scenario"),
        py::arg("options") = ScenarioFloorOptions{}, "The scenario's obstacles on the floor.");
  m.def("scenario_floor_map", &scenarioFloorMap, py::arg("scenario"), py::arg("grid"),
        py::arg("options") = ScenarioFloorOptions{},
        "FloorMap covering grid, start, goal and obstacles (inflated by the base radius).");
  m.def("floor_obstacles_at", &floorObstaclesAt, py::arg("scenario"), py::arg("p_Map"),
        py::arg("options") = ScenarioFloorOptions{},
        "The scenario elements (e.g. 'tables[0] \"bench\"') whose inflated floor footprint "
        "covers the point (x, y) [m]: where the base cannot stand.");
  m.def("require_plannable_targets", &requirePlannableTargets, py::arg("scenario"),
        "Raises InputError when the scenario's target trays are more than one plan holds (64).");
  m.def("scenario_start", &scenarioStart, py::arg("scenario"), py::arg("grid"),
        "Start (x, y) in Map [m] (default: the grid's (x_min, y_min) corner).");
  m.def("scenario_goal", &scenarioGoal, py::arg("scenario"), py::arg("grid"),
        "Goal (x, y) in Map [m] (default: the grid's (x_min, y_max) corner).");
  m.def(
      "tray_object_masks",
      [](const scene::Scenario& s, const region::RegionSet& r) {
        std::vector<std::vector<int>> idx;
        auto t = trayObjectMasks(s, r, &idx);
        return std::make_pair(t, idx);
      },
      py::arg("scenario"), py::arg("regions"),
      "(TrayObjectMasks list with tray_id = Scenario.trays index, object_index per tray).");

  py::class_<ScenarioPlanOptions>(m, "ScenarioPlanOptions", "Options of plan_scenario.")
      .def(py::init<>())
      .def_readwrite("scheme", &ScenarioPlanOptions::scheme, "regular schemes only")
      .def_readwrite("update_stops", &ScenarioPlanOptions::update_stops, "UpdateStops")
      .def_readwrite("sigma", &ScenarioPlanOptions::sigma, "[m]; < 0: the scenario's")
      .def_readwrite("plan", &ScenarioPlanOptions::plan, "PlanOptions")
      .def_readwrite("task", &ScenarioPlanOptions::task,
                     "scene.PlanningTask overriding the scenario's task")
      .def_readwrite("floor", &ScenarioPlanOptions::floor, "ScenarioFloorOptions")
      .def_readwrite("straight_line", &ScenarioPlanOptions::straight_line,
                     "straight-line distances instead of the floor map");
  py::class_<ScenarioPlan, plan::SchemeResult>(
      m, "ScenarioPlan",
      "A scheme planned on a scenario's regions: the plan.SchemeResult (status, rounds, "
      "robustness) and what it was planned on.")
      .def_readonly("trays", &ScenarioPlan::trays, "TrayObjectMasks list as planned")
      .def_readonly("object_index", &ScenarioPlan::object_index,
                    "mask j of trays[t] is Tray.objects[object_index[t][j]]")
      .def_readonly("floor", &ScenarioPlan::floor, "FloorMap or None")
      .def_readonly("start", &ScenarioPlan::start, "Map [m]")
      .def_readonly("goal", &ScenarioPlan::goal, "Map [m]")
      .def_readonly("sigma", &ScenarioPlan::sigma, "[m]")
      .def_readonly("floor_s", &ScenarioPlan::floor_s, "floor map time [s]");
  m.def("apply_planning_task", [](const scene::PlanningTask& t, plan::PlanOptions o) {
          applyPlanningTask(t, o);
          return o;
        }, py::arg("task"), py::arg("options") = plan::PlanOptions{},
        "A copy of options with the task's set fields applied.");
  m.def("plan_scenario", &planScenario, py::arg("scenario"), py::arg("regions"),
        py::arg("options") = ScenarioPlanOptions{}, py::call_guard<py::gil_scoped_release>(),
        "Plans the scheme on computed regions (the app plan_scenario's planning step).");
  m.def("with_scenario_object_indices", &withScenarioObjectIndices, py::arg("plan"),
        py::arg("trays"), py::arg("object_index"),
        "The plan with stop objects as Tray.objects indices.");
  m.def("plan_document_json",
        [](const scene::Scenario& scenario, const region::RegionSet& regions,
           const ScenarioPlan& plan, const std::string& tool, const std::string& ik,
           bool straight_line, int indent) {
          PlanDocumentOptions o;
          o.tool = tool;
          o.ik = ik;
          o.straight_line = straight_line;
          return planDocumentJson(scenario, regions, plan, o, indent);
        },
        py::arg("scenario"), py::arg("regions"), py::arg("plan"), py::arg("tool") = "python",
        py::arg("ik") = "", py::arg("straight_line") = false, py::arg("indent") = 2,
        "plan.json text: the plan document every tool writes (pipeline/plan_document.h; schema "
        "docs/schema/plan.schema.json). Stops carry x, y, yaw, frame_id, tray and object ids and "
        "indices; status 'partial' lists in 'dropped' what is not served.");
  m.def("plan_document_status",
        [](const ScenarioPlan& plan) { return planDocumentStatus(plan, {}); }, py::arg("plan"),
        "'planned', 'partial' (a round leaves a target tray uncovered) or 'no_plan'.");
  m.def("waypoints_yaml", &waypointsYaml, py::arg("scenario"), py::arg("plan"),
        py::arg("round") = 0,
        "waypoints.yaml text: the round's stops as a Nav2 FollowWaypoints goal (poses with "
        "header.frame_id 'map' and a quaternion for the yaw).");
  m.def("tray_masks", &trayMasks, py::arg("regions"),
        "plan.TrayMask list (id = Scenario.trays index) of the computed trays.");
  m.def("round_tray_masks", &roundTrayMasks, py::arg("plan"), py::arg("round"),
        "The tray masks round `round` of the scheme plans with.");
}

}  // namespace

void bindPipeline(py::module_& m) { bindPipelineModule(m); }

}  // namespace baseplan::python
