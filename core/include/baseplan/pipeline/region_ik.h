#pragma once
// The IK of the region test, composed from the ik module's solvers and decorators for one robot and
// database. The returned solver owns everything it composes.
//
//   query                DbIkQuery: the configurations of the grasp's voxel (the paper's IK query)
//   query_neighbourhood  DbIkQuery over the voxel and its 3^6 - 1 neighbours
//   query_filtered       the neighbourhood, keeping configurations within one voxel size
//                        (FilteredIk)
//   query_refined        the voxel's configurations refined onto the grasp (RefinedIk, DLS to
//                        0.5 mm / 5 mrad), with the 26 + 6 near neighbours as fallback seeds
//   kdl                  KDL LMA with restarts, only where the neighbourhood is non-empty
//                        (PrefilteredIk)
//   analytic             the closed-form IK (ik/analytic_ik.h) over the free joint sampled every
//                        RegionIkOptions::free_joint_step: every branch, exact within reach and
//                        within the grasp tolerance at the reach limit, no database; every
//                        tool's default
//                        (the database is not asked; the sampling radius is the chain's reach
//                        bound, AnalyticIk::maxHorizontalReach)

#include <memory>
#include <string>
#include <vector>

#include "baseplan/ik/analytic_ik.h"
#include "baseplan/ik/ik_solver.h"
#include "baseplan/pipeline/planning_resources.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/robot/robot_model.h"

namespace baseplan::pipeline {

enum class RegionIk { kQuery, kQueryNeighbourhood, kQueryFiltered, kQueryRefined, kKdl, kAnalytic };
const char* toString(RegionIk ik);
/// Parses one of regionIkNames(). Throws InputError otherwise (naming the choices).
RegionIk parseRegionIk(const std::string& name);
/// Every RegionIk's name, in enum order (for command-line choices).
std::vector<std::string> regionIkNames();

struct RegionIkOptions {
  RegionIk method = RegionIk::kQuery;  ///< the tools pass analytic (their default)
  int kdl_attempts = 10;  ///< kdl: LMA solves per grasp at most (>= 1)
  /// analytic: spacing of the free joint's samples [rad] (> 0). The trade-off, measured with
  /// bench_region_check complete on paper_row9 (500 cells just outside each of the 9 regions):
  /// 0.05 misses 18 of 4500 cells (collision-free windows narrower than the step), 0.02 misses 5,
  /// 0.01 none; demo_regular's regions take 1.0 s at 0.05 and 5.7 s at 0.01.
  double free_joint_step = 0.05;
  /// analytic: the free-joint step of the border search (RegionProblem::border_ik: the cells next
  /// to a region that continuation does not reach are searched once at this step) [rad]; 0: none.
  /// Without it bench_region_check complete finds 18 and 7 tray-level misses on paper_row9 and
  /// paper_exp1 (of 4500 and 2000 cells just outside the tray regions); at 0.01 none there, but
  /// factory40 keeps 22 of its 6344 cells next to a tray region and warehouse_aisle24 4 of 12000
  /// (collision-free windows 0.006-0.027 rad wide); at 0.002 none on the four layouts, for 18 %
  /// more region time on paper_row9 (0.80 s against 0.68 s) and 27 % on demo_regular's
  /// plan_session (2.43 s against 1.91 s). Its cost depends on border_scope: on the tray regions'
  /// rings (the default) a failing cell costs one object's search; on every object region's ring
  /// it cost about 3x the region time on demo_regular's perceived trays, whose base-frame grasp
  /// poses are not shared between cells.
  double border_free_joint_step = 0.002;
  /// Which cells the border search looks at (region::BorderScope): the rings of the tray regions
  /// (the default) or of every object's region.
  region::BorderScope border_scope = region::BorderScope::kTrayRegions;
  /// analytic: the grasp tolerance at the reach limit (ik::AnalyticIkOptions): a grasp whose wrist
  /// point lies just beyond the elbow's reach is moved into it by at most this translation [m] and
  /// turn [rad]. The defaults are those within which query_refined accepts a grasp; with them
  /// paper_row9's analytic tray masks contain every query_refined cell (at 0 and 0, 17 of its
  /// cells are missing: bench_region_check compare). 0 and 0: exact grasps only.
  double reach_position_tolerance = ik::AnalyticIkOptions{}.reach_position_tolerance;
  double reach_orientation_tolerance = ik::AnalyticIkOptions{}.reach_orientation_tolerance;

  std::string validate() const;
};

/// The IK a tool uses for a requested method on a robot, and the line it prints (stderr) saying so.
/// The analytic IK needs the arm's structure (ik/analytic_ik.h, ik::detectAnalyticStructure);
/// when the chain lacks it, `method` falls back to query_refined (the database's configurations
/// refined onto each grasp, exact for any 6- or 7-joint chain) and `line` says why, e.g.
///   "IK: query_refined (the analytic IK does not apply to this arm: the axes of a4 and a5 do not
///    meet (...); falling back to the reachability database)".
struct RegionIkChoice {
  RegionIk method = RegionIk::kQueryRefined;  ///< the method to use
  bool fell_back = false;                     ///< analytic was asked for and does not apply
  std::string line;                           ///< "IK: <method> (<what it is, or why>)"
};
RegionIkChoice chooseRegionIk(const robot::RobotModel& model, RegionIk requested);

/// Whether `ik` asks the reachability database (all but analytic).
bool regionIkNeedsDatabase(RegionIk ik);
/// DatabaseOptions::needed of a tool: the IK asks a database, or the user named one
/// (databaseNamed: it is then loaded and checked anyway).
bool databaseNeeded(RegionIk ik, const DatabaseOptions& options);

/// The border search's IK (RegionProblem::border_ik): the analytic IK at border_free_joint_step;
/// null for the other methods or when border_free_joint_step is 0.
std::shared_ptr<const ik::IkSolver> makeRegionBorderIk(const PlanningResources& resources,
                                                       const RegionIkOptions& options = {});

/// The region test's IK for the resources' robot and database. Throws InputError when the
/// resources lack a model, lack a database the method needs, or the options are invalid.
std::shared_ptr<const ik::IkSolver> makeRegionIk(const PlanningResources& resources,
                                                 const RegionIkOptions& options = {});

}  // namespace baseplan::pipeline
