#include "baseplan/plan/stop_selection.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <set>

#include "baseplan/common/error.h"

namespace baseplan::plan {

namespace {

struct CoverSearch {
  std::vector<std::uint64_t> cand;        // tray bits of usable candidates
  std::vector<int> cand_index;            // their index in the caller's list
  std::vector<std::vector<int>> by_tray;  // usable candidates containing tray bit t (ascending)
  std::uint64_t all = 0;
  int max_size = 1;
  int bound = 0;           // phase 1: best found so far; phase 2: the stop budget (>= minimum)
  bool enumerate = false;  // phase 2
  int max_covers = 0;
  long nodes = 0;
  bool truncated = false;
  std::vector<int> current;
  std::vector<std::vector<int>> covers;

  void dfs(std::uint64_t covered) {
    ++nodes;
    if (covered == all) {
      const int count = static_cast<int>(current.size());
      if (!enumerate) {
        bound = std::min(bound, count);
      } else if (count <= bound) {
        if (static_cast<int>(covers.size()) >= max_covers) {
          truncated = true;
          return;
        }
        std::vector<int> c;
        for (int k : current) c.push_back(cand_index[k]);
        std::sort(c.begin(), c.end());
        covers.push_back(std::move(c));
      }
      return;
    }
    const int left = __builtin_popcountll(all & ~covered);
    const int lb = static_cast<int>(current.size()) + (left + max_size - 1) / max_size;
    if (enumerate ? lb > bound : lb >= bound) return;
    if (truncated) return;
    // Branch on the uncovered tray with the fewest usable candidates.
    int best_t = -1, best_n = std::numeric_limits<int>::max();
    for (int t = 0; t < 64; ++t) {
      if (!((all & ~covered) >> t & 1)) continue;
      int n = 0;
      for (int k : by_tray[t])
        if (!(cand[k] & covered)) ++n;
      if (n < best_n) {
        best_n = n;
        best_t = t;
      }
    }
    if (best_n == 0) return;
    for (int k : by_tray[best_t]) {
      if (cand[k] & covered) continue;
      current.push_back(k);
      dfs(covered | cand[k]);
      current.pop_back();
      if (truncated) return;
    }
  }
};

}  // namespace

std::string CoverOptions::validate() const {
  if (max_covers < 1) return "max_covers: expected >= 1";
  if (max_stops < 0) return "max_stops: expected >= 0, got " + std::to_string(max_stops);
  return {};
}

std::string StopSelectionOptions::validate() const {
  std::string e = cover.validate();
  if (!e.empty()) return "cover." + e;
  e = route.validate();
  if (!e.empty()) return "route." + e;
  return {};
}

CoverResult minimumExactCovers(const std::vector<std::vector<int>>& candidate_trays,
                               const std::vector<int>& target_trays, const CoverOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("minimumExactCovers: options." + err);
  if (target_trays.size() > 64)
    throw InputError::field("minimumExactCovers", "target_trays", "at most 64 trays",
                            std::to_string(target_trays.size()));
  std::map<int, int> bit_of;
  for (size_t i = 0; i < target_trays.size(); ++i)
    if (!bit_of.emplace(target_trays[i], static_cast<int>(i)).second)
      throw InputError::field("minimumExactCovers", "target_trays", "unique ids",
                              "duplicate " + std::to_string(target_trays[i]));
  CoverResult result;
  CoverSearch s;
  s.by_tray.assign(64, {});
  std::uint64_t coverable = 0;
  for (size_t i = 0; i < candidate_trays.size(); ++i) {
    std::uint64_t bits = 0;
    bool usable = !candidate_trays[i].empty();
    for (int id : candidate_trays[i]) {
      auto it = bit_of.find(id);
      if (it == bit_of.end()) {
        usable = false;
        break;
      }
      bits |= std::uint64_t{1} << it->second;
    }
    if (!usable) continue;
    const int k = static_cast<int>(s.cand.size());
    s.cand.push_back(bits);
    s.cand_index.push_back(static_cast<int>(i));
    s.max_size = std::max(s.max_size, __builtin_popcountll(bits));
    for (int t = 0; t < 64; ++t)
      if (bits >> t & 1) s.by_tray[t].push_back(k);
    coverable |= bits;
  }
  for (const auto& [id, bit] : bit_of)
    if (!(coverable >> bit & 1)) result.uncoverable_trays.push_back(id);
  s.all = coverable;
  if (coverable == 0) {
    result.status = CoverResult::Status::kNothingToCover;
    result.message = "no target tray is reached by any candidate";
    return result;
  }
  // Phase 1: the minimum (singletons always exist for a coverable tray? not necessarily: start from
  // the trivial upper bound "number of coverable trays + 1").
  s.bound = __builtin_popcountll(coverable) + 1;
  s.dfs(0);
  if (s.bound > __builtin_popcountll(coverable)) {
    // No exact cover (possible only when some tray is reached solely through conflicting sets).
    result.status = CoverResult::Status::kNothingToCover;
    result.message = "the candidates admit no exact cover of the coverable trays";
    result.nodes = s.nodes;
    return result;
  }
  result.min_stops = s.bound;
  s.bound = std::max(s.bound, options.max_stops);
  s.enumerate = true;
  s.max_covers = options.max_covers;
  s.dfs(0);
  std::sort(s.covers.begin(), s.covers.end());
  result.covers = std::move(s.covers);
  result.truncated = s.truncated;
  result.nodes = s.nodes;
  return result;
}

StopSelection selectStops(const std::vector<std::vector<int>>& candidate_trays,
                          const std::vector<Eigen::Vector2d>& candidate_positions,
                          const std::vector<int>& target_trays, const Eigen::Vector2d& start_Map,
                          const Eigen::Vector2d& goal_Map, const DistanceModel& distance,
                          const StopSelectionOptions& options,
                          const std::vector<double>& candidate_radii) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("selectStops: options." + err);
  if (candidate_positions.size() != candidate_trays.size())
    throw InputError::field("selectStops", "candidate_positions",
                            std::to_string(candidate_trays.size()) + " positions",
                            std::to_string(candidate_positions.size()));
  return selectStopsFromCovers(minimumExactCovers(candidate_trays, target_trays, options.cover),
                               candidate_positions, start_Map, goal_Map, distance, options.route,
                               options.objective, candidate_radii);
}

StopSelection selectStopsFromCovers(const CoverResult& covers,
                                    const std::vector<Eigen::Vector2d>& candidate_positions,
                                    const Eigen::Vector2d& start_Map,
                                    const Eigen::Vector2d& goal_Map, const DistanceModel& distance,
                                    const RouteOptions& route_options, StopObjective objective,
                                    const std::vector<double>& candidate_radii) {
  const std::string err = route_options.validate();
  if (!err.empty()) throw InputError("selectStopsFromCovers: options." + err);
  const bool robust = objective == StopObjective::kMostRobust;
  if (robust && candidate_radii.size() != candidate_positions.size())
    throw InputError::field("selectStopsFromCovers", "candidate_radii",
                            std::to_string(candidate_positions.size()) +
                                " radii (one per candidate, for the most_robust objective)",
                            std::to_string(candidate_radii.size()));
  StopSelection out;
  out.uncoverable_trays = covers.uncoverable_trays;
  out.min_stops = covers.min_stops;
  out.truncated = covers.truncated;
  out.nodes = covers.nodes;
  if (covers.status != CoverResult::Status::kOk) {
    out.status = StopSelection::Status::kNothingToCover;
    out.message = covers.message;
    return out;
  }
  // Distance matrix over start, the candidates used by some cover, goal.
  std::set<int> used_set;
  for (const auto& c : covers.covers) used_set.insert(c.begin(), c.end());
  for (int u : used_set)
    if (u < 0 || u >= static_cast<int>(candidate_positions.size()))
      throw InputError::field("selectStopsFromCovers", "candidate_positions",
                              "a position for every candidate index in the covers",
                              "index " + std::to_string(u));
  const std::vector<int> used(used_set.begin(), used_set.end());
  std::map<int, int> row_of;
  std::vector<Eigen::Vector2d> pts{start_Map};
  for (int u : used) {
    row_of[u] = static_cast<int>(pts.size());
    pts.push_back(candidate_positions[u]);
  }
  pts.push_back(goal_Map);
  const Eigen::MatrixXd D = distance.matrix(pts);
  const int goal_row = static_cast<int>(pts.size()) - 1;

  // Ranking: (kMostRobust: the highest mean radius first), then the fewest stops, then the
  // shortest route; ties to the earlier cover.
  double best_radius = -std::numeric_limits<double>::infinity();
  int best_stops = std::numeric_limits<int>::max();
  double best_length = std::numeric_limits<double>::infinity();
  // -1: ranks below the best whatever its route; 0: decided by the route; 1: ranks above.
  auto rank = [&](double radius, int m) {
    if (robust && radius > best_radius + 1e-9) return 1;
    if (robust && radius < best_radius - 1e-9) return -1;
    return m < best_stops ? 1 : (m > best_stops ? -1 : 0);
  };
  for (const auto& c : covers.covers) {
    const int m = static_cast<int>(c.size());
    double radius = 0;
    if (robust)
      for (int u : c) radius += candidate_radii[u] / m;
    const int r0 = rank(radius, m);
    if (r0 < 0) continue;
    std::vector<int> rows{0};
    for (int u : c) rows.push_back(row_of[u]);
    rows.push_back(goal_row);
    Eigen::MatrixXd d(m + 2, m + 2);
    for (int i = 0; i < m + 2; ++i)
      for (int j = 0; j < m + 2; ++j) d(i, j) = D(rows[i], rows[j]);
    Route r = orderStops(d, route_options);
    ++out.covers_evaluated;
    if (r.status != Route::Status::kOk) continue;
    if (r0 > 0 || r.length < best_length - 1e-9) {
      best_radius = radius;
      best_stops = m;
      best_length = r.length;
      out.mean_radius = robust ? radius : 0;
      out.route = r;
      out.stops.clear();
      for (int o : r.order) out.stops.push_back(c[o]);
    }
  }
  if (out.stops.empty() && out.min_stops > 0) {
    out.status = StopSelection::Status::kUnreachable;
    out.message =
        "every minimum-stop choice (or, with a stop budget, every choice) has a stop, the start or "
        "the goal unreachable on the floor";
  }
  return out;
}

const char* toString(CoverResult::Status status) {
  switch (status) {
    case CoverResult::Status::kOk:
      return "ok";
    case CoverResult::Status::kNothingToCover:
      return "nothing_to_cover";
  }
  return "?";
}

const char* toString(StopSelection::Status status) {
  switch (status) {
    case StopSelection::Status::kOk:
      return "ok";
    case StopSelection::Status::kNothingToCover:
      return "nothing_to_cover";
    case StopSelection::Status::kUnreachable:
      return "unreachable";
  }
  return "?";
}

}  // namespace baseplan::plan
