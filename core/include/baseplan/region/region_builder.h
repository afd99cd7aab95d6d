#pragma once
// Base regions (the paper, section V-B): for every object, the cells of the BaseGrid from which the
// robot can grasp it without collision; for every tray, the AND over its target objects. The
// problem is plain per-tray data (region/tray_task.h); collision checking is asked of an injected
// validity::ConfigurationChecker and candidate configurations of an ik::IkSolver, so this module
// never sees the scene's geometry or the collision library.
//
// A cell (x, y) of the grid with the tray's base yaw (TrayTask::base_yaw) gives the base pose
// X_MapBase = planarPose(x, y, yaw). Object j is graspable from it when the fixed part of the robot
// (base, torso, head) is collision-free there and one of the object's grasps, expressed in the base
// frame,
//     X_BaseGrasp = X_MapBase^-1 * X_MapTray * X_TrayObject * X_ObjectGrasp,
// has a candidate configuration (ik::IkSolver::forEachCandidate: the database configurations of its
// voxel for the IK query, the solver's solutions for KDL) that the ConfigurationChecker accepts
// with the object excluded from the scene and the fingers opened to the grasp's width. The first
// accepted candidate ends the search; cells where no grasp passes IkSolver::mayHaveCandidates are
// rejected before any collision work.
//
// Continuation: along a grid row the configuration accepted for an object at one cell seeds the
// next cell (IkSolver::solveNear: the grasp moved 2 cm in the base frame, so a local descent of a
// few steps finds the exact solution of the same branch); only when that fails are the solver's
// candidates asked. Solvers without exact solutions (the plain database query) ignore it.
// Region growing then closes each object's region under continuation: a domain cell next to the
// region is tried again from each region neighbour's configuration (4-neighbours, fixed order),
// round by round until no cell joins. Border cells that the row order happened to miss (and holes)
// are filled, so a region no longer depends on the direction its rows were swept. With
// RegionProblem::border_ik a cell that continuation does not reach is also searched once with that
// solver's candidates (the analytic IK at a finer free-joint step): the border cells whose only
// collision-free configurations lie between two of `ik`'s free-joint samples join too.
//
// Sampling area per tray: the cells whose centre lies within reach_radius (horizontally) of at
// least one grasp of the tray's objects (reach_radius: an upper bound of the tip's horizontal
// distance from base_link's z axis, e.g. ReachabilityDb::maxHorizontalReach() or
// ik::AnalyticIk::maxHorizontalReach()). No grasp can be reached from a cell outside it, so the
// sampling area never clips a region (before issue 14 it also required the tray centre to lie
// ahead of the base, which cut object regions off at the side). The grid covers every computed
// tray's area; its origin is snapped to multiples of the step.
//
// Base pose: base_link at RegionProblem::base_height above the Map floor (basePose).
//
// Parallel over (tray, grid row) with std::thread; each cell's answer is independent of the others,
// so the result does not depend on the number of threads. This header never includes FCL.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <memory>

#include "baseplan/grid/base_grid.h"
#include "baseplan/ik/ik_solver.h"
#include "baseplan/region/tray_task.h"
#include "baseplan/validity/configuration_checker.h"

namespace baseplan::region {

using grid::BaseGrid;
using grid::RegionMask;
using validity::CheckerScratch;
using validity::ConfigurationChecker;
using validity::GraspContext;

struct RegionOptions {
  double grid_step = 0.02;    ///< [m]
  double reach_radius = 0.0;  ///< horizontal reach of the arm from base_link's z axis [m]; > 0
  int threads = 0;            ///< 0: all hardware threads
  /// Keep, per object, the configuration that made each of its cells graspable
  /// (ObjectRegion::witnesses): for independent checks and as seeds of off-grid tests.
  bool keep_witnesses = false;
  /// Region growing after the grid pass (see above); off: the grid pass alone.
  bool grow = true;
  /// Compute each base-frame grasp pose's self-collision-free IK candidates once and share them
  /// between cells, objects and trays (only for solvers whose candidates depend on the target
  /// alone, ik::IkSolver::candidatesDependOnTargetOnly; same result, less work).
  bool share_candidates = true;
  /// Record, per computed tray, what the checker's answers depended on (validity::QueryRecord:
  /// the primitives hit, the volume examined by the free answers) in RegionSet::records, when the
  /// checker can (ConfigurationChecker::canRecord). For caches of regions (pipeline/region_cache.h).
  bool record_queries = false;
  std::vector<int> trays;  ///< indices of the trays to compute; empty: all trays
  /// Called from the calling thread now and then with the fraction of grid rows done.
  std::function<void(double fraction)> progress;

  std::string validate() const;
};

/// Where region growing searches with RegionProblem::border_ik (after continuation has reached
/// its fixpoint):
/// - kTrayRegions: the cells next to each tray's region (the AND of its target objects). At such a
///   cell every target object lacking it is searched, in object order, until one fails; an object
///   found graspable keeps the cell whether or not the tray gains it. A cell that all targets reach
///   joins the tray's region, continuation runs from it, and the new ring is searched, until the
///   tray's region no longer grows. It makes the tray regions' borders complete at a fraction of the
///   work of kObjectRegions (a failing cell usually costs one object's search, not one per object);
///   an object's region can still lack a cell where another object of its tray cannot reach.
/// - kObjectRegions: the cells next to each object's region, every object: the object regions'
///   borders complete too (what regions of object subsets, e.g. the update schemes' remaining
///   objects, rely on), at about one search per object per border cell.
enum class BorderScope { kTrayRegions, kObjectRegions };
const char* toString(BorderScope scope);
/// "trays" or "objects" as BorderScope; throws InputError otherwise (naming the choices).
BorderScope parseBorderScope(const std::string& name);

/// Everything the region computation reads. The solver and the checker are shared (immutable,
/// thread-safe); the problem keeps them alive.
struct RegionProblem {
  /// Every tray of the workspace; RegionOptions::trays and the results index into this list.
  std::vector<TrayTask> trays;
  std::shared_ptr<const ik::IkSolver> ik;
  /// Optional, used by region growing: a cell next to an object's region that continuation does
  /// not reach is searched once with every candidate of this solver (e.g. the analytic IK at a
  /// finer free-joint step), so that a collision-free window narrower than `ik`'s sampling is not
  /// lost at the region's border. Null: continuation only.
  std::shared_ptr<const ik::IkSolver> border_ik;
  /// Which cells border_ik searches (see BorderScope).
  BorderScope border_scope = BorderScope::kTrayRegions;
  std::shared_ptr<const ConfigurationChecker> checker;
  /// Height of base_link above the Map floor [m] (scene::RobotSettings::base_height).
  double base_height = 0.0;
  /// The robot's tool frame (the IK's tip) in the grasp frame (grasp::Gripper::X_GraspTip): the IK
  /// is asked for X_MapObject * X_ObjectGrasp * X_GraspTip. Identity when the tool frame is the
  /// grasp convention's (x approach, y closing axis), as Fetch's gripper_link is.
  Eigen::Isometry3d X_GraspTip = Eigen::Isometry3d::Identity();

  /// Empty when complete and consistent (solver and checker set, every tray valid).
  std::string validate() const;
};

/// X_MapBase of a base at (x, y) [m] with yaw [rad]: planarPose lifted to problem.base_height.
Eigen::Isometry3d basePose(const RegionProblem& problem, double x, double y, double yaw);

/// The BaseGrid covering the sampling areas of options.trays (all trays when empty).
BaseGrid makeBaseGrid(const std::vector<TrayTask>& trays, const RegionOptions& options);

/// The configuration that made an object graspable.
struct GraspWitness {
  int grasp = -1;  ///< index into the object's GraspSet
  Eigen::VectorXd q;
  std::uint32_t config_id = ik::kNoConfigId;
  /// The exact tool-frame target in base_link: X_BaseObject * X_ObjectGrasp * X_GraspTip (the
  /// grasp itself when RegionProblem::X_GraspTip is the identity).
  Eigen::Isometry3d X_BaseGrasp = Eigen::Isometry3d::Identity();
};

struct ObjectRegion {
  int tray = -1;           ///< index into RegionProblem::trays
  int object = -1;         ///< index into TrayTask::objects
  int global_object = -1;  ///< ObjectTask::global_index
  int grasp_count = 0;     ///< grasps tested (the size of the object's GraspSet)
  std::string tray_id, object_id;
  RegionMask mask;  ///< cells from which the object is graspable
  /// With RegionOptions::keep_witnesses: (cell, witness) for every cell of the mask, by cell.
  std::vector<std::pair<int, GraspWitness>> witnesses;
};

struct TrayRegion {
  int tray = -1;
  std::string tray_id;
  double yaw = 0.0;                 ///< base yaw at this tray (Map) [rad]
  std::vector<int> target_objects;  ///< indices into TrayTask::objects
  RegionMask domain;                ///< cells sampled for this tray
  RegionMask mask;                  ///< AND of the target objects' masks
};

enum class RegionStatus {
  kOk,                 ///< every target object has a non-empty region, every tray region non-empty
  kUnreachableObject,  ///< some object cannot be grasped from any cell (message names it)
  kEmptyTrayRegion,    ///< every object is reachable but no cell reaches all targets of some tray
};
const char* toString(RegionStatus status);

struct RegionCounts {
  std::uint64_t cells = 0;            ///< (tray, cell) pairs sampled
  std::uint64_t base_collisions = 0;  ///< (tray, cell) pairs where the fixed links collide
  std::uint64_t grasp_tests = 0;      ///< (cell, object, grasp) triples tested
  std::uint64_t voxel_skips = 0;      ///< of which rejected by mayHaveCandidates
  /// (cell, object, grasp) tests rejected because the links rigid with the tip collide at the
  /// grasp (ConfigurationChecker::isTipCollisionFree), before any IK candidate is checked; only
  /// with a solver whose candidates reach the target (ik::IkSolver::candidatesReachTarget)
  std::uint64_t tip_collisions = 0;
  /// With RegionOptions::share_candidates: distinct base-frame grasp poses whose self-collision-free
  /// IK candidates were computed (each shared by every cell, object and tray asking for it)
  std::uint64_t shared_targets = 0;
  std::uint64_t candidates = 0;       ///< candidate configurations collision-checked
  std::uint64_t graspable = 0;        ///< (cell, object) pairs found graspable
  std::uint64_t grown = 0;            ///< of which added by region growing (see above)
  /// Growing with RegionProblem::border_ik: (cell, object) pairs searched with it, and of those
  /// found graspable (included in `grown`)
  std::uint64_t border_searches = 0, border_found = 0;
};

struct RegionSet {
  BaseGrid grid;
  std::vector<TrayRegion> trays;      ///< one per computed tray, in options.trays order
  std::vector<ObjectRegion> objects;  ///< every object of every computed tray, tray by tray
  RegionStatus status = RegionStatus::kOk;
  std::string message;  ///< empty when kOk; names the object and tray (or the tray) otherwise
  RegionCounts counts;
  /// With RegionOptions::record_queries (and a checker that can record): one per computed tray, in
  /// `trays` order; empty otherwise.
  std::vector<validity::QueryRecord> records;
  double seconds = 0.0;  ///< wall time
  int threads = 0;       ///< threads used

  const TrayRegion* tray(const std::string& tray_id) const;  ///< nullptr when absent
  const ObjectRegion* object(const std::string& tray_id, const std::string& object_id) const;
  /// By indices (ObjectRegion::tray, ObjectRegion::object); nullptr when absent.
  const ObjectRegion* object(int tray, int object) const;
  /// Area of a mask on this grid [m^2].
  double area(const RegionMask& mask) const { return mask.count() * grid.step * grid.step; }
};

/// Computes every object's and tray's region. Throws InputError when the problem or options are
/// invalid; "no region" is reported in the status, never thrown.
RegionSet computeRegions(const RegionProblem& problem, const RegionOptions& options);

/// Recomputes every tray's mask (its domain AND its target objects' masks) and the set's status and
/// message from the trays' target_objects, as computeRegions does last. Call after changing the
/// targets of a TrayRegion (e.g. leaving out grasp groups of a random bin that nothing reaches).
/// Throws InputError when a target object has no ObjectRegion.
void updateTrayRegions(RegionSet& regions);

/// Off-grid test at an arbitrary base pose (e.g. a Monte Carlo arrival): whether object `object` of
/// tray `tray` is graspable from X_MapBase (the same test as one cell of computeRegions, including
/// the fixed links' collision). `scratch` from problem.checker->makeScratch(), one per thread.
/// `seed` (optional, e.g. the witness of the nearest grid cell) is tried first by continuation
/// (IkSolver::solveNear), as the grid does from the neighbouring cell. When problem.ik finds no
/// collision-free solution and problem.border_ik is set, that solver's search is tried too, as the
/// border search tries it at the cells next to a region: the test accepts what the regions accept.
bool objectGraspableAt(const RegionProblem& problem, const Eigen::Isometry3d& X_MapBase, int tray,
                       int object, CheckerScratch& scratch, GraspWitness* witness = nullptr,
                       const GraspWitness* seed = nullptr);

/// The witness of `region` (computed with keep_witnesses) at the cell nearest to the Map point p
/// among its cells within max_distance [m]; nullptr when there is none.
const GraspWitness* nearestWitness(const RegionSet& regions, const ObjectRegion& region,
                                   const Eigen::Vector2d& p, double max_distance);

}  // namespace baseplan::region
