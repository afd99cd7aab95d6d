#include "baseplan/plan/intersections.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "baseplan/common/error.h"

namespace baseplan::plan {

std::string IntersectionOptions::validate() const {
  if (!(sigma >= 0) || !std::isfinite(sigma))
    return "sigma: expected a non-negative number of metres";
  if (max_order < 0) return "max_order: expected 0 (no limit) or a positive order";
  return circle.validate();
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
  if (n > 64)
    throw InputError::field("enumerateIntersections", "trays", "at most 64 trays",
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
  auto make = [&](std::vector<int> members, std::uint64_t bits, grid::RegionMask mask,
                  const CellBox& box) {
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
    x.robust = c.found && c.radius >= options.sigma;
    x.box = c.box;
    return x;
  };

  // Level k holds (members ascending, index into result.intersections) of the kept subsets.
  struct Node {
    std::vector<int> members;
    int index;
  };
  std::vector<Node> level;
  std::unordered_map<std::uint64_t, int> kept;  // bits -> intersection index (extendable ones)
  for (int i = 0; i < n; ++i) {
    ++result.visited;
    Intersection x =
        make({i}, std::uint64_t{1} << i, trays[i].mask, CellBox{0, grid.nx - 1, 0, grid.ny - 1});
    if (x.cell_count == 0) {
      ++result.empty;
      continue;
    }
    if (!x.robust) ++result.thin;
    const bool extend = x.robust || !options.prune_thin;
    result.intersections.push_back(std::move(x));
    if (extend) {
      level.push_back({{i}, static_cast<int>(result.intersections.size()) - 1});
      kept[std::uint64_t{1} << i] = level.back().index;
    }
  }
  std::vector<CellBox> tray_box(n);
  for (const Intersection& x : result.intersections) tray_box[__builtin_ctzll(x.tray_bits)] = x.box;
  for (int k = 2; k <= max_order && level.size() >= 2; ++k) {
    std::vector<Node> next;
    std::unordered_map<std::uint64_t, int> next_kept;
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
        if (x.cell_count == 0) {
          ++result.empty;
          continue;
        }
        if (!x.robust) ++result.thin;
        const bool extend = x.robust || !options.prune_thin;
        result.intersections.push_back(std::move(x));
        if (extend) {
          next.push_back({std::move(members), static_cast<int>(result.intersections.size()) - 1});
          next_kept[bits] = next.back().index;
        }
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
      result.circles_s;
  if (result.max_order_found == 0) {
    result.status = IntersectionResult::Status::kNoRobust;
    result.message =
        "no tray region has an inscribed radius >= sigma = " + std::to_string(options.sigma) + " m";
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
