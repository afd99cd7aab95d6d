#pragma once
// From a scenario to a plan: the glue between core/scene + core/reach + core/region (base regions)
// and core/plan (sequencing), shared by the apps plan_scenario, tray_design and compute_regions.
//
//  - ScenarioRegionContext: the robot, the reachability database, the scenario's collision scene
//    and the IK used by the region computation, i.e. a complete region::RegionProblem that stays
//    alive for off-grid checks (Monte Carlo) after the regions are computed.
//  - scenarioFloorMap: the floor occupancy grid of the scenario for routing (tables, shelves, box
//    and cylinder obstacles, tray footprints and the OctoMap's occupied voxels between
//    octomap_min_z and robot_height projected to the floor, all inflated by the base radius).
//  - regularTrays / planScenario: per-object masks of the target trays -> update schemes (ALL,
//    updateR, updateT with the paper's pairing pick order).
//  - sweepTraySpacingWithRegions: the section V-F sweep with regions recomputed for two
//    neighbouring trays at every spacing (each tray is an obstacle for the other's region).
// Units m, rad; Map frame (x forward, y left, z up).

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "baseplan/ik/ik_solver.h"
#include "baseplan/plan/execution_check.h"
#include "baseplan/plan/floor_map.h"
#include "baseplan/plan/intersections.h"
#include "baseplan/plan/update_schemes.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/robot/robot_model.h"
#include "baseplan/scene/collision_scene.h"
#include "baseplan/scene/scene.h"

namespace baseplan::plan {

/// Which IK the region computation uses (see apps/compute_regions --ik).
enum class RegionIk {
  kQuery,               ///< reach::DbIkQuery: the configurations of the grasp's voxel
  kQueryNeighbourhood,  ///< DbIkQuery over the voxel and its 3^6 - 1 neighbours
  kQueryFiltered,       ///< the neighbourhood, keeping configurations within one voxel size
  kQueryRefined,  ///< the voxel's configurations refined to the exact grasp (region/refined_ik.h)
  kKdl            ///< KDL LMA, only where the neighbourhood is non-empty
};
const char* toString(RegionIk ik);
/// Parses "query", "query_neighbourhood", "query_filtered", "kdl"; throws InputError otherwise.
RegionIk regionIkFromString(const std::string& name);
/// Every RegionIk's name, in enum order (for command-line choices).
std::vector<std::string> regionIkNames();

struct DatabaseOptions {
  std::string path;             ///< reachability database file; empty: build a coarse one in memory
  double joint_step = 0.6;      ///< in-memory database joint step [rad]
  double xyz_resolution = 0.2;  ///< in-memory voxel size [m]
  double rpy_resolution = 0.5;  ///< in-memory voxel angle [rad]
  int kdl_attempts = 10;        ///< KDL: LMA solves per grasp at most

  std::string validate() const;
};

/// The robot model of the scenario and its reachability database (loaded from options.path or
/// built). Throws InputError (bad file, model mismatch, bad options).
struct PlanningResources {
  std::shared_ptr<const robot::RobotModel> model;
  std::shared_ptr<const reach::ReachabilityDb> db;
};
PlanningResources loadPlanningResources(const scene::Scenario& scenario,
                                        const DatabaseOptions& options);

/// A complete RegionProblem for one scenario (holds its own copy of the scenario, so the problem's
/// pointers stay valid for the context's lifetime; not copyable or movable). Thread-safe for
/// concurrent compute() / objectGraspableAt calls with one CheckerScratch per thread.
class ScenarioRegionContext {
 public:
  ScenarioRegionContext(const scene::Scenario& scenario, const PlanningResources& resources,
                        RegionIk ik = RegionIk::kQuery, int kdl_attempts = 10);
  ~ScenarioRegionContext();
  ScenarioRegionContext(const ScenarioRegionContext&) = delete;
  ScenarioRegionContext& operator=(const ScenarioRegionContext&) = delete;

  const scene::Scenario& scenario() const { return scenario_; }
  const region::RegionProblem& problem() const { return problem_; }
  const scene::CollisionScene& checker() const { return *checker_; }
  const ik::IkSolver& ik() const { return *ik_; }
  const PlanningResources& resources() const { return resources_; }

  /// Replaces the model-based grasps (region::modelBasedGrasps) with others, one GraspSet per
  /// global object index — e.g. the perceived grasp groups of random bins. Call before compute().
  /// Throws InputError when the count does not match the scenario's objects.
  void setGrasps(std::vector<grasp::GraspSet> grasps);

  /// computeRegions(problem(), options) with options.reach_radius set to the database's horizontal
  /// reach when it is 0. Throws InputError on invalid options.
  region::RegionSet compute(region::RegionOptions options) const;

  /// A GraspablePredicate for checkExecution: tray_id = index into Scenario::trays, object_index
  /// = index into Tray::objects (-1: every target object of the tray), tested off-grid with
  /// region::objectGraspableAt at planarPose(x, y, yaw). Keeps one CheckerScratch per calling
  /// thread. The context must outlive the predicate. With `seeds` (regions computed with
  /// RegionOptions::keep_witnesses; must outlive the predicate too), each test first continues from
  /// the witness of the object's nearest region cell (within 0.5 m), as the grid itself does.
  GraspablePredicate graspablePredicate(const region::RegionSet* seeds = nullptr) const;

 private:
  scene::Scenario scenario_;
  PlanningResources resources_;
  std::shared_ptr<const scene::CollisionScene> checker_;
  std::vector<std::unique_ptr<ik::IkSolver>> solvers_;  // owned IKs; ik_ is the outermost
  const ik::IkSolver* ik_ = nullptr;
  region::RegionProblem problem_;
};

struct ScenarioFloorOptions {
  FloorMapOptions map;          ///< step, inflation (base radius 0.30 m), snap radius
  double octomap_min_z = 0.02;  ///< OctoMap voxels whose centre is above this height... [m]
  double robot_height = 1.10;   ///< ...and below this one block the floor (Fetch, torso down) [m]
  double margin = 1.0;          ///< the map covers the base grid, start, goal, obstacles + this
  bool include_trays = true;    ///< tray footprints are obstacles (they stand on furniture anyway)
  /// Kick space: a table on legs whose underside is higher than base_height lets the base under its
  /// top (Fetch's base: 0.36 m tall). Its top then blocks only the upper body: the top's rectangle
  /// is inflated by upper_body_radius instead of the base radius (FloorRect::inflation); its legs
  /// block as usual. The region computation
  /// has checked every stop's whole robot against the table in 3D; this only lets routes reach the
  /// stops it found under a top. Trays whose bottom is above base_height are inflated the same way.
  double base_height = 0.38;        ///< [m]
  double upper_body_radius = 0.10;  ///< Fetch: the torso column ahead of the base centre [m]

  std::string validate() const;
};

/// The scenario's obstacles projected to the floor: tables and shelves (their full top/footprint
/// rectangle; a table with kick space: its legs and its top shrunk as above), boxes (the footprint
/// of their rotated box, when the box spans any height in [octomap_min_z, robot_height]), cylinders
/// (a circle when the axis is vertical, else the footprint of their bounding box) and, optionally,
/// trays.
FloorFootprint scenarioFootprint(const scene::Scenario& scenario,
                                 const ScenarioFloorOptions& options = {});
/// Occupied leaves of an OctoMap .bt file whose centre z is in [min_z, max_z], projected to xy
/// (one point per occupied xy column at the tree's resolution; pruned leaves cover several). Throws
/// InputError when the file cannot be read.
std::vector<Eigen::Vector2d> octomapFloorPoints(const std::string& path, double min_z,
                                                double max_z);
/// The floor map covering the grid, start/goal and the footprint, grown by options.margin.
std::shared_ptr<FloorMap> scenarioFloorMap(const scene::Scenario& scenario,
                                           const region::BaseGrid& grid,
                                           const ScenarioFloorOptions& options = {});

/// Start and goal of the scenario in the Map frame. When the scenario gives none: start = the
/// grid's (x_min, y_min) corner, goal = its (x_min, y_max) corner (the aisle side of a row of
/// trays faced along +x).
Eigen::Vector2d scenarioStart(const scene::Scenario& scenario, const region::BaseGrid& grid);
Eigen::Vector2d scenarioGoal(const scene::Scenario& scenario, const region::BaseGrid& grid);

/// One RegularTray per computed tray of `regions` that is a target tray of the scenario, with
/// tray_id = the index into Scenario::trays and object_masks = the tray's target objects' masks in
/// TrayRegion::target_objects order. `object_index[t][j]` (when given) receives the Tray::objects
/// index of the j-th mask of tray t. Trays with no target objects are skipped.
std::vector<RegularTray> regularTrays(const scene::Scenario& scenario,
                                      const region::RegionSet& regions,
                                      std::vector<std::vector<int>>* object_index = nullptr);

/// The paper's pairing pick order (pairingPickOrder) from the target objects' xy in their trays.
std::vector<std::vector<int>> scenarioPairingOrder(
    const scene::Scenario& scenario, const std::vector<RegularTray>& trays,
    const std::vector<std::vector<int>>& object_index);

/// Parses "all", "updateR", "updateT" (case-insensitive). Throws InputError otherwise.
Scheme regularSchemeFromString(const std::string& name);

struct ScenarioPlanOptions {
  Scheme scheme = Scheme::kRegAll;                  ///< regular schemes only
  UpdateStops update_stops = UpdateStops::kFewest;  ///< updateR/updateT (update_schemes.h)
  double sigma = -1.0;                              ///< [m]; < 0: the scenario's sigma
  PlanOptions plan;  ///< plan.intersections.sigma is overwritten by sigma
  ScenarioFloorOptions floor;
  bool straight_line = false;  ///< straight-line distances instead of the floor map

  std::string validate() const;
};

struct ScenarioPlan {
  SchemeResult scheme;
  std::vector<RegularTray> trays;              ///< as planned (updateT: with its pick order)
  std::vector<std::vector<int>> object_index;  ///< mask j of trays[t] is Tray::objects[..[t][j]]
  std::shared_ptr<FloorMap> floor;             ///< null with straight_line
  Eigen::Vector2d start{0, 0}, goal{0, 0};
  double sigma = 0.0;
  double floor_s = 0.0;  ///< building the floor map [s]
};

/// Plans the scheme on computed regions. Throws InputError on bad options or when the regions hold
/// no target tray.
ScenarioPlan planScenario(const scene::Scenario& scenario, const region::RegionSet& regions,
                          const ScenarioPlanOptions& options = {});

/// The plan's stop objects translated to Tray::objects indices (Plan stops hold mask indices).
Plan withScenarioObjectIndices(const Plan& plan, const std::vector<RegularTray>& trays,
                               const std::vector<std::vector<int>>& object_index);

/// The tray masks that round `round` of the plan's scheme plans with (ALL: AND of every object;
/// updateR: AND of the objects still in the tray, pick_order[round..]; updateT: the round's target
/// object). A tray whose pick order is exhausted by `round` is left out. Throws InputError for a
/// negative round.
std::vector<TrayRegion> roundTrayMasks(const ScenarioPlan& plan, int round);

/// Mean over the groups of a fixed partition (tray ids per stop, e.g. Reg/ALL's stops) of the
/// inscribed radius of the AND of the groups' masks [m] (0 for an empty AND; groups whose trays
/// are all absent from `masks` are skipped). Measures how a scheme's masks widen the same stops,
/// independently of the stop selection (which may merge more trays into fewer, thinner stops).
double partitionRobustness(const region::BaseGrid& grid, const std::vector<TrayRegion>& masks,
                           const std::vector<std::vector<int>>& partition);

/// plan/plan_writer's tray regions (id = Scenario::trays index) of the computed trays.
std::vector<TrayRegion> planTrayRegions(const region::RegionSet& regions);

struct TraySpacingOptions {
  double sigma = 0.10;           ///< [m]
  std::vector<double> spacings;  ///< centre-to-centre [m], > 0; empty: 0.40 .. 1.20 every 0.05
  /// Map direction from the tray to its neighbour; zero: the tray's own -x axis projected to the
  /// floor (for paper_row9's trays, yaw -pi/2, that is Map +y, the row direction).
  Eigen::Vector2d row_direction{0, 0};
  region::RegionOptions regions;  ///< grid step, threads (trays are set here)

  std::string validate() const;
};

struct TraySpacingRow {
  double spacing = 0.0;  ///< [m]
  double radius = 0.0;   ///< inscribed radius of region(tray) AND region(neighbour) [m]
  Eigen::Vector2d centre{0, 0};
  int cells_a = 0, cells_b = 0, cells_both = 0;
  double region_s = 0.0;  ///< region computation wall time [s]
  region::RegionStatus status = region::RegionStatus::kOk;
};

struct TraySpacingResult {
  std::vector<TraySpacingRow> rows;  ///< ascending spacing
  /// Largest swept spacing such that every swept spacing up to it has radius >= sigma; -1: none.
  double largest_spacing = -1.0;
};

/// For each spacing: a scenario with `base`'s furniture and obstacles, tray `tray` of `base` (with
/// its objects) and a copy of it shifted by the spacing along the row direction (every other tray
/// removed, both trays targets); both trays' regions are recomputed (each tray and its objects are
/// obstacles for the other's), and the inscribed radius of their intersection is measured.
/// `progress` (optional) is called after each spacing. Throws InputError on bad options, a bad tray
/// index or an invalid shifted scenario.
TraySpacingResult sweepTraySpacingWithRegions(
    const scene::Scenario& base, int tray, const PlanningResources& resources,
    const TraySpacingOptions& options, RegionIk ik = RegionIk::kQuery,
    const std::function<void(const TraySpacingRow&)>& progress = {});

}  // namespace baseplan::plan
