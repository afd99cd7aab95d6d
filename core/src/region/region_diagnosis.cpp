#include "baseplan/region/region_diagnosis.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "baseplan/common/error.h"
#include "baseplan/common/format.h"
#include "object_grasps.h"

namespace baseplan::region {
namespace {

// Counts rejections by what they touched; sorted most frequent first (ties by name) on output.
class ContactTally {
 public:
  void add(const std::optional<validity::CollisionContact>& contact) {
    const validity::CollisionContact c = contact.value_or(validity::CollisionContact{});
    ++counts_[{c.self, c.link, c.other}];
  }
  std::vector<RejectionCount> sorted() const {
    std::vector<RejectionCount> out;
    for (const auto& [key, n] : counts_) {
      RejectionCount r;
      std::tie(r.contact.self, r.contact.link, r.contact.other) = key;
      r.count = n;
      out.push_back(r);
    }
    std::stable_sort(out.begin(), out.end(), [](const RejectionCount& a, const RejectionCount& b) {
      return a.count > b.count;
    });
    return out;
  }

 private:
  std::map<std::tuple<bool, std::string, std::string>, std::uint64_t> counts_;
};

std::string describe(const validity::CollisionContact& c) {
  if (c.self)
    return c.link.empty() ? std::string("self collision")
                          : "self collision " + c.link + " / " + c.other;
  if (c.link.empty()) return "a collision";
  return c.link + " with " + c.other;
}

std::string percent(std::uint64_t part, std::uint64_t whole) {
  const double p = whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0;
  return p > 0 && p < 0.5 ? std::string("<1 %") : fixed(p, 0) + " %";
}

// The three most frequent contacts of `list`: "A 60 %, B 30 %, C 5 %" (shares of `whole`), or
// with `unit` "A (2 grasps), B (1 grasp)".
std::string topContacts(const std::vector<RejectionCount>& list, std::uint64_t whole,
                        const std::string& unit = {}) {
  std::string out;
  for (size_t k = 0; k < list.size() && k < 3; ++k) {
    const std::uint64_t n = list[k].count;
    out += (k ? ", " : "") + describe(list[k].contact) +
           (unit.empty() ? " " + percent(n, whole)
                         : " (" + std::to_string(n) + " " + unit + (n == 1 ? "" : "s") + ")");
  }
  if (list.size() > 3)
    out += ", and " + std::to_string(list.size() - 3) + " other contact" +
           (list.size() == 4 ? "" : "s");
  return out;
}

}  // namespace

std::string UnreachableObjectOptions::validate() const {
  if (max_cells <= 0) return "max_cells: expected > 0, got " + std::to_string(max_cells);
  return {};
}

const ObjectRegion* firstUnreachableObject(const RegionSet& regions) {
  for (const TrayRegion& tr : regions.trays)
    for (int o : tr.target_objects) {
      const ObjectRegion* orr = regions.object(tr.tray, o);
      if (orr != nullptr && orr->mask.empty()) return orr;
    }
  return nullptr;
}

UnreachableObjectDiagnosis diagnoseUnreachableObject(const RegionProblem& problem,
                                                     const RegionSet& regions, int tray, int object,
                                                     const UnreachableObjectOptions& options) {
  if (const std::string e = options.validate(); !e.empty())
    throw InputError("diagnoseUnreachableObject: options." + e);
  if (const std::string e = problem.validate(); !e.empty())
    throw InputError("diagnoseUnreachableObject: problem." + e);
  if (tray < 0 || tray >= static_cast<int>(problem.trays.size()))
    throw InputError::field(
        "diagnoseUnreachableObject", "tray",
        "an index into the problem's " + std::to_string(problem.trays.size()) + " trays",
        std::to_string(tray));
  const TrayTask& task = problem.trays[tray];
  if (object < 0 || object >= static_cast<int>(task.objects.size()))
    throw InputError::field(
        "diagnoseUnreachableObject", "object",
        "an index into tray " + task.id + "'s " + std::to_string(task.objects.size()) + " objects",
        std::to_string(object));
  const TrayRegion* region = nullptr;
  for (const TrayRegion& tr : regions.trays)
    if (tr.tray == tray) region = &tr;
  if (region == nullptr)
    throw InputError::field("diagnoseUnreachableObject", "regions",
                            "the regions of tray " + task.id, "none computed for it");
  const ObjectTask& target = task.objects[object];

  UnreachableObjectDiagnosis d;
  d.tray_id = task.id;
  d.object_id = target.id;
  d.base_height = problem.base_height;
  const auto scratch = problem.checker->makeScratch();

  // 1. The tip-rigid links at each grasp: the builder's own test.
  const detail::ObjectGrasps grasps = detail::mapGrasps(problem, tray, object, *scratch);
  d.grasps = static_cast<int>(grasps.X_Map.size());
  ContactTally tip, base, arm;
  for (int g = 0; g < d.grasps; ++g) {
    const double z = grasps.X_Map[g].translation().z();
    d.grasp_z_min = g == 0 ? z : std::min(d.grasp_z_min, z);
    d.grasp_z_max = g == 0 ? z : std::max(d.grasp_z_max, z);
    if (grasps.tip_free[g]) continue;
    ++d.grasps_tip_blocked;
    tip.add(grasps.tip_contact[g]);
  }
  d.tip_contacts = tip.sorted();

  // 2-4. The sampled cells of the tray's sampling area.
  std::vector<int> domain;
  for (int c = 0; c < region->domain.size(); ++c)
    if (region->domain.test(c)) domain.push_back(c);
  const size_t stride = (domain.size() + options.max_cells - 1) / options.max_cells;
  for (size_t k = 0; k < domain.size(); k += std::max<size_t>(stride, 1)) {
    const Eigen::Vector2d xy = regions.grid.cellCentre(domain[k]);
    const Eigen::Isometry3d X_MapBase = basePose(problem, xy.x(), xy.y(), task.base_yaw);
    ++d.cells;
    if (!problem.checker->isBaseCollisionFree(X_MapBase, *scratch)) {
      ++d.cells_base_blocked;
      base.add(problem.checker->lastCollision(*scratch));
      continue;
    }
    bool any_candidate = false;
    for (int g = 0; g < d.grasps; ++g) {
      if (!grasps.tip_free[g]) continue;
      ++d.pairs;
      GraspContext context;
      context.target_object = target.global_index;
      context.opening_width = target.grasps.grasps[g].opening_width;
      context.tip_checked = grasps.tip_apart;
      context.self_checked = problem.checker->separatesSelfCollision();
      std::uint64_t seen = 0;
      problem.ik->forEachCandidate(
          X_MapBase.inverse() * grasps.X_Map[g], [&](const Eigen::VectorXd& q, std::uint32_t) {
            ++seen;
            // Without the configuration id: an uncached self-collision test names its pair.
            if (context.self_checked &&
                !problem.checker->isSelfCollisionFree(q, ik::kNoConfigId, *scratch)) {
              ++d.self_collisions;
              arm.add(problem.checker->lastCollision(*scratch));
            } else if (!problem.checker->isArmCollisionFree(X_MapBase, q, ik::kNoConfigId, context,
                                                            *scratch)) {
              const auto contact = problem.checker->lastCollision(*scratch);
              if (contact && contact->self) ++d.self_collisions;
              arm.add(contact);
            } else {
              ++d.free_candidates;
            }
            return false;  // every candidate
          });
      d.candidates += seen;
      if (seen == 0) ++d.pairs_without_ik;
      any_candidate = any_candidate || seen > 0;
    }
    d.cells_with_ik += any_candidate ? 1 : 0;
  }
  d.base_contacts = base.sorted();
  d.arm_contacts = arm.sorted();
  return d;
}

std::string UnreachableObjectDiagnosis::explanation() const {
  const std::string heights =
      "grasps at z = " + fixed(grasp_z_min, 2) +
      (grasp_z_max - grasp_z_min >= 0.005 ? "-" + fixed(grasp_z_max, 2) : std::string()) +
      " m, base_link at " + fixed(base_height, 2) + " m";
  if (grasps == 0) return "the object has no grasp (see the scenario's grasps: block)";
  if (grasps_tip_blocked == grasps)
    return (grasps == 1 ? std::string("at its one grasp")
                        : "at every one of its " + std::to_string(grasps) + " grasps") +
           " the gripper itself collides, whatever the arm does: " +
           topContacts(tip_contacts, static_cast<std::uint64_t>(grasps), "grasp");
  std::string out;
  if (grasps_tip_blocked > 0)
    out += "at " + std::to_string(grasps_tip_blocked) + " of its " + std::to_string(grasps) +
           " grasps the gripper itself collides (" +
           topContacts(tip_contacts, static_cast<std::uint64_t>(grasps_tip_blocked), "grasp") +
           "); ";
  out += "of " + std::to_string(cells) + " base positions tested";
  if (cells_base_blocked > 0)
    out += ", " + std::to_string(cells_base_blocked) + " put the robot's base into a collision (" +
           topContacts(base_contacts, static_cast<std::uint64_t>(cells_base_blocked)) + ")";
  if (cells_base_blocked == cells) return out;
  if (cells_with_ik == 0)
    return out +
           (cells_base_blocked > 0
                ? "; from the other " + std::to_string(cells - cells_base_blocked) +
                      " the IK finds no arm configuration for any grasp"
                : std::string("; from none of them does the IK find an arm configuration for "
                              "any grasp")) +
           ": out of the arm's reach (" + heights + ")";
  out += "; the IK reaches a grasp from " + std::to_string(cells_with_ik) + " (" +
         std::to_string(pairs - pairs_without_ik) + " of " + std::to_string(pairs) +
         " position-grasp pairs, " + std::to_string(candidates) + " arm configurations)";
  if (free_candidates > 0)
    return out + ", and " + std::to_string(free_candidates) +
           " of those configurations are free of collision here: the region test missed them "
           "(please report this with the scenario)";
  out += ", and every configuration collides: " + topContacts(arm_contacts, candidates);
  return out;
}

EmptyTrayRegionDiagnosis diagnoseEmptyTrayRegion(const RegionSet& regions, int tray) {
  const TrayRegion* region = nullptr;
  for (const TrayRegion& tr : regions.trays)
    if (tr.tray == tray) region = &tr;
  if (region == nullptr)
    throw InputError::field("diagnoseEmptyTrayRegion", "tray", "a tray of the regions",
                            std::to_string(tray) + " (not computed)");
  std::vector<const ObjectRegion*> targets;
  for (int o : region->target_objects) {
    const ObjectRegion* orr = regions.object(tray, o);
    if (orr == nullptr)
      throw InputError::field("diagnoseEmptyTrayRegion", "regions.objects",
                              "a region for every target", "none for object " + std::to_string(o));
    targets.push_back(orr);
  }
  EmptyTrayRegionDiagnosis d;
  d.tray_id = region->tray_id;
  d.targets = static_cast<int>(targets.size());
  // The cell of the domain that the most targets reach.
  int best = -1;
  for (int c = 0; c < region->domain.size(); ++c) {
    if (!region->domain.test(c)) continue;
    int n = 0;
    for (const ObjectRegion* o : targets) n += o->mask.test(c) ? 1 : 0;
    if (n > d.most_from_one) d.most_from_one = n, best = c;
  }
  if (best >= 0) {
    d.best_cell = regions.grid.cellCentre(best);
    for (const ObjectRegion* o : targets)
      if (o->mask.test(best)) d.best_objects.push_back(o->object_id);
  }
  // Pairs sharing no cell: the one whose closest cells are farthest apart.
  const auto cells = [&](const RegionMask& m) {
    std::vector<Eigen::Vector2d> out;
    for (int c = 0; c < m.size(); ++c)
      if (m.test(c)) out.push_back(regions.grid.cellCentre(c));
    return out;
  };
  for (size_t a = 0; a < targets.size(); ++a)
    for (size_t b = a + 1; b < targets.size(); ++b) {
      RegionMask both = targets[a]->mask;
      both &= targets[b]->mask;
      if (!both.empty()) continue;
      double closest = INFINITY;
      const std::vector<Eigen::Vector2d> pa = cells(targets[a]->mask), pb = cells(targets[b]->mask);
      for (const Eigen::Vector2d& p : pa)
        for (const Eigen::Vector2d& q : pb) closest = std::min(closest, (p - q).norm());
      if (!std::isfinite(closest) || (!d.apart_a.empty() && closest <= d.apart_distance)) continue;
      d.apart_a = targets[a]->object_id;
      d.apart_b = targets[b]->object_id;
      d.apart_distance = closest;
    }
  return d;
}

std::string EmptyTrayRegionDiagnosis::explanation() const {
  std::string list;
  for (const std::string& id : best_objects) list += (list.empty() ? "" : ", ") + id;
  std::string out = "one base position reaches at most " + std::to_string(most_from_one) +
                    " of its " + std::to_string(targets) + " targets (" + list + " from (" +
                    fixed(best_cell.x(), 2) + ", " + fixed(best_cell.y(), 2) + "))";
  if (!apart_a.empty())
    out += "; " + apart_a + " and " + apart_b + " share no base position (their regions' " +
           "closest cells are " + fixed(apart_distance, 2) + " m apart)";
  else
    out += "; every two of them share base positions, but no position serves all";
  return out + ": no single stop serves the whole tray";
}

void explainEmptyRegions(const RegionProblem& problem, RegionSet& regions,
                         const UnreachableObjectOptions& options) {
  if (regions.status == RegionStatus::kUnreachableObject) {
    const ObjectRegion* orr = firstUnreachableObject(regions);
    if (orr == nullptr) return;
    const UnreachableObjectDiagnosis d =
        diagnoseUnreachableObject(problem, regions, orr->tray, orr->object, options);
    regions.message += "; why: " + d.explanation();
  } else if (regions.status == RegionStatus::kEmptyTrayRegion) {
    for (const TrayRegion& tr : regions.trays)
      if (tr.mask.empty()) {
        regions.message += "; why: " + diagnoseEmptyTrayRegion(regions, tr.tray).explanation();
        return;
      }
  }
}

}  // namespace baseplan::region
