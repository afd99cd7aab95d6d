#include "baseplan/plan/intersections.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "baseplan/common/error.h"
#include "baseplan/common/format.h"

namespace baseplan::plan {

const char* toString(AcceptanceRule r) {
  return r == AcceptanceRule::kProbability ? "probability" : "radius";
}

const char* toString(StopPlacement p) {
  return p == StopPlacement::kMaxProbability ? "max_probability" : "inscribed_centre";
}

namespace {
std::string lower(std::string t) {
  for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return t;
}
}  // namespace

AcceptanceRule parseAcceptanceRule(const std::string& text) {
  const std::string t = lower(text);
  if (t == "radius") return AcceptanceRule::kRadius;
  if (t == "probability") return AcceptanceRule::kProbability;
  throw InputError::field("parseAcceptanceRule", "rule", "radius or probability", text);
}

StopPlacement parseStopPlacement(const std::string& text) {
  const std::string t = lower(text);
  if (t == "inscribed_centre" || t == "centre") return StopPlacement::kInscribedCentre;
  if (t == "max_probability") return StopPlacement::kMaxProbability;
  throw InputError::field("parseStopPlacement", "placement", "inscribed_centre or max_probability",
                          text);
}

std::string IntersectionOptions::validate() const {
  if (!(sigma >= 0) || !std::isfinite(sigma))
    return "sigma: expected a non-negative number of metres";
  if (max_order < 0) return "max_order: expected 0 (no limit) or a positive order";
  if (!(p_min > 0 && p_min <= 1))
    return "p_min: expected a probability in (0, 1], got " + std::to_string(p_min);
  if (!(placement_margin >= 0 && placement_margin <= 1))
    return "placement_margin: expected a probability difference in [0, 1], got " +
           std::to_string(placement_margin);
  const std::string e = successModel().validate();
  if (!e.empty()) return e;
  return circle.validate();
}

SuccessModelOptions IntersectionOptions::successModel() const {
  SuccessModelOptions o;
  o.sigma = sigma;
  o.kernel_extent = kernel_extent;
  return o;
}

std::vector<int> IntersectionResult::robustIndices() const {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(intersections.size()); ++i)
    if (intersections[i].robust) out.push_back(i);
  return out;
}

IntersectionResult enumerateIntersections(const grid::BaseGrid& grid,
                                          const std::vector<TrayMask>& trays,
                                          const IntersectionOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("enumerateIntersections: options." + err);
  const std::string gerr = grid.validate();
  if (!gerr.empty())
    throw InputError::field("enumerateIntersections", "grid", "a valid BaseGrid", gerr);
  const int n = static_cast<int>(trays.size());
  if (n > kMaxPlanTrays)
    throw InputError::field("enumerateIntersections", "trays",
                            "at most " + std::to_string(kMaxPlanTrays) + " trays",
                            std::to_string(n));
  std::unordered_set<int> ids;
  for (int i = 0; i < n; ++i) {
    if (!ids.insert(trays[i].tray_id).second)
      throw InputError::field("enumerateIntersections", "trays[" + std::to_string(i) + "].tray_id",
                              "unique ids", "duplicate " + std::to_string(trays[i].tray_id));
    if (trays[i].mask.size() != grid.size())
      throw InputError::field("enumerateIntersections", "trays[" + std::to_string(i) + "].mask",
                              std::to_string(grid.size()) + " cells",
                              std::to_string(trays[i].mask.size()));
  }
  const int max_order = options.max_order == 0 ? n : std::min(n, options.max_order);

  const auto t_begin = std::chrono::steady_clock::now();
  IntersectionResult result;
  result.rule = options.rule;
  // Builds intersection x; `extend` receives whether a superset could still be accepted.
  bool extend = false;
  auto make = [&](std::vector<int> members, std::uint64_t bits, grid::RegionMask mask,
                  const CellBox& box) {
    extend = false;
    Intersection x;
    for (int m : members) x.trays.push_back(trays[m].tray_id);
    std::sort(x.trays.begin(), x.trays.end());
    x.tray_bits = bits;
    x.mask = std::move(mask);
    const auto t0 = std::chrono::steady_clock::now();
    const InscribedCircle c = inscribedCircleInBox(grid, x.mask, box, options.circle);
    result.circles_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    x.inscribed_radius = c.radius;
    x.centre = c.centre;
    x.centroid = c.centroid;
    x.cell_count = c.cell_count;
    x.box = c.box;
    x.position = x.centre;
    if (!c.found) return x;
    // Naive stop: the centroid, or the member cell nearest to it when the centroid's cell is not a
    // member.
    const Eigen::Vector2d f = (x.centroid - grid.cellCentre(0)) / grid.step;
    const int cx = static_cast<int>(std::lround(f.x())), cy = static_cast<int>(std::lround(f.y()));
    const bool inside =
        cx >= 0 && cy >= 0 && cx < grid.nx && cy < grid.ny && x.mask.test(grid.index(cx, cy));
    if (inside) {
      x.naive_position = x.centroid;
    } else {  // nearest member cell centre, lowest index on ties (members lie in the box)
      double best_d2 = std::numeric_limits<double>::infinity();
      for (int iy = x.box.y0; iy <= x.box.y1; ++iy)
        for (int ix = x.box.x0; ix <= x.box.x1; ++ix) {
          if (!x.mask.test(grid.index(ix, iy))) continue;
          const double d2 = (grid.cellCentre(ix, iy) - x.centroid).squaredNorm();
          if (d2 < best_d2) {
            best_d2 = d2;
            x.naive_position = grid.cellCentre(ix, iy);
          }
        }
    }
    const bool radius_ok = c.radius >= options.sigma;
    extend = radius_ok;
    if (options.rule == AcceptanceRule::kRadius && !radius_ok) {
      x.refusal = "inscribed radius " + significant(c.radius, 4) + " m < sigma " +
                  significant(options.sigma, 4) + " m";
      return x;
    }
    // Success probabilities.
    const auto t1 = std::chrono::steady_clock::now();
    const SuccessModelOptions model = options.successModel();
    const SuccessMap map = successMap(grid, x.mask, x.box, model);
    const MaxSuccess best = maxSuccessCell(grid, x.mask, map, x.centre);
    x.max_position = best.position;
    x.p_max = best.p;
    x.p_centre = successProbabilityAt(grid, x.mask, x.box, x.centre, model);
    x.p_naive = successProbabilityAt(grid, x.mask, x.box, x.naive_position, model);
    if (options.placement == StopPlacement::kMaxProbability &&
        (options.placement_margin <= 0 || x.p_max >= x.p_centre + options.placement_margin)) {
      x.position = x.max_position;
      x.p_position = x.p_max;
    } else {
      x.p_position = x.p_centre;
    }
    x.clearance = clearance(grid, x.mask, x.position);
    result.success_s +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    if (options.rule == AcceptanceRule::kProbability) {
      // Every superset has P <= p_max everywhere: extendable while p_max >= p_min.
      extend = x.p_max >= options.p_min;
      if (x.p_position < options.p_min) {
        x.refusal = "success probability " + significant(x.p_position, 4) + " at the " +
                    toString(options.placement) + " < p_min " + significant(options.p_min, 4);
        return x;
      }
    }
    x.robust = true;
    return x;
  };

  // Level k holds (members ascending, index into result.intersections) of the kept subsets.
  struct Node {
    std::vector<int> members;
    int index;
  };
  using KeptIndex = std::unordered_map<std::uint64_t, int>;  // bits -> intersection index
  // Records a made intersection: an empty one is only counted; a non-empty one is kept, and enters
  // the level `into` when it may be extended (or thin ones are not pruned).
  const auto record = [&](Intersection x, std::vector<int> members, std::uint64_t bits,
                          std::vector<Node>& into, KeptIndex& into_kept) {
    if (x.cell_count == 0) {
      ++result.empty;
      return;
    }
    if (!x.robust) ++result.thin;
    const bool keep = extend || !options.prune_thin;
    result.intersections.push_back(std::move(x));
    if (keep) {
      into.push_back({std::move(members), static_cast<int>(result.intersections.size()) - 1});
      into_kept[bits] = into.back().index;
    }
  };
  std::vector<Node> level;
  KeptIndex kept;  // the extendable ones
  for (int i = 0; i < n; ++i) {
    ++result.visited;
    const std::uint64_t bits = std::uint64_t{1} << i;
    Intersection x = make({i}, bits, trays[i].mask, CellBox{0, grid.nx - 1, 0, grid.ny - 1});
    record(std::move(x), {i}, bits, level, kept);
  }
  std::vector<CellBox> tray_box(n);
  for (const Intersection& x : result.intersections) tray_box[__builtin_ctzll(x.tray_bits)] = x.box;
  for (int k = 2; k <= max_order && level.size() >= 2; ++k) {
    std::vector<Node> next;
    KeptIndex next_kept;
    // Join two kept (k-1)-subsets sharing their first k-2 members (level is sorted
    // lexicographically).
    for (size_t a = 0; a < level.size(); ++a) {
      for (size_t b = a + 1; b < level.size(); ++b) {
        const auto& ma = level[a].members;
        const auto& mb = level[b].members;
        if (!std::equal(ma.begin(), ma.end() - 1, mb.begin())) break;
        std::vector<int> members = ma;
        members.push_back(mb.back());
        std::uint64_t bits = 0;
        for (int m : members) bits |= std::uint64_t{1} << m;
        // Every (k-1)-subset must have been kept.
        bool all = true;
        for (int m : members)
          if (!kept.count(bits & ~(std::uint64_t{1} << m))) {
            all = false;
            break;
          }
        if (!all) continue;
        ++result.visited;
        // AND only inside the overlap of the operands' member boxes; disjoint boxes: empty.
        const Intersection& xa = result.intersections[level[a].index];
        const CellBox box = xa.box.intersect(tray_box[mb.back()]);
        if (box.empty()) {
          ++result.empty;
          continue;
        }
        grid::RegionMask mask(grid.size());
        const grid::RegionMask& mt = trays[mb.back()].mask;
        for (int iy = box.y0; iy <= box.y1; ++iy)
          for (int ix = box.x0; ix <= box.x1; ++ix) {
            const int c = iy * grid.nx + ix;
            mask.cells[c] = xa.mask.cells[c] & mt.cells[c];
          }
        Intersection x = make(members, bits, std::move(mask), box);
        record(std::move(x), std::move(members), bits, next, next_kept);
      }
    }
    level = std::move(next);
    kept = std::move(next_kept);
  }
  for (const Intersection& x : result.intersections)
    if (x.robust)
      result.max_order_found = std::max(result.max_order_found, static_cast<int>(x.trays.size()));
  result.explore_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count() -
      result.circles_s - result.success_s;
  if (result.max_order_found == 0) {
    result.status = IntersectionResult::Status::kNoRobust;
    result.message =
        options.rule == AcceptanceRule::kRadius
            ? "no tray region has an inscribed radius >= sigma = " + std::to_string(options.sigma) +
                  " m"
            : "no tray region has a stop position with success probability >= p_min = " +
                  std::to_string(options.p_min);
  }
  return result;
}

const char* toString(IntersectionResult::Status status) {
  switch (status) {
    case IntersectionResult::Status::kOk:
      return "ok";
    case IntersectionResult::Status::kNoRobust:
      return "no_robust";
  }
  return "?";
}

}  // namespace baseplan::plan
