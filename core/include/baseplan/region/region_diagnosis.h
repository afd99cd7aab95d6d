#pragma once
// Why a region is empty, for the message a user reads (RegionSet::message).
//
// An object with no base region (RegionStatus::kUnreachableObject): the region test
// (region_builder.h) taken apart at a sample of the tray's sampling area, so that a user can tell
// "out of reach" from "the gripper hits the tray's wall" from "the arm hits the shelf above", and
// which link meets what. At each sampled cell, for each of the object's grasps, the test stops at
// the first of:
//   1. the links rigid with the tip collide at the grasp (one test per grasp: it does not depend
//      on the cell or the arm; ConfigurationChecker::isTipCollisionFree). Only with a solver whose
//      candidates reach the grasp (ik::IkSolver::candidatesReachTarget), as in the region test;
//      otherwise those links are checked with each candidate in 4;
//   2. the fixed links (base, torso, head) collide at the cell (isBaseCollisionFree);
//   3. the IK gives no candidate for the grasp seen from the cell (IkSolver::forEachCandidate);
//   4. every candidate is in self collision or meets the scene (isSelfCollisionFree, then
//      isArmCollisionFree), each rejection counted with what it touched
//      (ConfigurationChecker::lastCollision).
// A candidate that passes every test is counted too: the region builder should have found it
// (a nonzero count means the region missed a cell; the continuation and border searches see only
// some of the candidates at a cell, this looks at all of them).
//
// Made only when something is unreachable, after the regions are known, so that regions computed
// and regions read from a cache get the same explanation. It visits every candidate of every
// sampled cell on one thread: about 2 s on paper_exp1 with a board 0.25 m above tray1's parts (the
// analytic IK, 8,000 configurations collision-checked), well under 0.1 s when the gripper or the
// reach already decides.
//
// A tray whose objects are each reachable but not all from one position
// (RegionStatus::kEmptyTrayRegion): from the object masks alone, how many targets one position
// reaches at most (and which), and two targets whose regions share no cell, with the distance
// between them — the tray needs two stops, or its parts closer together.
//
// Frames: Map. Units: m.

#include <cstdint>
#include <string>
#include <vector>

#include "baseplan/region/region_builder.h"

namespace baseplan::region {

struct UnreachableObjectOptions {
  /// At most this many cells of the tray's sampling area are tested, evenly spread (every k-th cell
  /// in grid order); all of them when it has fewer. > 0.
  int max_cells = 240;
  std::string validate() const;
};

/// One kind of rejection and how often it happened.
struct RejectionCount {
  validity::CollisionContact contact;  ///< names empty when the checker cannot tell
  std::uint64_t count = 0;
};

struct UnreachableObjectDiagnosis {
  std::string tray_id, object_id;
  int grasps = 0;              ///< the object's grasps
  int grasps_tip_blocked = 0;  ///< of which the links rigid with the tip collide at the grasp
  std::vector<RejectionCount> tip_contacts;   ///< what those grasps' tip links touch, most first
  int cells = 0;                              ///< cells of the sampling area tested
  int cells_base_blocked = 0;                 ///< of which the fixed links collide
  std::vector<RejectionCount> base_contacts;  ///< what the fixed links touch, most first
  /// (cell, grasp) pairs tested with the IK: cells whose fixed links are free times the grasps
  /// whose tip links are free.
  std::uint64_t pairs = 0;
  std::uint64_t pairs_without_ik = 0;  ///< of which the IK gives no candidate
  int cells_with_ik = 0;               ///< free cells where some grasp has a candidate
  std::uint64_t candidates = 0;        ///< candidates of the other pairs, every one checked
  std::uint64_t self_collisions = 0;   ///< of which in self collision
  std::uint64_t free_candidates = 0;   ///< of which accepted (see the header comment)
  /// What the candidates free of self collision touched (scene) and the self-collision pairs,
  /// most first.
  std::vector<RejectionCount> arm_contacts;
  /// The grasps' tool-frame heights above the floor [m] (Map z), lowest and highest, and
  /// base_link's.
  double grasp_z_min = 0.0, grasp_z_max = 0.0, base_height = 0.0;

  /// One paragraph for a user: which test stopped the grasps, and the three most frequent contacts.
  std::string explanation() const;
};

/// Diagnoses object `object` (index into TrayTask::objects) of tray `tray` (index into
/// problem.trays) over the domain of that tray in `regions` (computed for `problem`). Throws
/// InputError when the indices are out of range, the tray was not computed or the options are
/// invalid.
UnreachableObjectDiagnosis diagnoseUnreachableObject(const RegionProblem& problem,
                                                     const RegionSet& regions, int tray, int object,
                                                     const UnreachableObjectOptions& options = {});

/// The object updateTrayRegions names when regions.status is kUnreachableObject: the first target
/// object, tray by tray, whose region is empty. nullptr when there is none.
const ObjectRegion* firstUnreachableObject(const RegionSet& regions);

struct EmptyTrayRegionDiagnosis {
  std::string tray_id;
  int targets = 0;     ///< the tray's target objects
  int most_from_one = 0;  ///< the most targets whose regions share one cell of the tray's domain
  Eigen::Vector2d best_cell = Eigen::Vector2d::Zero();  ///< such a cell's centre, lowest index [m]
  std::vector<std::string> best_objects;  ///< the targets reached from best_cell, tray order
  /// Two targets whose regions share no cell, the pair farthest apart (by the distance between
  /// their closest cells); empty when every two targets share one.
  std::string apart_a, apart_b;
  double apart_distance = 0.0;  ///< centre distance of their closest cells [m]

  std::string explanation() const;
};

/// Diagnoses tray `tray` (an index into the problem's trays, as TrayRegion::tray) of `regions`
/// from its target objects' masks. Throws InputError when that tray was not computed or a target
/// has no ObjectRegion.
EmptyTrayRegionDiagnosis diagnoseEmptyTrayRegion(const RegionSet& regions, int tray);

/// Appends to regions.message ("…; why: …") the diagnosis of what regions.status names: the
/// object of firstUnreachableObject (kUnreachableObject), or the first tray with an empty region
/// (kEmptyTrayRegion). Does nothing when the status is kOk.
void explainEmptyRegions(const RegionProblem& problem, RegionSet& regions,
                         const UnreachableObjectOptions& options = {});

}  // namespace baseplan::region
