#include "baseplan/region/region_builder.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/grasp/cuboid_grasps.h"
#include "baseplan/region/region_diagnosis.h"
#include "candidate_cache.h"
#include "object_grasps.h"

namespace baseplan::region {
namespace {

using detail::mapGrasps;
using detail::ObjectGrasps;

// Horizontal positions (Map) of every grasp of the tray's objects.
std::vector<Eigen::Vector2d> graspPoints(const TrayTask& t) {
  std::vector<Eigen::Vector2d> points;
  for (const ObjectTask& o : t.objects)
    for (const grasp::Grasp& g : o.grasps.grasps)
      points.push_back((t.X_MapTray * o.X_TrayObject * g.X_ObjectGrasp).translation().head<2>());
  if (points.empty()) points.push_back(t.X_MapTray.translation().head<2>());
  return points;
}

std::vector<int> trayList(const std::vector<TrayTask>& trays, const RegionOptions& o) {
  if (!o.trays.empty()) return o.trays;
  std::vector<int> all(trays.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return all;
}

struct LocalCounts {
  RegionCounts c;
  void add(const LocalCounts& o) {
    c.cells += o.c.cells;
    c.base_collisions += o.c.base_collisions;
    c.grasp_tests += o.c.grasp_tests;
    c.voxel_skips += o.c.voxel_skips;
    c.candidates += o.c.candidates;
    c.graspable += o.c.graspable;
    c.tip_collisions += o.c.tip_collisions;
    c.border_searches += o.c.border_searches;
    c.border_found += o.c.border_found;
  }
};

// The solution accepted for an object at the previous cell of a grid row: the seed of the
// continuation (IkSolver::solveNear) at the next cell.
struct ContinuationHint {
  int grasp = -1;  // -1: none yet
  Eigen::VectorXd q;
};

// Any grasp of the object passes the solver's cheap necessary condition at this base pose.
bool anyGraspMayHaveCandidates(const RegionProblem& p, const Eigen::Isometry3d& X_BaseMap,
                               const ObjectGrasps& grasps) {
  for (size_t g = 0; g < grasps.X_Map.size(); ++g)
    if (p.ik->mayHaveCandidates(X_BaseMap * grasps.X_Map[g])) return true;
  return false;
}

// Continuation: grasp `grasp` (X_BaseGrasp in the base frame) solved near `seed`
// (IkSolver::solveNear) and collision-checked; on success `witness` holds the solution.
bool graspableByContinuation(const RegionProblem& p, const Eigen::Isometry3d& X_MapBase,
                             const Eigen::Isometry3d& X_BaseGrasp, int grasp,
                             const Eigen::VectorXd& seed, const grasp::GraspSet& set,
                             const ObjectGrasps& grasps, int global_object,
                             CheckerScratch& scratch, LocalCounts& counts,
                             GraspWitness& witness) {
  GraspContext context;
  context.target_object = global_object;
  context.opening_width = set.grasps[grasp].opening_width;
  if (!grasps.tip_free[grasp]) {
    ++counts.c.tip_collisions;
    return false;
  }
  context.tip_checked = grasps.tip_apart;
  Eigen::VectorXd q;
  if (!p.ik->solveNear(X_BaseGrasp, seed, q)) return false;
  ++counts.c.candidates;
  if (!p.checker->isArmCollisionFree(X_MapBase, q, ik::kNoConfigId, context, scratch)) return false;
  witness.grasp = grasp;
  witness.q = std::move(q);
  witness.config_id = ik::kNoConfigId;
  witness.X_BaseGrasp = X_BaseGrasp;
  return true;
}

// The arm part of the test (the fixed links are checked by the caller). With a hint, the hint's
// grasp is first solved near the hint's configuration; on success the hint is updated.
bool graspableByArm(const RegionProblem& p, const Eigen::Isometry3d& X_MapBase,
                    const ObjectGrasps& grasps, const grasp::GraspSet& set,
                    int global_object, CheckerScratch& scratch, LocalCounts& counts,
                    GraspWitness* witness, ContinuationHint* hint = nullptr,
                    detail::CandidateCache* cache = nullptr) {
  const Eigen::Isometry3d X_BaseMap = X_MapBase.inverse();
  const std::vector<Eigen::Isometry3d>& X_MapGrasps = grasps.X_Map;
  if (hint != nullptr && hint->grasp >= 0) {
    GraspWitness found;
    if (graspableByContinuation(p, X_MapBase, X_BaseMap * X_MapGrasps[hint->grasp], hint->grasp,
                                hint->q, set, grasps, global_object, scratch, counts, found)) {
      hint->q = found.q;
      if (witness) *witness = std::move(found);
      return true;
    }
  }
  for (size_t g = 0; g < X_MapGrasps.size(); ++g) {
    const Eigen::Isometry3d X_BaseGrasp = X_BaseMap * X_MapGrasps[g];
    ++counts.c.grasp_tests;
    if (!p.ik->mayHaveCandidates(X_BaseGrasp)) {
      ++counts.c.voxel_skips;
      continue;
    }
    GraspContext context;
    context.target_object = global_object;
    context.opening_width = set.grasps[g].opening_width;
    // With candidates on the target, the gripper sits at the grasp whatever the configuration and
    // the cell: one test per grasp (object_grasps.h).
    if (!grasps.tip_free[g]) {
      ++counts.c.tip_collisions;
      continue;
    }
    context.tip_checked = grasps.tip_apart;
    const auto accept = [&](const Eigen::VectorXd& q, std::uint32_t id,
                            const Eigen::Isometry3d& X_target) {
      ++counts.c.candidates;
      if (!p.checker->isArmCollisionFree(X_MapBase, q, id, context, scratch)) return false;
      if (witness) {
        witness->grasp = static_cast<int>(g);
        witness->q = q;
        witness->config_id = id;
        witness->X_BaseGrasp = X_target;
      }
      if (hint != nullptr) {
        hint->grasp = static_cast<int>(g);
        hint->q = q;
      }
      return true;
    };
    bool found = false;
    if (cache != nullptr) {
      // Self collision shared by every caller of this base-frame pose (candidate_cache.h), when
      // the checker tests it apart from the scene.
      context.self_checked = p.checker->separatesSelfCollision();
      const Eigen::Isometry3d X_target = detail::CandidateCache::canonical(X_BaseGrasp);
      found = cache->forEachSelfFree(X_BaseGrasp, scratch, [&](const Eigen::VectorXd& q) {
        return accept(q, ik::kNoConfigId, X_target);
      });
    } else {
      found = p.ik->forEachCandidate(X_BaseGrasp, [&](const Eigen::VectorXd& q, std::uint32_t id) {
        return accept(q, id, X_BaseGrasp);
      });
    }
    if (found) return true;
  }
  return false;
}

// Grows one object's region by continuation from its witnesses (see computeRegions): rounds over
// the cells of the domain next to the last round's new cells (first: the whole region), each tried
// from those neighbours' witnesses in a fixed order (-x, +x, -y, +y); accepted cells join the
// region with their witness after the round. Returns the
// cells added. Uses the same prefilter and fixed-link check as the grid.
// `border`: the problem with RegionProblem::border_ik as its solver (null: continuation only);
// `border_cache`: that solver's shared candidates (may be null).
// `start`: the cells whose witnesses continuation starts from (null: every witness).
std::uint64_t growRegion(const RegionProblem& p, const RegionProblem* border,
                         detail::CandidateCache* border_cache, const BaseGrid& grid,
                         const RegionMask& domain, double yaw, const ObjectGrasps& grasps,
                         ObjectRegion& orr, CheckerScratch& scratch, LocalCounts& counts,
                         const std::vector<int>* start = nullptr) {
  const grasp::GraspSet& set = p.trays[orr.tray].objects[orr.object].grasps;
  std::vector<int> witness_of(grid.size(), -1);  // index into orr.witnesses
  for (size_t i = 0; i < orr.witnesses.size(); ++i) witness_of[orr.witnesses[i].first] = i;
  // Cells outside the region: not looked at yet, open (may join), or never graspable (prefilter
  // or fixed links; decided once).
  enum : char { kUnseen, kOpen, kNever };
  std::vector<char> state(grid.size(), kUnseen);
  std::vector<char> border_searched(border != nullptr ? grid.size() : 0, 0);
  // Whether cell c (base at X_MapBase, X_BaseMap its inverse) may join at all: decided once per
  // cell.
  const auto open = [&](int c, const Eigen::Isometry3d& X_MapBase,
                        const Eigen::Isometry3d& X_BaseMap) {
    if (state[c] == kUnseen)
      state[c] = anyGraspMayHaveCandidates(p, X_BaseMap, grasps) &&
                         p.checker->isBaseCollisionFree(X_MapBase, scratch)
                     ? kOpen
                     : kNever;
    return state[c] == kOpen;
  };
  std::uint64_t added = 0;
  std::vector<int> frontier;
  if (start != nullptr)
    frontier = *start;
  else
    for (const auto& entry : orr.witnesses) frontier.push_back(entry.first);
  // Joins a round's accepted cells (after the round, so that its outcome does not depend on its
  // order); they are the next frontier.
  const auto join = [&](std::vector<int>& accepted) {
    for (size_t i = 0; i < accepted.size(); ++i) {
      const int c = accepted[i];
      orr.mask.set(c);
      witness_of[c] = static_cast<int>(orr.witnesses.size() - accepted.size() + i);
    }
    added += accepted.size();
    frontier = std::move(accepted);
  };
  // Continuation to a fixpoint first (exactly the growing without a border solver, so the border
  // search can only add), then one border pass over the cells next to the region not searched
  // yet, then continuation from what it added, and so on.
  for (;;) {
    while (!frontier.empty()) {
      // Candidates: outside cells of the domain next to the frontier, in cell order.
      std::vector<int> candidates;
      for (int c : frontier)
        for (int d = 0; d < 4; ++d)
          if (const int n = neighbourCell(grid, c, d);
              n >= 0 && domain.test(n) && !orr.mask.test(n))
            candidates.push_back(n);
      std::sort(candidates.begin(), candidates.end());
      candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
      // Only the frontier's witnesses are new to a candidate: the older ones were tried before.
      std::vector<char> in_frontier(grid.size(), 0);
      for (int c : frontier) in_frontier[c] = 1;
      std::vector<int> accepted;
      for (int c : candidates) {
        const Eigen::Vector2d centre = grid.cellCentre(c);
        const Eigen::Isometry3d X_MapBase = basePose(p, centre.x(), centre.y(), yaw);
        const Eigen::Isometry3d X_BaseMap = X_MapBase.inverse();
        if (!open(c, X_MapBase, X_BaseMap)) continue;
        for (int d = 0; d < 4; ++d) {
          const int n = neighbourCell(grid, c, d);
          if (n < 0 || witness_of[n] < 0 || !in_frontier[n]) continue;
          const GraspWitness& from = orr.witnesses[witness_of[n]].second;
          GraspWitness w;
          if (!graspableByContinuation(p, X_MapBase, X_BaseMap * grasps.X_Map[from.grasp],
                                       from.grasp, from.q, set, grasps, orr.global_object, scratch,
                                       counts, w))
            continue;
          accepted.push_back(c);
          orr.witnesses.push_back({c, std::move(w)});
          break;
        }
      }
      join(accepted);
    }
    if (border == nullptr) break;
    // Border pass: every domain cell next to the region, not searched before, in cell order; the
    // border solver's full search (its answer does not depend on the neighbours).
    std::vector<int> accepted;
    for (int c = 0; c < grid.size(); ++c) {
      if (orr.mask.test(c) || !domain.test(c) || border_searched[c] || state[c] == kNever) continue;
      if (!nextToMask(grid, orr.mask, c)) continue;
      const Eigen::Vector2d centre = grid.cellCentre(c);
      const Eigen::Isometry3d X_MapBase = basePose(p, centre.x(), centre.y(), yaw);
      if (!open(c, X_MapBase, X_MapBase.inverse())) continue;
      border_searched[c] = 1;
      ++counts.c.border_searches;
      GraspWitness w;
      if (graspableByArm(*border, X_MapBase, grasps, set, orr.global_object, scratch, counts, &w,
                         nullptr, border_cache)) {
        ++counts.c.border_found;
        accepted.push_back(c);
        orr.witnesses.push_back({c, std::move(w)});
      }
    }
    if (accepted.empty()) break;
    join(accepted);
  }
  std::sort(orr.witnesses.begin(), orr.witnesses.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  return added;
}

// The border search of BorderScope::kTrayRegions for one tray (region_builder.h): rounds over the
// cells next to the tray's region (the AND of `tray.target_objects`' masks within its domain), in
// cell order. At each, the target objects lacking it are searched with the border solver in object
// order until one fails (a failure is kept: the search does not depend on the neighbours); an
// object found graspable keeps the cell with its witness. Continuation then runs from every cell a
// round added, and the next round searches the new ring, until the tray's region stops growing.
// `objects[k]`: the region of the tray's object k; `grasps[k]`: its grasps. Returns the (object,
// cell) pairs added.
std::uint64_t growTrayBorder(const RegionProblem& p, const RegionProblem& border,
                             detail::CandidateCache* border_cache, const BaseGrid& grid,
                             const TrayRegion& tray, const std::vector<const ObjectGrasps*>& grasps,
                             const std::vector<ObjectRegion*>& objects, CheckerScratch& scratch,
                             LocalCounts& counts) {
  const RegionMask& domain = tray.domain;
  const auto trayMask = [&]() {
    RegionMask m = domain;
    for (int o : tray.target_objects) m &= objects[o]->mask;
    return m;
  };
  std::vector<std::vector<char>> failed(objects.size());  // per object, per cell
  enum : char { kUnknown, kFree, kColliding };
  std::vector<char> base(grid.size(), kUnknown);  // the fixed links at the cell
  std::uint64_t added = 0;
  RegionMask current = trayMask();
  while (!current.empty()) {
    std::vector<std::vector<int>> found(objects.size());
    for (int c = 0; c < grid.size(); ++c) {
      if (current.test(c) || !domain.test(c) || !nextToMask(grid, current, c)) continue;
      bool blocked = false;
      for (int o : tray.target_objects)
        blocked = blocked || (!objects[o]->mask.test(c) && !failed[o].empty() && failed[o][c]);
      if (blocked) continue;
      const Eigen::Vector2d centre = grid.cellCentre(c);
      const Eigen::Isometry3d X_MapBase = basePose(p, centre.x(), centre.y(), tray.yaw);
      if (base[c] == kUnknown)
        base[c] = p.checker->isBaseCollisionFree(X_MapBase, scratch) ? kFree : kColliding;
      if (base[c] == kColliding) continue;
      const Eigen::Isometry3d X_BaseMap = X_MapBase.inverse();
      for (int o : tray.target_objects) {
        ObjectRegion& orr = *objects[o];
        if (orr.mask.test(c)) continue;
        if (failed[o].empty()) failed[o].assign(grid.size(), 0);
        failed[o][c] = 1;
        if (!anyGraspMayHaveCandidates(p, X_BaseMap, *grasps[o])) break;
        ++counts.c.border_searches;
        GraspWitness w;
        if (!graspableByArm(border, X_MapBase, *grasps[o], p.trays[orr.tray].objects[o].grasps,
                            orr.global_object, scratch, counts, &w, nullptr, border_cache))
          break;
        failed[o][c] = 0;
        ++counts.c.border_found;
        orr.mask.set(c);
        orr.witnesses.push_back({c, std::move(w)});
        found[o].push_back(c);
      }
    }
    bool any = false;
    for (size_t o = 0; o < objects.size(); ++o) {
      if (found[o].empty()) continue;
      any = true;
      added += found[o].size();
      added += growRegion(p, nullptr, nullptr, grid, domain, tray.yaw, *grasps[o], *objects[o],
                          scratch, counts, &found[o]);
    }
    if (!any) break;
    RegionMask next = trayMask();
    if (next == current) break;
    current = std::move(next);
  }
  // Witnesses stay sorted by cell: every object that gained one was grown (and sorted) after.
  return added;
}

}  // namespace

std::string RegionOptions::validate() const {
  if (!(grid_step > 0) || !std::isfinite(grid_step)) return "grid_step: expected > 0";
  if (!(reach_radius > 0) || !std::isfinite(reach_radius))
    return "reach_radius: expected > 0 (ReachabilityDb::maxHorizontalReach())";
  if (threads < 0) return "threads: expected >= 0";
  return {};
}

std::string TrayTask::validate() const {
  if (!X_MapTray.matrix().allFinite()) return "X_MapTray: expected a finite pose";
  if (!std::isfinite(base_yaw)) return "base_yaw: expected a finite angle";
  if (!(footprint.x() > 0) || !(footprint.y() > 0) || !footprint.allFinite())
    return "footprint: expected positive length and width";
  std::vector<char> seen(objects.size(), 0);
  for (int o : target_objects) {
    if (o < 0 || o >= static_cast<int>(objects.size()))
      return "target_objects: expected indices into objects (" + std::to_string(objects.size()) +
             "), got " + std::to_string(o);
    if (seen[o]) return "target_objects: expected unique indices, got " + std::to_string(o) + " twice";
    seen[o] = 1;
  }
  for (const ObjectTask& o : objects)
    if (!o.X_TrayObject.matrix().allFinite())
      return "objects[" + o.id + "].X_TrayObject: expected a finite pose";
  return {};
}

std::string RegionProblem::validate() const {
  if (!ik) return "ik: expected an IK solver";
  if (!checker) return "checker: expected a configuration checker";
  if (!std::isfinite(base_height)) return "base_height: expected a finite height [m]";
  for (const TrayTask& t : trays)
    if (const std::string why = t.validate(); !why.empty())
      return "trays[" + t.id + "]." + why;
  return {};
}

const char* toString(BorderScope scope) {
  switch (scope) {
    case BorderScope::kTrayRegions:
      return "trays";
    case BorderScope::kObjectRegions:
      return "objects";
  }
  return "?";
}

BorderScope parseBorderScope(const std::string& name) {
  for (BorderScope s : {BorderScope::kTrayRegions, BorderScope::kObjectRegions})
    if (name == toString(s)) return s;
  throw InputError::field("parseBorderScope", "border_scope", "trays or objects", name);
}

const char* toString(RegionStatus status) {
  switch (status) {
    case RegionStatus::kOk:
      return "ok";
    case RegionStatus::kUnreachableObject:
      return "unreachable_object";
    case RegionStatus::kEmptyTrayRegion:
      return "empty_tray_region";
  }
  return "?";
}

Eigen::Isometry3d basePose(const RegionProblem& problem, double x, double y, double yaw) {
  Eigen::Isometry3d X = planarPose(x, y, yaw);
  X.translation().z() = problem.base_height;
  return X;
}

BaseGrid makeBaseGrid(const std::vector<TrayTask>& trays, const RegionOptions& options) {
  if (const std::string e = options.validate(); !e.empty())
    throw InputError("makeBaseGrid: options." + e);
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  int tx0 = -1, ty0 = -1, tx1 = -1, ty1 = -1;  // the trays that set each bound (for the message)
  for (int t : trayList(trays, options)) {
    if (t < 0 || t >= static_cast<int>(trays.size()))
      throw InputError::field("makeBaseGrid", "options.trays", "indices of the problem's trays",
                              std::to_string(t));
    const double r = options.reach_radius;
    for (const Eigen::Vector2d& c : graspPoints(trays[t])) {
      if (c.x() - r < x0) x0 = c.x() - r, tx0 = t;
      if (c.x() + r > x1) x1 = c.x() + r, tx1 = t;
      if (c.y() - r < y0) y0 = c.y() - r, ty0 = t;
      if (c.y() + r > y1) y1 = c.y() + r, ty1 = t;
    }
  }
  BaseGrid g;
  g.step = options.grid_step;
  const double s = options.grid_step;
  // The cell count is checked before anything is allocated (a far tray or a tiny step).
  const double cells = (std::ceil(x1 / s) - std::floor(x0 / s) + 1) *
                       (std::ceil(y1 / s) - std::floor(y0 / s) + 1);
  if (!(cells <= grid::kMaxGridCells)) {
    // Name the two trays farthest apart along the longer side: usually a mistyped pose.
    const bool along_x = x1 - x0 >= y1 - y0;
    const int ta = along_x ? tx0 : ty0, tb = along_x ? tx1 : ty1;
    std::ostringstream got;
    got.precision(6);
    got << cells << " cells (" << x1 - x0 << " m x " << y1 - y0 << " m at " << s << " m)";
    if (ta >= 0 && tb >= 0 && ta != tb)
      got << ": trays \"" << trays[ta].id << "\" at (" << trays[ta].X_MapTray.translation().x()
          << ", " << trays[ta].X_MapTray.translation().y() << ") and \"" << trays[tb].id
          << "\" at (" << trays[tb].X_MapTray.translation().x() << ", "
          << trays[tb].X_MapTray.translation().y() << ") set its " << (along_x ? "x" : "y")
          << " extent";
    throw InputError::field("base grid", "grid_step",
                            "a grid of at most " + std::to_string(grid::kMaxGridCells) +
                                " cells over the trays' reach (a coarser grid step, or trays far "
                                "apart planned separately)",
                            got.str());
  }
  const long ix0 = static_cast<long>(std::floor(x0 / s)),
             ix1 = static_cast<long>(std::ceil(x1 / s));
  const long iy0 = static_cast<long>(std::floor(y0 / s)),
             iy1 = static_cast<long>(std::ceil(y1 / s));
  g.origin_x = ix0 * s;
  g.origin_y = iy0 * s;
  g.nx = static_cast<int>(ix1 - ix0 + 1);
  g.ny = static_cast<int>(iy1 - iy0 + 1);
  return g;
}

const TrayRegion* RegionSet::tray(const std::string& tray_id) const {
  for (const TrayRegion& t : trays)
    if (t.tray_id == tray_id) return &t;
  return nullptr;
}

const ObjectRegion* RegionSet::object(const std::string& tray_id,
                                      const std::string& object_id) const {
  for (const ObjectRegion& o : objects)
    if (o.tray_id == tray_id && o.object_id == object_id) return &o;
  return nullptr;
}

const ObjectRegion* RegionSet::object(int tray, int object) const {
  for (const ObjectRegion& o : objects)
    if (o.tray == tray && o.object == object) return &o;
  return nullptr;
}

bool objectGraspableAt(const RegionProblem& problem, const Eigen::Isometry3d& X_MapBase, int tray,
                       int object, CheckerScratch& scratch, GraspWitness* witness,
                       const GraspWitness* seed) {
  if (const std::string e = problem.validate(); !e.empty())
    throw InputError("objectGraspableAt: problem." + e);
  if (tray < 0 || tray >= static_cast<int>(problem.trays.size()) || object < 0 ||
      object >= static_cast<int>(problem.trays[tray].objects.size()))
    throw InputError::field("objectGraspableAt", "tray, object", "indices of the problem's trays",
                            std::to_string(tray) + ", " + std::to_string(object));
  if (!problem.checker->isBaseCollisionFree(X_MapBase, scratch)) return false;
  const ObjectTask& target = problem.trays[tray].objects[object];
  const int global = target.global_index;
  LocalCounts counts;
  const ObjectGrasps grasps = mapGrasps(problem, tray, object, scratch);
  ContinuationHint hint;
  if (seed != nullptr && seed->grasp >= 0 && seed->grasp < static_cast<int>(grasps.X_Map.size()) &&
      seed->q.size() > 0) {
    hint.grasp = seed->grasp;
    hint.q = seed->q;
  }
  if (graspableByArm(problem, X_MapBase, grasps, target.grasps, global, scratch, counts, witness,
                     &hint))
    return true;
  // The regions' borders hold cells that only the border solver's finer search finds (narrow
  // collision-free windows between `ik`'s samples): the off-grid test searches as they were found,
  // else a Monte Carlo arrival near such a border fails where the region says it succeeds.
  if (!problem.border_ik) return false;
  RegionProblem border;  // graspableByArm reads only the solver and the checker
  border.ik = problem.border_ik;
  border.checker = problem.checker;
  return graspableByArm(border, X_MapBase, grasps, target.grasps, global, scratch, counts, witness);
}

const GraspWitness* nearestWitness(const RegionSet& regions, const ObjectRegion& region,
                                   const Eigen::Vector2d& p, double max_distance) {
  const GraspWitness* best = nullptr;
  double best_d = max_distance;
  for (const auto& [cell, w] : region.witnesses) {
    const double d = (regions.grid.cellCentre(cell) - p).norm();
    if (d <= best_d) {
      best_d = d;
      best = &w;
    }
  }
  return best;
}

RegionSet computeRegions(const RegionProblem& problem, const RegionOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (const std::string e = problem.validate(); !e.empty())
    throw InputError("computeRegions: problem." + e);
  if (const std::string e = options.validate(); !e.empty())
    throw InputError("computeRegions: options." + e);
  RegionSet out;
  out.grid = makeBaseGrid(problem.trays, options);
  const BaseGrid& grid = out.grid;
  const std::vector<int> trays = trayList(problem.trays, options);

  // Per tray: domain and object slots.
  struct TrayWork {
    int tray;
    double yaw;
    std::vector<int> objects;  // indices into out.objects
    std::vector<ObjectGrasps> X_MapGrasps;
  };
  std::vector<TrayWork> work;
  const auto main_scratch = problem.checker->makeScratch();
  const bool recording = options.record_queries && problem.checker->canRecord();
  std::vector<validity::QueryRecord> records(recording ? trays.size() : 0);
  for (int t : trays) {
    if (recording) problem.checker->setRecord(*main_scratch, &records[work.size()]);
    const TrayTask& tray = problem.trays[t];
    TrayRegion tr;
    tr.tray = t;
    tr.tray_id = tray.id;
    tr.yaw = tray.base_yaw;
    tr.target_objects = tray.target_objects;
    tr.domain = RegionMask(grid.size());
    const std::vector<Eigen::Vector2d> points = graspPoints(tray);
    const double r2 = options.reach_radius * options.reach_radius;
    for (int i = 0; i < grid.size(); ++i) {
      const Eigen::Vector2d cell = grid.cellCentre(i);
      for (const Eigen::Vector2d& g : points)
        if ((g - cell).squaredNorm() <= r2) {
          tr.domain.set(i);
          break;
        }
    }
    TrayWork w;
    w.tray = t;
    w.yaw = tr.yaw;
    for (int o = 0; o < static_cast<int>(tray.objects.size()); ++o) {
      ObjectRegion orr;
      orr.tray = t;
      orr.object = o;
      orr.global_object = tray.objects[o].global_index;
      orr.grasp_count = static_cast<int>(tray.objects[o].grasps.grasps.size());
      orr.tray_id = tray.id;
      orr.object_id = tray.objects[o].id;
      orr.mask = RegionMask(grid.size());
      w.objects.push_back(static_cast<int>(out.objects.size()));
      w.X_MapGrasps.push_back(mapGrasps(problem, t, o, *main_scratch));
      out.objects.push_back(std::move(orr));
    }
    out.trays.push_back(std::move(tr));
    work.push_back(std::move(w));
  }
  problem.checker->setRecord(*main_scratch, nullptr);
  // Per thread: one record per tray slot, merged into `records` at the end.
  std::mutex records_mutex;
  const auto recordFor = [&](std::vector<std::unique_ptr<validity::QueryRecord>>& local,
                             CheckerScratch& scratch, int slot) {
    if (!recording) return;
    if (local.empty()) local.resize(work.size());
    if (!local[slot]) local[slot] = std::make_unique<validity::QueryRecord>();
    problem.checker->setRecord(scratch, local[slot].get());
  };
  const auto mergeRecords = [&](std::vector<std::unique_ptr<validity::QueryRecord>>& local,
                                CheckerScratch& scratch) {
    if (!recording) return;
    problem.checker->setRecord(scratch, nullptr);
    std::lock_guard<std::mutex> lock(records_mutex);
    for (size_t k = 0; k < local.size(); ++k)
      if (local[k]) records[k].merge(*local[k]);
  };

  // Shared IK work (candidate_cache.h) for solvers whose candidates depend on the target alone.
  std::unique_ptr<detail::CandidateCache> cache;
  if (options.share_candidates && problem.ik->candidatesDependOnTargetOnly())
    cache = std::make_unique<detail::CandidateCache>(problem.ik, problem.checker);

  // Work items: (tray slot, grid row). Each item writes only its own cells.
  const int items = static_cast<int>(work.size()) * grid.ny;
  int threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = std::max(1, std::min(threads, items));
  out.threads = threads;
  // Witnesses seed the growing and are kept on request.
  const bool need_witnesses = options.grow || options.keep_witnesses;
  std::atomic<int> next{0}, done{0};
  std::mutex counts_mutex;
  LocalCounts total;
  auto worker = [&]() {
    auto scratch = problem.checker->makeScratch();
    LocalCounts counts;
    std::vector<std::pair<int, std::pair<int, GraspWitness>>>
        witnesses;  // (object slot, (cell, w))
    std::vector<std::unique_ptr<validity::QueryRecord>> local_records;
    for (int item = next++; item < items; item = next++) {
      const int slot = item / grid.ny, iy = item % grid.ny;
      recordFor(local_records, *scratch, slot);
      const TrayWork& w = work[slot];
      const RegionMask& domain = out.trays[slot].domain;
      // Continuation along the row; reset per item, so results do not depend on the threads.
      std::vector<ContinuationHint> hints(w.objects.size());
      for (int ix = 0; ix < grid.nx; ++ix) {
        const int cell = grid.index(ix, iy);
        if (!domain.test(cell)) continue;
        ++counts.c.cells;
        const Eigen::Vector2d p = grid.cellCentre(cell);
        const Eigen::Isometry3d X_MapBase = basePose(problem, p.x(), p.y(), w.yaw);
        const Eigen::Isometry3d X_BaseMap = X_MapBase.inverse();
        // Voxel prefilter for every object before the (per cell) fixed-link collision check.
        bool any = false;
        std::vector<char> maybe(w.objects.size(), 0);
        for (size_t k = 0; k < w.objects.size(); ++k) {
          maybe[k] = anyGraspMayHaveCandidates(problem, X_BaseMap, w.X_MapGrasps[k]);
          any = any || maybe[k];
        }
        if (!any) {
          for (size_t k = 0; k < w.objects.size(); ++k) {
            counts.c.grasp_tests += w.X_MapGrasps[k].X_Map.size();
            counts.c.voxel_skips += w.X_MapGrasps[k].X_Map.size();
          }
          continue;
        }
        if (!problem.checker->isBaseCollisionFree(X_MapBase, *scratch)) {
          ++counts.c.base_collisions;
          continue;
        }
        for (size_t k = 0; k < w.objects.size(); ++k) {
          if (!maybe[k]) {
            counts.c.grasp_tests += w.X_MapGrasps[k].X_Map.size();
            counts.c.voxel_skips += w.X_MapGrasps[k].X_Map.size();
            continue;
          }
          ObjectRegion& orr = out.objects[w.objects[k]];
          GraspWitness witness;
          if (graspableByArm(problem, X_MapBase, w.X_MapGrasps[k],
                             problem.trays[w.tray].objects[orr.object].grasps, orr.global_object,
                             *scratch, counts,
                             need_witnesses ? &witness : nullptr, &hints[k], cache.get())) {
            orr.mask.set(cell);  // distinct cells per item: no two threads write the same byte
            ++counts.c.graspable;
            if (need_witnesses) witnesses.push_back({w.objects[k], {cell, std::move(witness)}});
          }
        }
      }
      ++done;
    }
    mergeRecords(local_records, *scratch);
    std::lock_guard<std::mutex> lock(counts_mutex);
    total.add(counts);
    for (auto& [slot, entry] : witnesses) out.objects[slot].witnesses.push_back(std::move(entry));
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  if (options.progress) {
    // The calling thread reports progress while the others work, then joins in.
    std::thread reporter_worker(worker);
    while (done.load() < items) {
      options.progress(static_cast<double>(done.load()) / items);
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    reporter_worker.join();
    options.progress(1.0);
  } else {
    worker();
  }
  for (std::thread& t : pool) t.join();
  out.counts = total.c;
  for (ObjectRegion& orr : out.objects)
    std::sort(orr.witnesses.begin(), orr.witnesses.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });

  // Region growing: a cell next to an object's region is tried again by continuation from its
  // region neighbours' witnesses, until nothing changes (one object per work item, so the result
  // does not depend on the threads either). Solvers without solveNear add nothing.
  if (options.grow) {
    std::vector<std::pair<int, int>> slot_and_index(out.objects.size());  // (tray slot, k)
    for (size_t slot = 0; slot < work.size(); ++slot)
      for (size_t k = 0; k < work[slot].objects.size(); ++k)
        slot_and_index[work[slot].objects[k]] = {static_cast<int>(slot), static_cast<int>(k)};
    std::atomic<int> next_object{0};
    std::vector<std::uint64_t> grown(out.objects.size(), 0);
    std::optional<RegionProblem> border;
    std::unique_ptr<detail::CandidateCache> border_cache;
    if (problem.border_ik) {
      border = problem;
      border->ik = problem.border_ik;
      if (options.share_candidates && problem.border_ik->candidatesDependOnTargetOnly())
        border_cache = std::make_unique<detail::CandidateCache>(problem.border_ik, problem.checker);
    }
    LocalCounts grow_total;
    auto grow = [&]() {
      auto scratch = problem.checker->makeScratch();
      LocalCounts counts;
      std::vector<std::unique_ptr<validity::QueryRecord>> local_records;
      for (int o = next_object++; o < static_cast<int>(out.objects.size()); o = next_object++) {
        const auto [slot, k] = slot_and_index[o];
        recordFor(local_records, *scratch, slot);
        const TrayWork& w = work[slot];
        const bool object_border = border && problem.border_scope == BorderScope::kObjectRegions;
        grown[o] = growRegion(problem, object_border ? &*border : nullptr,
                              object_border ? border_cache.get() : nullptr, grid,
                              out.trays[slot].domain, w.yaw, w.X_MapGrasps[k], out.objects[o],
                              *scratch, counts);
      }
      mergeRecords(local_records, *scratch);
      std::lock_guard<std::mutex> lock(counts_mutex);
      grow_total.add(counts);
    };
    std::vector<std::thread> growers;
    for (int i = 1; i < threads; ++i) growers.emplace_back(grow);
    grow();
    for (std::thread& t : growers) t.join();
    if (border && problem.border_scope == BorderScope::kTrayRegions) {
      // One tray per work item (the tray's objects change together), in parallel over trays.
      std::atomic<int> next_tray{0};
      std::vector<std::uint64_t> tray_grown(work.size(), 0);
      auto grow_trays = [&]() {
        auto scratch = problem.checker->makeScratch();
        LocalCounts counts;
        std::vector<std::unique_ptr<validity::QueryRecord>> local_records;
        for (int slot = next_tray++; slot < static_cast<int>(work.size()); slot = next_tray++) {
          recordFor(local_records, *scratch, slot);
          const TrayWork& w = work[slot];
          std::vector<ObjectRegion*> objects;
          std::vector<const ObjectGrasps*> grasps;
          for (size_t k = 0; k < w.objects.size(); ++k) {
            objects.push_back(&out.objects[w.objects[k]]);
            grasps.push_back(&w.X_MapGrasps[k]);
          }
          tray_grown[slot] = growTrayBorder(problem, *border, border_cache.get(), grid,
                                            out.trays[slot], grasps, objects, *scratch, counts);
        }
        mergeRecords(local_records, *scratch);
        std::lock_guard<std::mutex> lock(counts_mutex);
        grow_total.add(counts);
      };
      std::vector<std::thread> tray_growers;
      for (int i = 1; i < std::min<int>(threads, work.size()); ++i)
        tray_growers.emplace_back(grow_trays);
      grow_trays();
      for (std::thread& t : tray_growers) t.join();
      grown.insert(grown.end(), tray_grown.begin(), tray_grown.end());
    }
    for (std::uint64_t g : grown) {
      out.counts.grown += g;
      out.counts.graspable += g;
    }
    out.counts.candidates += grow_total.c.candidates;
    out.counts.tip_collisions += grow_total.c.tip_collisions;
    out.counts.border_searches += grow_total.c.border_searches;
    out.counts.border_found += grow_total.c.border_found;
  }
  if (!options.keep_witnesses)
    for (ObjectRegion& orr : out.objects) orr.witnesses.clear();
  if (cache) out.counts.shared_targets = cache->entries();
  out.records = std::move(records);

  updateTrayRegions(out);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void updateTrayRegions(RegionSet& regions) {
  const auto objectRegion = [&](int tray, int object) -> const ObjectRegion& {
    for (const ObjectRegion& o : regions.objects)
      if (o.tray == tray && o.object == object) return o;
    throw InputError::field(
        "updateTrayRegions", "regions.objects", "a region for every target",
        "none for tray " + std::to_string(tray) + " object " + std::to_string(object));
  };
  for (TrayRegion& tr : regions.trays) {
    tr.mask = tr.domain;
    for (int o : tr.target_objects) tr.mask &= objectRegion(tr.tray, o).mask;
  }
  regions.status = RegionStatus::kOk;
  regions.message.clear();
  if (const ObjectRegion* orr = firstUnreachableObject(regions)) {
    regions.status = RegionStatus::kUnreachableObject;
    regions.message = "object \"" + orr->object_id + "\" in tray \"" + orr->tray_id +
                      "\" cannot be grasped from any base position (" +
                      std::to_string(orr->grasp_count) +
                      (orr->grasp_count == 1 ? " grasp tested)" : " grasps tested)");
    return;
  }
  for (const TrayRegion& tr : regions.trays)
    if (tr.mask.empty()) {
      regions.status = RegionStatus::kEmptyTrayRegion;
      regions.message = "tray \"" + tr.tray_id +
                        "\": no base position reaches all its target objects (each one alone is "
                        "reachable)";
      return;
    }
}

}  // namespace baseplan::region
