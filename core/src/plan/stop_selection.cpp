#include "baseplan/plan/stop_selection.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "baseplan/common/error.h"
#include "baseplan/plan/intersections.h"
#include "infinity.h"

namespace baseplan::plan {

namespace {

constexpr double kTie = 1e-9;

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Exact cover search over the usable candidates, which are numbered k = 0..K-1 in search order
// (the caller's index order, or the canonical order of selectStops).
class CoverSearch {
 public:
  std::vector<std::uint64_t> bits;  // tray bits of candidate k
  std::vector<int> cand_index;      // caller's index of candidate k
  std::vector<int> tray_order;      // tray bits in the order ties between branch trays are broken
  std::vector<std::vector<int>> by_tray;  // candidates k holding tray bit t, ascending k
  std::uint64_t all = 0;                  // the coverable trays
  int max_size = 1;
  long nodes = 0;

  void add(std::uint64_t b, int index) {
    const int k = static_cast<int>(bits.size());
    bits.push_back(b);
    cand_index.push_back(index);
    max_size = std::max(max_size, __builtin_popcountll(b));
    for (int t = 0; t < 64; ++t)
      if (b >> t & 1) by_tray[t].push_back(k);
    all |= b;
  }

  int lowerBound(std::uint64_t covered, int count) const {
    const int left = __builtin_popcountll(all & ~covered);
    return count + (left + max_size - 1) / max_size;
  }

  // Phase 1: the fewest candidates of an exact cover; > popcount(all) when there is none.
  int minimum() {
    bound_ = __builtin_popcountll(all) + 1;
    enumerate_ = false;
    dfs(0);
    return bound_;
  }

  // Phase 2: every exact cover with at most max_count candidates, in search order, unless
  // prune(current) cuts a partial cover first; visit(cover) returning false ends the search.
  void enumerate(int max_count, const std::function<bool(const std::vector<int>&)>& prune,
                 const std::function<bool(const std::vector<int>&)>& visit) {
    bound_ = max_count;
    enumerate_ = true;
    stop_ = false;
    prune_ = &prune;
    visit_ = &visit;
    current_.clear();
    dfs(0);
  }
  bool stopped() const { return stop_; }

 private:
  int bound_ = 0;
  bool enumerate_ = false, stop_ = false;
  const std::function<bool(const std::vector<int>&)>* prune_ = nullptr;
  const std::function<bool(const std::vector<int>&)>* visit_ = nullptr;
  std::vector<int> current_;

  void dfs(std::uint64_t covered) {
    ++nodes;
    const int count = static_cast<int>(current_.size());
    if (covered == all) {
      if (!enumerate_)
        bound_ = std::min(bound_, count);
      else if (count <= bound_ && !(*visit_)(current_))
        stop_ = true;
      return;
    }
    const int lb = lowerBound(covered, count);
    if (enumerate_ ? lb > bound_ : lb >= bound_) return;
    if (enumerate_ && count > 0 && (*prune_)(current_)) return;
    // Branch on the uncovered tray with the fewest usable candidates (ties: tray_order).
    int best_t = -1, best_n = std::numeric_limits<int>::max();
    for (int t : tray_order) {
      if (!((all & ~covered) >> t & 1)) continue;
      int n = 0;
      for (int k : by_tray[t])
        if (!(bits[k] & covered)) ++n;
      if (n < best_n) {
        best_n = n;
        best_t = t;
      }
    }
    if (best_n == 0) return;
    for (int k : by_tray[best_t]) {
      if (bits[k] & covered) continue;
      current_.push_back(k);
      dfs(covered | bits[k]);
      current_.pop_back();
      if (stop_) return;
    }
  }
};

// Builds the search over the usable candidates (every tray a target), in `order` (a permutation of
// the caller's candidate indices; empty: index order); `canonical` orders the trays by their
// candidates' ranks instead of by bit.
struct Prepared {
  CoverSearch search;
  std::map<int, int> bit_of;  // target tray id -> bit
  std::vector<int> uncoverable;
};

Prepared prepare(const std::vector<std::vector<int>>& candidate_trays,
                 const std::vector<int>& target_trays, const std::vector<int>& order,
                 bool canonical, const char* what) {
  if (target_trays.size() > static_cast<std::size_t>(kMaxPlanTrays))
    throw InputError::field(what, "target_trays",
                            "at most " + std::to_string(kMaxPlanTrays) + " trays",
                            std::to_string(target_trays.size()));
  Prepared p;
  for (size_t i = 0; i < target_trays.size(); ++i)
    if (!p.bit_of.emplace(target_trays[i], static_cast<int>(i)).second)
      throw InputError::field(what, "target_trays", "unique ids",
                              "duplicate " + std::to_string(target_trays[i]));
  p.search.by_tray.assign(64, {});
  std::vector<int> idx = order;
  if (idx.empty()) {
    idx.resize(candidate_trays.size());
    std::iota(idx.begin(), idx.end(), 0);
  }
  for (int i : idx) {
    std::uint64_t b = 0;
    bool usable = !candidate_trays[i].empty();
    for (int id : candidate_trays[i]) {
      auto it = p.bit_of.find(id);
      if (it == p.bit_of.end()) {
        usable = false;
        break;
      }
      b |= std::uint64_t{1} << it->second;
    }
    if (usable) p.search.add(b, i);
  }
  for (const auto& [id, bit] : p.bit_of)
    if (!(p.search.all >> bit & 1)) p.uncoverable.push_back(id);
  // Tray order: by the (sorted) search ranks of the candidates holding the tray, then by bit (for
  // index order that is the bit order itself; for the canonical order only trays with identical
  // candidate lists remain tied, and those are interchangeable).
  std::vector<int> trays;
  for (int t = 0; t < 64; ++t)
    if (p.search.all >> t & 1) trays.push_back(t);
  if (canonical)
    std::stable_sort(trays.begin(), trays.end(), [&](int a, int b) {
      return p.search.by_tray[a] < p.search.by_tray[b];
    });
  p.search.tray_order = trays;
  return p;
}

// A cover as the sorted search ranks of its candidates (the canonical comparison of covers).
std::vector<int> rankKey(std::vector<int> cover_k) {
  std::sort(cover_k.begin(), cover_k.end());
  return cover_k;
}

}  // namespace

const char* toString(StopObjective o) {
  switch (o) {
    case StopObjective::kShortestRoute:
      return "fewest_stops";
    case StopObjective::kMostRobust:
      return "most_robust";
    case StopObjective::kExpectedTime:
      return "expected_time";
  }
  return "?";
}

StopObjective parseStopObjective(const std::string& text) {
  std::string t = text;
  for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "fewest_stops") return StopObjective::kShortestRoute;
  if (t == "most_robust") return StopObjective::kMostRobust;
  if (t == "expected_time") return StopObjective::kExpectedTime;
  throw InputError::field("parseStopObjective", "objective",
                          "fewest_stops, most_robust or expected_time", text);
}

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
  e = time.validate();
  if (!e.empty()) return "time." + e;
  if (!(plan_p_min >= 0 && plan_p_min <= 1))
    return "plan_p_min: expected a probability in [0, 1], got " + std::to_string(plan_p_min);
  return {};
}

CoverResult minimumExactCovers(const std::vector<std::vector<int>>& candidate_trays,
                               const std::vector<int>& target_trays, const CoverOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("minimumExactCovers: options." + err);
  Prepared p = prepare(candidate_trays, target_trays, {}, false, "minimumExactCovers");
  CoverSearch& s = p.search;
  CoverResult result;
  result.uncoverable_trays = p.uncoverable;
  if (s.all == 0) {
    result.status = CoverResult::Status::kNothingToCover;
    result.message = "no target tray is reached by any candidate";
    return result;
  }
  const int m = s.minimum();
  if (m > __builtin_popcountll(s.all)) {
    // No exact cover (possible only when some tray is reached solely through conflicting sets).
    result.status = CoverResult::Status::kNothingToCover;
    result.message = "the candidates admit no exact cover of the coverable trays";
    result.nodes = s.nodes;
    return result;
  }
  result.min_stops = m;
  const std::function<bool(const std::vector<int>&)> no_prune = [](const std::vector<int>&) {
    return false;
  };
  const std::function<bool(const std::vector<int>&)> collect = [&](const std::vector<int>& cur) {
    if (static_cast<int>(result.covers.size()) >= options.max_covers) {
      result.truncated = true;
      return false;
    }
    std::vector<int> c;
    for (int k : cur) c.push_back(s.cand_index[k]);
    std::sort(c.begin(), c.end());
    result.covers.push_back(std::move(c));
    return true;
  };
  s.enumerate(std::max(m, options.max_stops), no_prune, collect);
  std::sort(result.covers.begin(), result.covers.end());
  result.nodes = s.nodes;
  return result;
}

StopSelection selectStops(const StopCandidates& c, const std::vector<int>& target_trays,
                          const Eigen::Vector2d& start_Map, const Eigen::Vector2d& goal_Map,
                          const DistanceModel& distance, const StopSelectionOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("selectStops: options." + err);
  const size_t n = c.trays.size();
  if (c.positions.size() != n)
    throw InputError::field("selectStops", "candidates.positions", std::to_string(n) + " positions",
                            std::to_string(c.positions.size()));
  const bool robust = options.objective == StopObjective::kMostRobust;
  const bool timed = options.objective == StopObjective::kExpectedTime;
  if (c.radii.size() != n && (robust || !c.radii.empty()))
    throw InputError::field("selectStops", "candidates.radii",
                            std::to_string(n) + " radii (one per candidate" +
                                (robust ? ", for the most_robust objective)" : ")"),
                            std::to_string(c.radii.size()));
  const bool has_p = !c.p_success.empty();
  if (c.p_success.size() != n && (timed || options.plan_p_min > 0 || has_p))
    throw InputError::field("selectStops", "candidates.p_success",
                            std::to_string(n) +
                                " probabilities (one per candidate, for the expected_time "
                                "objective and the whole-plan target)",
                            std::to_string(c.p_success.size()));
  for (size_t i = 0; i < c.p_success.size(); ++i)
    if (!(c.p_success[i] >= 0 && c.p_success[i] <= 1))
      throw InputError::field("selectStops", "candidates.p_success[" + std::to_string(i) + "]",
                              "a probability in [0, 1]", std::to_string(c.p_success[i]));

  for (size_t i = 0; i < n; ++i)
    if (!c.positions[i].allFinite())
      throw InputError::field("selectStops", "candidates.positions[" + std::to_string(i) + "]",
                              "a finite Map position", "a NaN or infinite value");
  // Canonical order of the candidates (see the header).
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](int i) {
    return std::make_tuple(c.positions[i].x(), c.positions[i].y(),
                           -static_cast<int>(c.trays[i].size()), has_p ? -c.p_success[i] : 0.0,
                           c.radii.empty() ? 0.0 : -c.radii[i]);
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  Prepared prep = prepare(c.trays, target_trays, order, true, "selectStops");
  CoverSearch& s = prep.search;

  StopSelection out;
  out.uncoverable_trays = prep.uncoverable;
  const auto t_begin = std::chrono::steady_clock::now();
  if (s.all == 0) {
    out.status = StopSelection::Status::kNothingToCover;
    out.message = "no target tray is reached by any candidate";
    out.cover_s = since(t_begin);
    return out;
  }
  const int coverable = __builtin_popcountll(s.all);
  const int m = s.minimum();
  if (m > coverable) {
    out.status = StopSelection::Status::kNothingToCover;
    out.message = "the candidates admit no exact cover of the coverable trays";
    out.nodes = s.nodes;
    out.cover_s = since(t_begin);
    return out;
  }
  out.min_stops = m;
  const int K = static_cast<int>(s.bits.size());
  auto pOf = [&](int k) { return has_p ? c.p_success[s.cand_index[k]] : 1.0; };

  // Distance rows: 0 start, 1 + k candidate k (filled for the candidates that are needed), K + 1
  // goal.
  double route_time = 0;
  Eigen::MatrixXd D;
  std::vector<int> row_of(K, -1);
  auto computeDistances = [&](const std::vector<char>& needed) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<Eigen::Vector2d> pts{start_Map};
    for (int k = 0; k < K; ++k)
      if (needed[k]) {
        row_of[k] = static_cast<int>(pts.size());
        pts.push_back(c.positions[s.cand_index[k]]);
      }
    pts.push_back(goal_Map);
    D = distance.matrix(pts);
    route_time += since(t0);
  };
  auto routeOf = [&](const std::vector<int>& cover_k) {
    const auto t0 = std::chrono::steady_clock::now();
    const int mm = static_cast<int>(cover_k.size());
    std::vector<int> rows{0};
    for (int k : cover_k) rows.push_back(row_of[k]);
    rows.push_back(static_cast<int>(D.rows()) - 1);
    Eigen::MatrixXd d(mm + 2, mm + 2);
    for (int i = 0; i < mm + 2; ++i)
      for (int j = 0; j < mm + 2; ++j) d(i, j) = D(rows[i], rows[j]);
    Route r = orderStops(d, options.route);
    route_time += since(t0);
    ++out.covers_evaluated;
    return r;
  };

  // The best cover so far (search ranks, canonical order) and its route.
  std::vector<int> best_cover;
  Route best_route;
  bool found = false;
  auto product = [&](const std::vector<int>& cover_k) {
    double p = 1;
    for (int k : cover_k) p *= pOf(k);
    return p;
  };

  // One search; returns whether the bound cut it.
  auto run = [&](double target) {
    found = false;
    best_cover.clear();
    bool truncated = false;
    int routed = 0;
    const std::function<bool(const std::vector<int>&)> target_prune =
        [&](const std::vector<int>& cur) { return target > 0 && product(cur) < target; };
    if (!timed) {
      // Collect the covers (by stop count for kShortestRoute with a target), then rank them.
      const int budget = std::max(m, options.cover.max_stops);
      std::vector<std::pair<int, int>> counts;  // [lo, hi] stop counts per round
      if (robust)
        counts.push_back({m, budget});
      else if (target > 0)
        for (int k = m; k <= (options.cover.max_stops > 0 ? budget : coverable); ++k)
          counts.push_back({k, k});
      else
        counts.push_back({m, budget});
      int collected = 0;
      for (const auto& [lo, hi] : counts) {
        std::vector<std::vector<int>> covers;
        const std::function<bool(const std::vector<int>&)> collect =
            [&](const std::vector<int>& cur) {
              if (static_cast<int>(cur.size()) < lo) return true;
              if (target > 0 && product(cur) < target) return true;
              if (collected >= options.cover.max_covers) {
                truncated = true;
                return false;
              }
              ++collected;
              covers.push_back(rankKey(cur));
              return true;
            };
        s.enumerate(hi, target_prune, collect);
        if (covers.empty()) {
          if (truncated) break;
          continue;
        }
        std::sort(covers.begin(), covers.end());
        std::vector<char> needed(K, 0);
        for (const auto& cv : covers)
          for (int k : cv) needed[k] = 1;
        computeDistances(needed);
        // Ranking: (kMostRobust: the highest mean radius first), then the fewest stops, then the
        // shortest route; ties to the earlier cover.
        double best_radius = -kInf, best_length = kInf;
        int best_stops = std::numeric_limits<int>::max();
        for (const auto& cv : covers) {
          const int mm = static_cast<int>(cv.size());
          double radius = 0;
          if (robust)
            for (int k : cv) radius += c.radii[s.cand_index[k]] / mm;
          int r0;
          if (robust && radius > best_radius + kTie)
            r0 = 1;
          else if (robust && radius < best_radius - kTie)
            r0 = -1;
          else
            r0 = mm < best_stops ? 1 : (mm > best_stops ? -1 : 0);
          if (r0 < 0) continue;
          Route r = routeOf(cv);
          if (r.status != Route::Status::kOk) continue;
          if (r0 > 0 || r.length < best_length - kTie) {
            best_radius = radius;
            best_stops = mm;
            best_length = r.length;
            best_cover = cv;
            best_route = r;
            found = true;
          }
        }
        if (found || truncated) break;
      }
      return truncated;
    }
    // kExpectedTime: branch and bound over every cover within the budget.
    const int budget = options.cover.max_stops > 0 ? std::max(m, options.cover.max_stops)
                                                   : coverable;
    std::vector<double> stop_cost(K);
    for (int k = 0; k < K; ++k) stop_cost[k] = stopTime(pOf(k), options.time);
    std::vector<double> tray_lb(64, kInf);  // cheapest per-tray share of a candidate holding it
    for (int k = 0; k < K; ++k) {
      const double share = stop_cost[k] / __builtin_popcountll(s.bits[k]);
      for (int t = 0; t < 64; ++t)
        if (s.bits[k] >> t & 1) tray_lb[t] = std::min(tray_lb[t], share);
    }
    computeDistances(std::vector<char>(K, 1));
    double best_T = kInf;
    const std::function<bool(const std::vector<int>&)> prune = [&](const std::vector<int>& cur) {
      if (target > 0 && product(cur) < target) return true;
      double lb = 0;
      std::uint64_t covered = 0;
      for (int k : cur) {
        lb += stop_cost[k];
        covered |= s.bits[k];
      }
      for (int t = 0; t < 64; ++t)
        if ((s.all & ~covered) >> t & 1) lb += tray_lb[t];
      return lb > best_T + kTie;
    };
    const std::function<bool(const std::vector<int>&)> visit = [&](const std::vector<int>& cur) {
      if (target > 0 && product(cur) < target) return true;
      double stops = 0;
      for (int k : cur) stops += stop_cost[k];
      if (stops > best_T + kTie) return true;
      if (routed >= options.cover.max_covers) {
        truncated = true;
        return false;
      }
      ++routed;
      const std::vector<int> cv = rankKey(cur);
      Route r = routeOf(cv);
      if (r.status != Route::Status::kOk) return true;
      const double T = r.length / options.time.base_speed + stops;
      if (T < best_T - kTie || (T <= best_T + kTie && cv < best_cover)) {
        best_T = std::min(best_T, T);
        best_cover = cv;
        best_route = r;
        found = true;
      }
      return true;
    };
    s.enumerate(budget, prune, visit);
    return truncated;
  };

  out.truncated = run(options.plan_p_min);
  if (!found && options.plan_p_min > 0) {
    out.target_met = false;
    const bool cut = out.truncated;
    out.truncated = run(0.0) || cut;
    if (found)
      out.message = std::string("no cover ") + (cut ? "found within the search bound " : "") +
                    "meets the whole-plan target P >= " + std::to_string(options.plan_p_min) +
                    "; planned without it (P = " + std::to_string(product(best_cover)) + ")";
  }
  out.nodes = s.nodes;
  out.route_s = route_time;
  out.cover_s = since(t_begin) - route_time;
  if (!found) {
    out.status = StopSelection::Status::kUnreachable;
    out.message =
        out.truncated
            ? "no cover found within the search bound (max_covers) has every stop, the start and "
              "the goal reachable on the floor"
            : "every candidate choice has a stop, the start or the goal unreachable on the floor";
    return out;
  }
  out.route = best_route;
  std::vector<double> ps;
  for (int o : best_route.order) {
    const int k = best_cover[o];
    out.stops.push_back(s.cand_index[k]);
    ps.push_back(pOf(k));
    if (robust) out.mean_radius += c.radii[s.cand_index[k]] / best_cover.size();
  }
  if (has_p) {
    out.success = 1;
    for (double p : ps) out.success *= p;
    out.expected_time = expectedTime(best_route.length, ps, options.time);
  } else {
    out.expected_time = expectedTime(best_route.length, std::vector<double>(ps.size(), 1.0),
                                     options.time);
  }
  return out;
}

StopSelection selectStops(const std::vector<std::vector<int>>& candidate_trays,
                          const std::vector<Eigen::Vector2d>& candidate_positions,
                          const std::vector<int>& target_trays, const Eigen::Vector2d& start_Map,
                          const Eigen::Vector2d& goal_Map, const DistanceModel& distance,
                          const StopSelectionOptions& options,
                          const std::vector<double>& candidate_radii) {
  StopCandidates c;
  c.trays = candidate_trays;
  c.positions = candidate_positions;
  c.radii = candidate_radii;
  return selectStops(c, target_trays, start_Map, goal_Map, distance, options);
}

StopSelection selectStopsFromCovers(const CoverResult& covers,
                                    const std::vector<Eigen::Vector2d>& candidate_positions,
                                    const Eigen::Vector2d& start_Map,
                                    const Eigen::Vector2d& goal_Map, const DistanceModel& distance,
                                    const RouteOptions& route_options, StopObjective objective,
                                    const std::vector<double>& candidate_radii) {
  const std::string err = route_options.validate();
  if (!err.empty()) throw InputError("selectStopsFromCovers: options." + err);
  if (objective == StopObjective::kExpectedTime)
    throw InputError::field("selectStopsFromCovers", "objective",
                            "fewest_stops or most_robust (expected_time needs selectStops)",
                            toString(objective));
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

  double best_radius = -kInf;
  int best_stops = std::numeric_limits<int>::max();
  double best_length = kInf;
  auto rank = [&](double radius, int m) {
    if (robust && radius > best_radius + kTie) return 1;
    if (robust && radius < best_radius - kTie) return -1;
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
    if (r0 > 0 || r.length < best_length - kTie) {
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
