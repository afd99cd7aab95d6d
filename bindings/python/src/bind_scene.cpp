// Bindings of core/scene, core/grasp and core/region.

#include "bindings.h"

#include <memory>

#include "baseplan/grasp/cuboid_grasps.h"
#include "baseplan/grasp/grasp_set.h"
#include "baseplan/grasp/gripper.h"
#include "baseplan/ik/ik_solver.h"
#include "baseplan/grid/base_grid.h"
#include "baseplan/validity/configuration_checker.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/region/region_diagnosis.h"
#include "baseplan/region/region_io.h"
#include "baseplan/scene/allowed_collisions.h"
#include "baseplan/scene/collision_scene.h"
#include "baseplan/scene/robot_description.h"
#include "baseplan/scene/srdf.h"
#include "baseplan/scene/scenario_loader.h"
#include "baseplan/scene/scene.h"

namespace baseplan::python {

namespace {

using robot::RobotModel;
using ModelPtr = std::shared_ptr<RobotModel>;

// The region problem of a scenario as the Python functions take it: its trays with `grasps`, the
// robot's tool frame and base height, the solver and the checker.
region::RegionProblem scenarioProblem(const scene::Scenario& s,
                                      const std::vector<grasp::GraspSet>& grasps,
                                      std::shared_ptr<ik::IkSolver> ik_solver,
                                      std::shared_ptr<validity::ConfigurationChecker> checker) {
  region::RegionProblem p;
  p.trays = pipeline::trayTasks(s, grasps);
  p.X_GraspTip = s.robot.gripper.X_GraspTip();  // the tool frame's axes
  p.base_height = s.robot.base_height;          // base_link above the floor
  p.ik = std::move(ik_solver);
  p.checker = std::move(checker);
  return p;
}

void bindSceneModule(py::module_& m) {
  using namespace scene;
  py::class_<BoxShape>(m, "BoxShape",
                       "A solid box: X_MapBox (4x4) at its centre, edge lengths [m].")
      .def(py::init<>())
      .def_readwrite("id", &BoxShape::id, "identifier")
      .def_readwrite("X_MapBox", &BoxShape::X_MapBox, "4x4 box centre in Map")
      .def_readwrite("size", &BoxShape::size, "full edge lengths (x, y, z) [m]");
  py::class_<CylinderShape>(m, "CylinderShape", "A solid cylinder, axis along its z [m].")
      .def(py::init<>())
      .def_readwrite("id", &CylinderShape::id, "identifier")
      .def_readwrite("X_MapCylinder", &CylinderShape::X_MapCylinder, "4x4 cylinder centre in Map")
      .def_readwrite("radius", &CylinderShape::radius, "[m]")
      .def_readwrite("length", &CylinderShape::length, "[m]");
  py::class_<TrayObject>(m, "TrayObject",
                         "A box-shaped part in a tray (X_TrayObject at its centre).")
      .def(py::init<>())
      .def_readwrite("id", &TrayObject::id, "identifier")
      .def_readwrite("X_TrayObject", &TrayObject::X_TrayObject,
                     "4x4 object centre pose in the tray frame")
      .def_readwrite("size", &TrayObject::size, "full edge lengths [m]");
  py::class_<Tray>(m, "Tray",
                   "A tray; frame at the centre of the floor's top surface, x along its length.")
      .def(py::init<>())
      .def_readwrite("id", &Tray::id, "identifier")
      .def_readwrite("X_MapTray", &Tray::X_MapTray, "4x4 tray pose in Map")
      .def_readwrite("size", &Tray::size, "outer length, width, height [m]")
      .def_readwrite("wall_thickness", &Tray::wall_thickness, "[m]")
      .def_readwrite("floor_thickness", &Tray::floor_thickness, "[m]")
      .def_readwrite("objects", &Tray::objects, "list of TrayObject (assign a whole list)")
      .def_readwrite("target_objects", &Tray::target_objects, "ids; empty: all objects")
      .def_readwrite("approach_yaw", &Tray::approach_yaw, "Map base yaw [rad]; NaN: default")
      .def_readwrite("tag_id", &Tray::tag_id, "-1: none")
      .def_readwrite("X_TagTray", &Tray::X_TagTray, "4x4 tray pose in the tag frame")
      .def("parts_in_tray_frame", &Tray::partsInTrayFrame, "floor and four walls as BoxShapes")
      .def("base_yaw", &Tray::baseYaw, "base yaw used at this tray [rad]")
      .def("target_indices", &Tray::targetIndices,
           "Indices of the target objects (all when empty).")
      .def("object_index", &Tray::objectIndex, py::arg("object_id"), "-1 when absent");
  py::class_<Table>(m, "Table", "A table: X_MapTable at the top surface centre.")
      .def(py::init<>())
      .def_readwrite("id", &Table::id, "identifier")
      .def_readwrite("X_MapTable", &Table::X_MapTable, "4x4 table top centre in Map")
      .def_readwrite("size", &Table::size, "top length, width [m]")
      .def_readwrite("thickness", &Table::thickness, "[m]")
      .def_readwrite("leg", &Table::leg, "[m]; 0: solid block")
      .def("parts", &Table::parts, "boxes in the Map frame");
  py::class_<Shelf>(m, "Shelf", "A shelf open towards -x; X_MapShelf at the footprint centre.")
      .def(py::init<>())
      .def_readwrite("id", &Shelf::id, "identifier")
      .def_readwrite("X_MapShelf", &Shelf::X_MapShelf, "4x4 shelf footprint centre in Map")
      .def_readwrite("size", &Shelf::size, "depth, width, height [m]")
      .def_readwrite("thickness", &Shelf::thickness, "[m]")
      .def_readwrite("board_heights", &Shelf::board_heights, "[m]")
      .def("parts", &Shelf::parts, "boxes in the Map frame");
  py::class_<BaseFootprint>(m, "BaseFootprint",
                            "The mobile base as the floor map sees it, for routing between stops "
                            "(YAML robot.footprint; scene/scene.h). Default: Fetch's.")
      .def(py::init<>())
      .def_readwrite("radius", &BaseFootprint::radius, "floor obstacles are grown by it [m]")
      .def_readwrite("base_top", &BaseFootprint::base_top,
                     "the base fits under table tops and trays higher than this [m]")
      .def_readwrite("upper_body_radius", &BaseFootprint::upper_body_radius,
                     "a table top over the base is grown by it instead of radius [m]")
      .def_readwrite("height", &BaseFootprint::height,
                     "obstacles below this height block the floor [m]")
      .def("validate", &BaseFootprint::validate, "Empty string when valid, else what is wrong.");
  py::class_<RobotSettings>(
      m, "RobotSettings",
      "The scenario robot: URDF, chain (root/tip links, arm joints), held joints, allowed-collision "
      "list (scene/robot_description.h).")
      .def(py::init<>())
      .def_readwrite("urdf", &RobotSettings::urdf, "absolute path")
      .def_readwrite("allowed_collisions", &RobotSettings::allowed_collisions, "path or ''")
      .def_readwrite("srdf", &RobotSettings::srdf, "SRDF path (disable_collisions pairs) or ''")
      .def_readwrite("ignored_collision_links", &RobotSettings::ignored_collision_links,
                     "links whose collision geometry is not used")
      .def_readwrite("torso_height", &RobotSettings::torso_height, "[m]")
      .def_readwrite("description", &RobotSettings::description,
                     "robot.yaml read for defaults, or ''")
      .def_readwrite("root_link", &RobotSettings::root_link, "'' = the URDF's root")
      .def_readwrite("tip_link", &RobotSettings::tip_link, "the tool frame's link")
      .def_readwrite("arm_joints", &RobotSettings::arm_joints, "[] = the default chain")
      .def_readwrite("held_joints", &RobotSettings::held_joints,
                     "dict chain joint -> held value [rad or m]")
      .def_readwrite("joint_values", &RobotSettings::joint_values,
                     "dict other joint -> value [rad or m]")
      .def_readwrite("torso_joint", &RobotSettings::torso_joint,
                     "the held joint torso_height sets, or ''")
      .def_readwrite("base_height", &RobotSettings::base_height, "[m]")
      .def_readwrite("padding", &RobotSettings::padding, "[m]")
      .def_readwrite("gripper", &RobotSettings::gripper, "grasp.Gripper")
      .def_readwrite("footprint", &RobotSettings::footprint, "BaseFootprint (routing)");
  py::class_<PlanningTask>(m, "PlanningTask",
                           "How the plan is chosen (scene/planning_task.h); None: the planner's "
                           "default.")
      .def(py::init<>())
      .def_readwrite("rule", &PlanningTask::rule, "'radius' or 'probability'")
      .def_readwrite("p_min", &PlanningTask::p_min, "probability rule: least P per stop")
      .def_readwrite("plan_p_min", &PlanningTask::plan_p_min, "whole-plan target")
      .def_readwrite("placement", &PlanningTask::placement,
                     "'inscribed_centre' or 'max_probability'")
      .def_readwrite("placement_margin", &PlanningTask::placement_margin,
                     "max_probability: least gain in P over the centre to move")
      .def_readwrite("objective", &PlanningTask::objective,
                     "'fewest_stops', 'most_robust' or 'expected_time'")
      .def_readwrite("base_speed", &PlanningTask::base_speed, "[m/s]")
      .def_readwrite("stop_overhead", &PlanningTask::stop_overhead, "[s] per stop")
      .def_readwrite("recovery_time", &PlanningTask::recovery_time, "[s] per failed arrival")
      .def("override_with", &PlanningTask::overrideWith, py::arg("other"),
           "Every field set in other replaces this one's.");
  py::class_<Scenario>(m, "Scenario",
                       "The environment in the Map frame plus the planning inputs (start, goal as "
                       "(x, y, yaw), target trays, sigma [m]).")
      .def(py::init<>())
      .def_readwrite("name", &Scenario::name, "name")
      .def_readwrite("source", &Scenario::source, "file it was loaded from")
      .def_readwrite("robot", &Scenario::robot, "robot settings")
      .def_readwrite("trays", &Scenario::trays, "tray ids / trays")
      .def_readwrite("tables", &Scenario::tables, "tables")
      .def_readwrite("shelves", &Scenario::shelves, "shelves")
      .def_readwrite("boxes", &Scenario::boxes, "boxes")
      .def_readwrite("cylinders", &Scenario::cylinders, "cylinders")
      .def_readwrite("octomap", &Scenario::octomap,
                     "absolute path of a .bt file or "
                     "")
      .def_readwrite("has_start", &Scenario::has_start, "start given")
      .def_readwrite("has_goal", &Scenario::has_goal, "goal given")
      .def_readwrite("start", &Scenario::start, "(x, y, yaw) in Map [m, rad]")
      .def_readwrite("goal", &Scenario::goal, "(x, y, yaw) in Map [m, rad]")
      .def_readwrite("target_trays", &Scenario::target_trays, "tray ids to pick from (empty: all)")
      .def_readwrite("sigma", &Scenario::sigma, "base positioning uncertainty [m]")
      .def_readwrite("task", &Scenario::task, "PlanningTask: how the plan is chosen")
      .def_readwrite("grasps", &Scenario::grasps, "CuboidGraspOptions")
      .def("tray_index", &Scenario::trayIndex, py::arg("id"), "-1 when absent")
      .def("object_count", &Scenario::objectCount, "Objects over all trays.")
      .def("global_object_index", &Scenario::globalObjectIndex, py::arg("tray"), py::arg("object"),
           "Index of object `object` of tray `tray` over all trays.")
      .def("target_tray_indices", &Scenario::targetTrayIndices,
           "Indices of target_trays (all when empty).")
      .def("validate", &Scenario::validate, "Empty string when consistent.");

  m.def("model_based_grasps", &modelBasedGrasps, py::arg("scenario"),
        "cuboid_grasps(scenario.grasps) for every object, indexed by global object index.");
  m.def("load_scenario", &loadScenario, py::arg("path"),
        "Reads and validates a scenario YAML file. Raises InputError naming file and field.");
  m.def("load_scenario_from_string", &loadScenarioFromString, py::arg("yaml"), py::arg("base_dir"),
        py::arg("source") = "<scenario>",
        "Same from YAML text; relative paths are resolved against base_dir.");

  m.def(
      "load_robot",
      [](const RobotSettings& settings, const std::string& source) {
        return std::const_pointer_cast<robot::RobotModel>(loadRobot(settings, source));
      },
      py::arg("settings"), py::arg("source") = "<python>",
      "The RobotModel a scenario's robot settings describe (scene/robot_description.h: root/tip "
      "links, arm and held joints), checked as a planning arm. Raises InputError naming "
      "robot.<field>.");

  py::class_<AllowedCollisionPair>(m, "AllowedCollisionPair",
                                   "Two robot link names exempt from self collision, and why.")
      .def(py::init<>())
      .def_readwrite("a", &AllowedCollisionPair::a, "link name (a < b)")
      .def_readwrite("b", &AllowedCollisionPair::b, "link name (a < b)")
      .def_readwrite("reason", &AllowedCollisionPair::reason, "'adjacent', 'default' or 'always'");
  py::class_<AllowedCollisions>(m, "AllowedCollisions",
                                "Robot link pairs exempt from the self-collision check.")
      .def(py::init<>())
      .def_readwrite("pairs", &AllowedCollisions::pairs, "sorted by (a, b)")
      .def("allowed", &AllowedCollisions::allowed, py::arg("a"), py::arg("b"),
           "Whether link pair (a, b) is exempt from the self-collision check.")
      .def_static("load", &AllowedCollisions::load, py::arg("path"), py::arg("model"),
                  "Reads the YAML list. Raises InputError when malformed or a link is unknown.")
      .def("save", &AllowedCollisions::save, py::arg("path"), py::arg("robot_name"),
           "Writes the YAML list.");
  py::class_<AllowedCollisionOptions>(
      m, "AllowedCollisionOptions",
      "Options of generate_allowed_collisions (random samples, seed).")
      .def(py::init<>())
      .def_readwrite("samples", &AllowedCollisionOptions::samples,
                     "random configurations for 'always'")
      .def_readwrite("seed", &AllowedCollisionOptions::seed,
                     "random seed (same seed, same result)");
  m.def("load_srdf_allowed_collisions", &loadSrdfAllowedCollisions, py::arg("path"),
        py::arg("model"),
        "The <disable_collisions> pairs of an SRDF as AllowedCollisions (scene/srdf.h). Raises "
        "InputError naming the file and field.");
  m.def("generate_allowed_collisions", &generateAllowedCollisions, py::arg("model"),
        py::arg("options") = AllowedCollisionOptions{}, py::call_guard<py::gil_scoped_release>(),
        "Adjacent, default-colliding and always-colliding link pairs of the model.");
  m.def("self_colliding_pairs", &selfCollidingPairs, py::arg("model"), py::arg("q"),
        py::arg("allowed") = nullptr,
        "Link-name pairs in collision for arm values q [rad], skipping allowed pairs.");
  m.def("default_configuration", &defaultConfiguration, py::arg("model"),
        "0 clamped into each arm joint's limits [rad].");

  py::class_<CollisionOptions>(
      m, "CollisionOptions",
      "Options of CollisionScene: self-collision cache size, finger gap [m].")
      .def(py::init<>())
      .def_readwrite("config_id_count", &CollisionOptions::config_id_count,
                     "configuration ids to cache self collision for (db.joint_grid.size())")
      .def_readwrite("closed_finger_gap", &CollisionOptions::closed_finger_gap, "[m]")
      .def_readwrite("check_self_collision", &CollisionOptions::check_self_collision,
                     "also check self collision")
      .def("validate", &CollisionOptions::validate, "Empty string when valid, else what is wrong.");

  py::class_<validity::ConfigurationChecker, std::shared_ptr<validity::ConfigurationChecker>>(
      m, "ConfigurationChecker", "Collision validity of robot configurations (abstract).");
  py::class_<CollisionScene, validity::ConfigurationChecker, std::shared_ptr<CollisionScene>>(
      m, "CollisionScene",
      "FCL collision checking of the robot against a Scenario (trays, tables, obstacles, objects, "
      "OctoMap) and itself. X_MapBase: base_link in Map (4x4); q: arm values [rad].")
      .def(py::init([](ModelPtr model, const Scenario& s, AllowedCollisions a,
                       const CollisionOptions& o) {
             return std::make_shared<CollisionScene>(model, s, std::move(a), o);
           }),
           py::arg("model"), py::arg("scenario"), py::arg("allowed") = AllowedCollisions{},
           py::arg("options") = CollisionOptions{})
      .def(
          "is_base_collision_free",
          [](const CollisionScene& c, const Eigen::Isometry3d& X) {
            auto s = c.makeScratch();
            return c.isBaseCollisionFree(X, *s);
          },
          py::arg("X_MapBase"), "Base, torso and head free of the scene at X_MapBase.")
      .def(
          "is_arm_collision_free",
          [](const CollisionScene& c, const Eigen::Isometry3d& X, const Eigen::VectorXd& q,
             int target_object, double opening_width) {
            auto s = c.makeScratch();
            validity::GraspContext g{target_object, opening_width};
            return c.isArmCollisionFree(X, q, ik::kNoConfigId, g, *s);
          },
          py::arg("X_MapBase"), py::arg("q"), py::arg("target_object") = -1,
          py::arg("opening_width") = -1.0,
          "Arm links free of the scene (minus global object target_object) and no self collision; "
          "fingers opened to opening_width [m] (< 0: held value).")
      .def(
          "is_self_collision_free",
          [](const CollisionScene& c, const Eigen::VectorXd& q) {
            auto s = c.makeScratch();
            return c.isSelfCollisionFree(q, ik::kNoConfigId, *s);
          },
          py::arg("q"), "No self collision for arm values q [rad] (allowed pairs skipped).")
      .def("primitive_count", &CollisionScene::primitiveCount,
           "Scene primitives (boxes, cylinders; the octree counts as one).");

  m.def(
      "load_scenario_robot",
      [](const Scenario& s) { return std::const_pointer_cast<RobotModel>(loadScenarioRobot(s)); },
      py::arg("scenario"),
      "The scenario's RobotModel: its URDF with the torso at robot.torso_height [m].");
  m.def(
      "make_collision_scene",
      [](ModelPtr model, const Scenario& s, std::uint64_t n) {
        return std::const_pointer_cast<CollisionScene>(makeCollisionScene(model, s, n));
      },
      py::arg("model"), py::arg("scenario"), py::arg("config_id_count") = 0,
      "CollisionScene with the scenario's allowed-collision list and a self-collision cache for "
      "config_id_count ids (db.joint_grid.size()), as the C++ apps build it.");
}

void bindGrasp(py::module_& m) {
  using namespace grasp;
  py::class_<Grasp>(m, "Grasp",
                    "A gripper pose X_ObjectGrasp (4x4, gripper_link: x approach, y closing axis) "
                    "in the object frame, with the finger opening [m] and a score.")
      .def(py::init<>())
      .def(py::init([](const Eigen::Isometry3d& X, double w, double s) {
             return Grasp{X, w, s};
           }),
           py::arg("X_ObjectGrasp"), py::arg("opening_width") = 0.0, py::arg("score") = 1.0)
      .def_readwrite("X_ObjectGrasp", &Grasp::X_ObjectGrasp, "4x4 gripper pose in the object frame")
      .def_readwrite("opening_width", &Grasp::opening_width, "[m]")
      .def_readwrite("score", &Grasp::score, "quality, higher is better");
  py::class_<GraspSet>(m, "GraspSet", "All grasps of one object.")
      .def(py::init<>())
      .def(py::init([](const std::string& id, std::vector<Grasp> g) {
             return GraspSet{id, std::move(g)};
           }),
           py::arg("object_id"), py::arg("grasps"))
      .def_readwrite("object_id", &GraspSet::object_id, "object id")
      .def_readwrite("grasps", &GraspSet::grasps, "grasps")
      .def("__len__", [](const GraspSet& g) { return g.grasps.size(); });
  py::class_<Gripper>(m, "Gripper",
                      "The gripper as configuration (grasp/gripper.h): finger joints, opening "
                      "range, the tool frame's approach and closing axes. Default: Fetch's.")
      .def(py::init<>())
      .def_readwrite("finger_joints", &Gripper::finger_joints,
                     "joint names; None: the tip's prismatic joints; []: none")
      .def_readwrite("closed_gap", &Gripper::closed_gap, "finger gap at joint values 0 [m]")
      .def_readwrite("min_opening", &Gripper::min_opening, "[m]")
      .def_readwrite("max_opening", &Gripper::max_opening, "[m]")
      .def_readwrite("approach_axis", &Gripper::approach_axis, "unit axis in the tip frame")
      .def_readwrite("closing_axis", &Gripper::closing_axis, "unit axis in the tip frame")
      .def("validate", &Gripper::validate, "Empty string when valid, else what is wrong.")
      .def("X_GraspTip", [](const Gripper& g) { return g.X_GraspTip().matrix(); },
           "4x4 tool frame in the grasp frame (x approach, y closing)");
  py::class_<CuboidGraspOptions>(m, "CuboidGraspOptions", "Model-based grasps of boxes.")
      .def(py::init<>())
      .def_readwrite("max_opening", &CuboidGraspOptions::max_opening, "[m]")
      .def_readwrite("clearance", &CuboidGraspOptions::clearance, "[m]")
      .def_readwrite("depth", &CuboidGraspOptions::depth, "fingertips below the top face [m]")
      .def_readwrite("top_down", &CuboidGraspOptions::top_down, "generate top-down grasps")
      .def_readwrite("yaw_count", &CuboidGraspOptions::yaw_count, "1 or 2")
      .def_readwrite("side", &CuboidGraspOptions::side, "generate side grasps")
      .def_readwrite("max_grasps", &CuboidGraspOptions::max_grasps, "0: all")
      .def_readwrite("min_opening", &CuboidGraspOptions::min_opening,
                     "narrowest side the fingers hold [m]")
      .def("validate", &CuboidGraspOptions::validate,
           "Empty string when valid, else what is wrong.");
  m.def("cuboid_grasps", &cuboidGrasps, py::arg("object_id"), py::arg("size"),
        py::arg("options") = CuboidGraspOptions{},
        "Grasps of a box of full edge lengths `size` [m] (object frame at its centre).");
}

void bindRegion(py::module_& m) {
  using namespace region;
  py::class_<BaseGrid>(m, "BaseGrid",
                       "Grid of candidate base positions in Map: cell (ix, iy) centre at "
                       "(origin_x + step ix, origin_y + step iy) [m]; index iy * nx + ix. A "
                       "RegionMask is a uint8 array of size nx * ny (reshape(ny, nx) = image).")
      .def(py::init<>())
      .def(py::init([](double ox, double oy, double step, int nx, int ny) {
             return BaseGrid{ox, oy, step, nx, ny};
           }),
           py::arg("origin_x"), py::arg("origin_y"), py::arg("step"), py::arg("nx"), py::arg("ny"))
      .def_readwrite("origin_x", &BaseGrid::origin_x, "[m]")
      .def_readwrite("origin_y", &BaseGrid::origin_y, "[m]")
      .def_readwrite("step", &BaseGrid::step, "[m]")
      .def_readwrite("nx", &BaseGrid::nx, "columns (along Map x)")
      .def_readwrite("ny", &BaseGrid::ny, "rows (along Map y)")
      .def("size", &BaseGrid::size, "Number of cells nx * ny.")
      .def("index", &BaseGrid::index, py::arg("ix"), py::arg("iy"), "Cell index iy * nx + ix.")
      .def(
          "cell_centre", [](const BaseGrid& g, int i) { return g.cellCentre(i); }, py::arg("index"),
          "Map (x, y) of a cell centre [m].")
      .def(
          "cell_centres",
          [](const BaseGrid& g) {
            std::vector<Eigen::Vector2d> c(static_cast<std::size_t>(g.size()));
            for (int i = 0; i < g.size(); ++i) c[i] = g.cellCentre(i);
            return pointsArray<2>(c);
          },
          "(nx * ny, 2) array of all cell centres [m], index order.")
      .def("reshape", &maskImage, py::arg("mask"), "A flat mask as a (ny, nx) uint8 image.")
      .def(
          "extent",
          [](const BaseGrid& g) {
            return std::array<double, 4>{
                g.origin_x - g.step / 2, g.origin_x + g.step * (g.nx - 0.5),
                g.origin_y - g.step / 2, g.origin_y + g.step * (g.ny - 0.5)};
          },
          "(xmin, xmax, ymin, ymax) of the cells' outer edges [m] (matplotlib imshow extent).")
      .def("validate", &BaseGrid::validate, "Empty string when valid, else what is wrong.");

  m.def(
      "mask_count", [](const RegionMask& m) { return m.count(); }, py::arg("mask"),
      "Number of member cells.");

  py::enum_<BorderScope>(m, "BorderScope",
                         "Which cells region growing's border search looks at (region_builder.h).")
      .value("TRAY_REGIONS", BorderScope::kTrayRegions)
      .value("OBJECT_REGIONS", BorderScope::kObjectRegions);

  py::class_<RegionOptions>(m, "RegionOptions", "Options of compute_regions.")
      .def(py::init<>())
      .def_readwrite("grid_step", &RegionOptions::grid_step, "[m]")
      .def_readwrite("reach_radius", &RegionOptions::reach_radius,
                     "horizontal arm reach [m], > 0 (db.max_horizontal_reach)")
      .def_readwrite("threads", &RegionOptions::threads, "0: all hardware threads")
      .def_readwrite("trays", &RegionOptions::trays, "tray indices; empty: all")
      .def_readwrite("grow", &RegionOptions::grow,
                     "region growing by continuation after the grid pass (solvers with solveNear)")
      .def("validate", &RegionOptions::validate, "Empty string when valid, else what is wrong.");

  py::class_<ObjectRegion>(m, "ObjectRegion", "Cells from which one object is graspable.")
      .def_readonly("tray", &ObjectRegion::tray, "tray index in Scenario.trays")
      .def_readonly("object", &ObjectRegion::object, "object index in Tray.objects")
      .def_readonly("global_object", &ObjectRegion::global_object, "Scenario.global_object_index")
      .def_readonly("tray_id", &ObjectRegion::tray_id, "tray id")
      .def_readonly("object_id", &ObjectRegion::object_id, "object id")
      .def_readonly("mask", &ObjectRegion::mask, "flat uint8 mask on RegionSet.grid");
  py::class_<TrayRegion>(m, "TrayRegion", "A tray's base region: AND of its target objects'.")
      .def_readonly("tray", &TrayRegion::tray, "tray index in Scenario.trays")
      .def_readonly("tray_id", &TrayRegion::tray_id, "tray id")
      .def_readonly("yaw", &TrayRegion::yaw, "base yaw at this tray, Map [rad]")
      .def_readonly("target_objects", &TrayRegion::target_objects,
                    "object indices that must be graspable")
      .def_readonly("domain", &TrayRegion::domain, "cells sampled (flat mask)")
      .def_readonly("mask", &TrayRegion::mask, "flat uint8 mask on RegionSet.grid");
  py::enum_<RegionStatus>(m, "RegionStatus")
      .value("OK", RegionStatus::kOk)
      .value("UNREACHABLE_OBJECT", RegionStatus::kUnreachableObject)
      .value("EMPTY_TRAY_REGION", RegionStatus::kEmptyTrayRegion);
  py::class_<RegionCounts>(m, "RegionCounts", "Work counters of compute_regions.")
      .def_readonly("cells", &RegionCounts::cells, "(tray, cell) pairs sampled")
      .def_readonly("base_collisions", &RegionCounts::base_collisions,
                    "(tray, cell) pairs where base/torso/head collide")
      .def_readonly("grasp_tests", &RegionCounts::grasp_tests,
                    "(cell, object, grasp) triples tested")
      .def_readonly("voxel_skips", &RegionCounts::voxel_skips,
                    "grasp tests rejected by may_have_candidates")
      .def_readonly("candidates", &RegionCounts::candidates, "candidate configurations checked")
      .def_readonly("graspable", &RegionCounts::graspable, "(cell, object) pairs graspable")
      .def_readonly("grown", &RegionCounts::grown, "of which added by region growing")
      .def_readonly("border_searches", &RegionCounts::border_searches,
                    "(cell, object) pairs searched with the border IK while growing")
      .def_readonly("border_found", &RegionCounts::border_found,
                    "of which graspable (included in grown)");
  py::class_<RegionSet>(m, "RegionSet", "Every computed object's and tray's region on one grid.")
      .def_readonly("grid", &RegionSet::grid, "the BaseGrid")
      .def_readonly("trays", &RegionSet::trays, "tray ids / trays")
      .def_readonly("objects", &RegionSet::objects, "object indices per tray")
      .def_readonly("status", &RegionSet::status, "status enum")
      .def_readonly("message", &RegionSet::message, "why (empty when OK)")
      .def_readonly("counts", &RegionSet::counts, "work counters")
      .def_readonly("seconds", &RegionSet::seconds, "wall time [s]")
      .def_readonly("threads", &RegionSet::threads, "worker threads (0: all cores)")
      .def(
          "tray_mask",
          [](const RegionSet& r, const std::string& id) {
            const auto* t = r.tray(id);
            if (!t) throw InputError::field("<python>", "tray_id", "a computed tray", id);
            return maskImage(r.grid, t->mask);
          },
          py::arg("tray_id"), "The tray's region as a (ny, nx) uint8 image.")
      .def(
          "object_mask",
          [](const RegionSet& r, const std::string& tray, const std::string& object) {
            const auto* o = r.object(tray, object);
            if (!o)
              throw InputError::field("<python>", "object", "a computed object",
                                      tray + "/" + object);
            return maskImage(r.grid, o->mask);
          },
          py::arg("tray_id"), py::arg("object_id"), "An object's region as a (ny, nx) image.")
      .def("area", &RegionSet::area, py::arg("mask"), "Area of a mask [m^2].");

  m.def("encode_rle", &encodeRle, py::arg("mask"),
        "Run lengths of a mask (alternating 0s and 1s, starting with 0s), as regions.json.");
  m.def("decode_rle", &decodeRle, py::arg("runs"), py::arg("size"),
        "Flat uint8 mask of `size` cells from run lengths.");
  m.def(
      "regions_json",
      [](const RegionSet& r, const scene::Scenario& s) { return regionsJson(r, s.name); },
      py::arg("regions"), py::arg("scenario"), "regions.json text (see region_io.h).");
  m.def(
      "write_regions_json",
      [](const std::string& path, const RegionSet& r, const scene::Scenario& s) {
        writeRegionsJson(path, r, s.name);
      },
      py::arg("path"), py::arg("regions"), py::arg("scenario"), "Writes regions.json.");
  py::class_<RegionImageOptions>(m, "RegionImageOptions", "Options of write_regions_png.")
      .def(py::init<>())
      .def_readwrite("pixels_per_cell", &RegionImageOptions::pixels_per_cell,
                     "image pixels per grid cell")
      .def_readwrite("object_tray", &RegionImageOptions::object_tray, "-1: all trays' regions");
  m.def(
      "write_regions_png",
      [](const std::string& path, const RegionSet& r, const scene::Scenario& s,
         const RegionImageOptions& o) {
        writeRegionsPng(path, r, pipeline::trayTasks(s, scene::modelBasedGrasps(s)), o);
      },
      py::arg("path"), py::arg("regions"), py::arg("scenario"),
      py::arg("options") = RegionImageOptions{},
      "PNG top view of the regions (Map x right, y up), tray outlines from the scenario.");

  py::class_<ObjectTask>(m, "ObjectTask", "One object of a tray: pose, grasps, checker index.")
      .def(py::init<>())
      .def_readwrite("id", &ObjectTask::id, "object id")
      .def_readwrite("X_TrayObject", &ObjectTask::X_TrayObject, "4x4 pose in the tray frame")
      .def_readwrite("global_index", &ObjectTask::global_index,
                     "the checker's object number (left out while grasped); -1: none")
      .def_readwrite("grasps", &ObjectTask::grasps, "GraspSet (X_ObjectGrasp)");
  py::class_<TrayTask>(m, "TrayTask",
                       "One tray as the region computation sees it (plain data, Map frame).")
      .def(py::init<>())
      .def_readwrite("id", &TrayTask::id, "tray id")
      .def_readwrite("X_MapTray", &TrayTask::X_MapTray, "4x4 pose in Map")
      .def_readwrite("footprint", &TrayTask::footprint, "outer length, width [m]")
      .def_readwrite("base_yaw", &TrayTask::base_yaw, "base yaw at this tray, Map [rad]")
      .def_readwrite("objects", &TrayTask::objects, "ObjectTask list")
      .def_readwrite("target_objects", &TrayTask::target_objects, "indices into objects")
      .def("validate", &TrayTask::validate, "Empty string when valid, else what is wrong.");
  m.def(
      "make_base_grid",
      [](const scene::Scenario& s, const RegionOptions& o) {
        return makeBaseGrid(pipeline::trayTasks(s, scene::modelBasedGrasps(s)), o);
      },
      py::arg("scenario"), py::arg("options"),
      "The BaseGrid covering the sampling areas of options.trays.");
  m.def(
      "compute_regions",
      [](const scene::Scenario& s, const std::vector<grasp::GraspSet>& grasps,
         std::shared_ptr<ik::IkSolver> ik_solver,
         std::shared_ptr<validity::ConfigurationChecker> checker, const RegionOptions& o) {
        return computeRegions(scenarioProblem(s, grasps, std::move(ik_solver), std::move(checker)),
                              o);
      },
      py::arg("scenario"), py::arg("grasps"), py::arg("ik"), py::arg("checker"), py::arg("options"),
      py::call_guard<py::gil_scoped_release>(),
      "Every object's and tray's base region (paper V-B). grasps: one GraspSet per object by "
      "global object index (model_based_grasps). Status, not an exception, when a region is "
      "empty.");
  m.def(
      "explain_empty_regions",
      [](const scene::Scenario& s, const std::vector<grasp::GraspSet>& grasps,
         std::shared_ptr<ik::IkSolver> ik_solver,
         std::shared_ptr<validity::ConfigurationChecker> checker, RegionSet& regions) {
        explainEmptyRegions(scenarioProblem(s, grasps, std::move(ik_solver), std::move(checker)),
                            regions);
        return regions.message;
      },
      py::arg("scenario"), py::arg("grasps"), py::arg("ik"), py::arg("checker"),
      py::arg("regions"), py::call_guard<py::gil_scoped_release>(),
      "Appends to regions.message why a region is empty (an object no position reaches: the "
      "region test taken apart, naming what the robot touches; a tray no one position serves: "
      "the most targets one position reaches), with the arguments that computed `regions`. "
      "Returns the message; nothing is added when the status is OK.");

  // The diagnosis behind explain_empty_regions' text, as data (region/region_diagnosis.h).
  py::class_<validity::CollisionContact>(m, "CollisionContact",
                                         "What a robot link touched (configuration_checker.h).")
      .def_readonly("link", &validity::CollisionContact::link, "the robot link in contact")
      .def_readonly("other", &validity::CollisionContact::other,
                    "the scene primitive's id, or the other link when self")
      .def_readonly("self", &validity::CollisionContact::self,
                    "a collision of the robot with itself");
  py::class_<RejectionCount>(m, "RejectionCount", "One kind of rejection and how often.")
      .def_readonly("contact", &RejectionCount::contact,
                    "CollisionContact (names empty when the checker cannot tell)")
      .def_readonly("count", &RejectionCount::count, "how often");
  py::class_<UnreachableObjectOptions>(m, "UnreachableObjectOptions",
                                       "Options of diagnose_unreachable_object.")
      .def(py::init<>())
      .def_readwrite("max_cells", &UnreachableObjectOptions::max_cells,
                     "at most this many cells of the sampling area are tested, evenly spread (> 0)")
      .def("validate", &UnreachableObjectOptions::validate,
           "Empty string when valid, else what is wrong.");
  using UOD = UnreachableObjectDiagnosis;
  py::class_<UOD>(m, "UnreachableObjectDiagnosis",
                  "Why an object has no base region: the region test taken apart at a sample of "
                  "the tray's cells (region_diagnosis.h says which test counts what).")
      .def_readonly("tray_id", &UOD::tray_id, "tray id")
      .def_readonly("object_id", &UOD::object_id, "object id")
      .def_readonly("grasps", &UOD::grasps, "the object's grasps")
      .def_readonly("grasps_tip_blocked", &UOD::grasps_tip_blocked,
                    "of which the links rigid with the tip collide at the grasp")
      .def_readonly("tip_contacts", &UOD::tip_contacts,
                    "what those links touch (RejectionCount list, most first)")
      .def_readonly("cells", &UOD::cells, "cells of the sampling area tested")
      .def_readonly("cells_base_blocked", &UOD::cells_base_blocked,
                    "of which the fixed links (base, torso, head) collide")
      .def_readonly("base_contacts", &UOD::base_contacts, "what the fixed links touch")
      .def_readonly("pairs", &UOD::pairs, "(cell, grasp) pairs tested with the IK")
      .def_readonly("pairs_without_ik", &UOD::pairs_without_ik,
                    "of which the IK gives no candidate")
      .def_readonly("cells_with_ik", &UOD::cells_with_ik,
                    "free cells where some grasp has a candidate")
      .def_readonly("candidates", &UOD::candidates, "candidates of the other pairs, all checked")
      .def_readonly("self_collisions", &UOD::self_collisions, "of which in self collision")
      .def_readonly("free_candidates", &UOD::free_candidates,
                    "of which accepted (nonzero: the region missed a cell)")
      .def_readonly("arm_contacts", &UOD::arm_contacts,
                    "what the other candidates touch, and the self-collision pairs")
      .def_readonly("grasp_z_min", &UOD::grasp_z_min, "lowest grasp above the floor, Map z [m]")
      .def_readonly("grasp_z_max", &UOD::grasp_z_max, "highest grasp above the floor [m]")
      .def_readonly("base_height", &UOD::base_height, "base_link above the floor [m]")
      .def("explanation", &UOD::explanation, "One paragraph for a user.");
  using ETD = EmptyTrayRegionDiagnosis;
  py::class_<ETD>(m, "EmptyTrayRegionDiagnosis",
                  "Why a tray whose objects are each reachable has no region, from their masks.")
      .def_readonly("tray_id", &ETD::tray_id, "tray id")
      .def_readonly("targets", &ETD::targets, "the tray's target objects")
      .def_readonly("most_from_one", &ETD::most_from_one,
                    "the most targets whose regions share one cell")
      .def_readonly("best_cell", &ETD::best_cell, "such a cell's centre (x, y) in Map [m]")
      .def_readonly("best_objects", &ETD::best_objects, "the targets reached from best_cell")
      .def_readonly("apart_a", &ETD::apart_a,
                    "two targets whose regions share no cell, farthest apart (empty: none)")
      .def_readonly("apart_b", &ETD::apart_b, "the other of the two")
      .def_readonly("apart_distance", &ETD::apart_distance,
                    "centre distance of their closest cells [m]")
      .def("explanation", &ETD::explanation, "One paragraph for a user.");
  m.def(
      "first_unreachable_object",
      [](const RegionSet& regions) -> py::object {
        const ObjectRegion* o = firstUnreachableObject(regions);
        if (!o) return py::none();
        return py::cast(*o);
      },
      py::arg("regions"),
      "The ObjectRegion (a copy) that regions.status UNREACHABLE_OBJECT names: the first target "
      "object, tray by tray, whose region is empty; None when there is none. Its tray and "
      "object are the indices diagnose_unreachable_object takes.");
  m.def(
      "diagnose_unreachable_object",
      [](const scene::Scenario& s, const std::vector<grasp::GraspSet>& grasps,
         std::shared_ptr<ik::IkSolver> ik_solver,
         std::shared_ptr<validity::ConfigurationChecker> checker, const RegionSet& regions,
         int tray, int object, const UnreachableObjectOptions& o) {
        return diagnoseUnreachableObject(
            scenarioProblem(s, grasps, std::move(ik_solver), std::move(checker)), regions, tray,
            object, o);
      },
      py::arg("scenario"), py::arg("grasps"), py::arg("ik"), py::arg("checker"), py::arg("regions"),
      py::arg("tray"), py::arg("object"), py::arg("options") = UnreachableObjectOptions{},
      py::call_guard<py::gil_scoped_release>(),
      "Why object `object` (index into the tray's objects) of tray `tray` (index into the "
      "scenario's trays) has no region, with the arguments that computed `regions`: an "
      "UnreachableObjectDiagnosis. Raises InputError for indices out of range or a tray not "
      "computed.");
  m.def("diagnose_empty_tray_region", &diagnoseEmptyTrayRegion, py::arg("regions"), py::arg("tray"),
        "Why tray `tray` (index into the scenario's trays) has no region although each target "
        "is reachable: an EmptyTrayRegionDiagnosis from the target masks.");

  py::class_<GraspWitness>(m, "GraspWitness", "The configuration that made an object graspable.")
      .def_readonly("grasp", &GraspWitness::grasp, "index into the object's GraspSet")
      .def_readonly("q", &GraspWitness::q, "[rad]")
      .def_readonly("config_id", &GraspWitness::config_id, "database configuration index")
      .def_readonly("X_BaseGrasp", &GraspWitness::X_BaseGrasp,
                    "4x4 tool-frame target in base_link (the grasp times Gripper.X_GraspTip())");
  m.def(
      "object_graspable_at",
      [](const scene::Scenario& s, const std::vector<grasp::GraspSet>& grasps,
         std::shared_ptr<ik::IkSolver> ik_solver,
         std::shared_ptr<validity::ConfigurationChecker> checker, const Eigen::Isometry3d& X,
         int tray, int object) -> py::object {
        const RegionProblem p = scenarioProblem(s, grasps, std::move(ik_solver), checker);
        GraspWitness w;
        bool ok;
        {
          py::gil_scoped_release release;
          auto scratch = checker->makeScratch();
          ok = objectGraspableAt(p, X, tray, object, *scratch, &w);
        }
        if (!ok) return py::none();
        return py::cast(w);
      },
      py::arg("scenario"), py::arg("grasps"), py::arg("ik"), py::arg("checker"),
      py::arg("X_MapBase"), py::arg("tray"), py::arg("object"),
      "Off-grid test at a 4x4 base pose: a GraspWitness when object `object` of tray `tray` "
      "(indices) is graspable, else None.");
}

}  // namespace

void bindScene(py::module_& scene, py::module_& grasp, py::module_& region) {
  bindGrasp(grasp);        // before scene: Scenario.grasps is a CuboidGraspOptions
  bindSceneModule(scene);  // before region: its functions take a Scenario and a checker
  bindRegion(region);
}

}  // namespace baseplan::python
