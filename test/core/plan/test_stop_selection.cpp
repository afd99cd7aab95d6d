#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "baseplan/common/error.h"
#include "baseplan/plan/stop_selection.h"

namespace baseplan::plan {
namespace {

// All set partitions of {0..n-1} (restricted growth strings).
void partitions(int n, const std::function<void(const std::vector<std::vector<int>>&)>& f) {
  std::vector<int> a(n, 0);
  std::function<void(int, int)> rec = [&](int i, int m) {
    if (i == n) {
      std::vector<std::vector<int>> blocks(m);
      for (int k = 0; k < n; ++k) blocks[a[k]].push_back(k);
      f(blocks);
      return;
    }
    for (int b = 0; b <= m; ++b) {
      a[i] = b;
      rec(i + 1, std::max(m, b + 1));
    }
  };
  rec(0, 0);
}

double bruteRoute(const std::vector<Eigen::Vector2d>& stops, const Eigen::Vector2d& s,
                  const Eigen::Vector2d& g) {
  std::vector<int> perm(stops.size());
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e18;
  do {
    double len = 0;
    Eigen::Vector2d cur = s;
    for (int k : perm) {
      len += (stops[k] - cur).norm();
      cur = stops[k];
    }
    len += (g - cur).norm();
    best = std::min(best, len);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

// A random instance: n target trays (sometimes one uncoverable), every other tray a candidate
// alone, random groups, one candidate holding a non-target tray; random positions and radii.
struct RandomInstance {
  int n = 0;
  std::vector<int> ids, coverable;
  int missing = -1;
  std::vector<std::vector<int>> cand;
  std::vector<Eigen::Vector2d> pos;
  std::vector<double> radius;
  std::vector<double> p;  // success probability per candidate
  Eigen::Vector2d start, goal;

  StopCandidates candidates() const { return {cand, pos, radius, p}; }

  RandomInstance(int trial, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0, 4), r(0.1, 0.3);
    n = 3 + trial % 5;  // 3..7 trays (Bell(7) = 877 partitions)
    for (int i = 0; i < n; ++i) ids.push_back(100 + 3 * i);
    missing = trial % 3 == 0 ? static_cast<int>(rng() % n) : -1;
    for (int i = 0; i < n; ++i)
      if (i != missing) {
        cand.push_back({ids[i]});
        pos.emplace_back(u(rng), u(rng));
        coverable.push_back(ids[i]);
      }
    std::set<std::vector<int>> groups;
    for (int k = 0; k < 2 * n; ++k) {
      std::vector<int> g;
      for (int i = 0; i < n; ++i)
        if (i != missing && rng() % 3 == 0) g.push_back(ids[i]);
      if (g.size() >= 2 && groups.insert(g).second) {
        cand.push_back(g);
        pos.emplace_back(u(rng), u(rng));
      }
    }
    cand.push_back({ids[0], 999});  // holds a non-target tray: must never be used
    pos.emplace_back(0, 0);
    std::uniform_real_distribution<double> up(0.55, 1.0);
    for (size_t c = 0; c < cand.size(); ++c) {
      radius.push_back(r(rng));
      p.push_back(up(rng));
    }
    start = {u(rng), u(rng)};
    goal = {u(rng), u(rng)};
  }

  // Calls f(candidate indices, route length) for every partition of the coverable trays whose
  // every block is a candidate.
  void forEachCover(const std::function<void(const std::vector<int>&, double)>& f) const {
    std::map<std::vector<int>, int> cand_of;
    for (size_t c = 0; c < cand.size(); ++c) cand_of[cand[c]] = static_cast<int>(c);
    partitions(static_cast<int>(coverable.size()),
               [&](const std::vector<std::vector<int>>& blocks) {
                 std::vector<int> used;
                 std::vector<Eigen::Vector2d> stops;
                 for (const auto& b : blocks) {
                   std::vector<int> t;
                   for (int k : b) t.push_back(coverable[k]);
                   auto it = cand_of.find(t);
                   if (it == cand_of.end()) return;
                   used.push_back(it->second);
                   stops.push_back(pos[it->second]);
                 }
                 f(used, bruteRoute(stops, start, goal));
               });
  }

  // The stops form an exact cover of the coverable trays.
  std::vector<int> covered(const std::vector<int>& stops) const {
    std::vector<int> c;
    for (int k : stops) c.insert(c.end(), cand[k].begin(), cand[k].end());
    std::sort(c.begin(), c.end());
    return c;
  }
};

TEST(StopSelection, MatchesBruteForceOverAllPartitions) {
  std::mt19937 rng(17);
  const StraightLineDistance dist;
  for (int trial = 0; trial < 25; ++trial) {
    const RandomInstance x(trial, rng);
    int best_m = 1 << 30;
    double best_len = 1e18;
    x.forEachCover([&](const std::vector<int>& used, double len) {
      const int m = static_cast<int>(used.size());
      if (m < best_m || (m == best_m && len < best_len)) {
        best_m = m;
        best_len = len;
      }
    });
    const StopSelection s = selectStops(x.cand, x.pos, x.ids, x.start, x.goal, dist);
    ASSERT_EQ(s.status, StopSelection::Status::kOk);
    EXPECT_EQ(s.min_stops, best_m) << "trial " << trial;
    EXPECT_EQ(static_cast<int>(s.stops.size()), best_m);
    EXPECT_NEAR(s.route.length, best_len, 1e-9) << "trial " << trial;
    EXPECT_EQ(x.covered(s.stops), x.coverable);
    if (x.missing >= 0) {
      EXPECT_EQ(s.uncoverable_trays, std::vector<int>{x.ids[x.missing]});
    } else {
      EXPECT_TRUE(s.uncoverable_trays.empty());
    }
    // A stop budget does not change the shortest-route objective: still the fewest stops.
    StopSelectionOptions budget;
    budget.cover.max_stops = best_m + 2;
    const StopSelection b = selectStops(x.cand, x.pos, x.ids, x.start, x.goal, dist, budget);
    EXPECT_EQ(b.stops.size(), s.stops.size()) << "trial " << trial;
    EXPECT_NEAR(b.route.length, s.route.length, 1e-9) << "trial " << trial;
  }
}

TEST(StopSelection, MostRobustWithinABudgetMatchesBruteForce) {
  // Highest mean radius among the covers with at most `budget` stops, then the fewest stops, then
  // the shortest route: against every partition.
  std::mt19937 rng(29);
  const StraightLineDistance dist;
  int more_stops = 0;  // trials where the most robust cover has more than the fewest stops
  for (int trial = 0; trial < 25; ++trial) {
    const RandomInstance x(trial, rng);
    int min_m = 1 << 30;
    x.forEachCover([&](const std::vector<int>& used, double) {
      min_m = std::min(min_m, static_cast<int>(used.size()));
    });
    const int budget = min_m + trial % 3;  // the minimum, or one or two more
    double best_r = -1, best_len = 1e18;
    int best_m = 1 << 30;
    x.forEachCover([&](const std::vector<int>& used, double len) {
      const int m = static_cast<int>(used.size());
      if (m > budget) return;
      double r = 0;
      for (int c : used) r += x.radius[c] / m;
      const bool better =
          r > best_r + 1e-9 ||
          (r >= best_r - 1e-9 && (m < best_m || (m == best_m && len < best_len - 1e-9)));
      if (better) best_r = r, best_m = m, best_len = len;
    });
    StopSelectionOptions o;
    o.objective = StopObjective::kMostRobust;
    o.cover.max_stops = budget;
    const StopSelection s = selectStops(x.cand, x.pos, x.ids, x.start, x.goal, dist, o, x.radius);
    ASSERT_EQ(s.status, StopSelection::Status::kOk) << s.message;
    EXPECT_EQ(s.min_stops, min_m) << "trial " << trial;
    EXPECT_EQ(static_cast<int>(s.stops.size()), best_m) << "trial " << trial;
    EXPECT_NEAR(s.mean_radius, best_r, 1e-9) << "trial " << trial;
    EXPECT_NEAR(s.route.length, best_len, 1e-9) << "trial " << trial;
    EXPECT_LE(static_cast<int>(s.stops.size()), budget);
    EXPECT_EQ(x.covered(s.stops), x.coverable);
    more_stops += best_m > min_m ? 1 : 0;
  }
  EXPECT_GT(more_stops, 0);  // the budget was used, so the objectives really differ
  // Without radii the most robust objective cannot rank: a clear error.
  StopSelectionOptions o;
  o.objective = StopObjective::kMostRobust;
  EXPECT_THROW(selectStops({{1}}, {{0, 0}}, {1}, {0, 0}, {1, 1}, dist, o), InputError);
  o.cover.max_stops = -1;
  EXPECT_THROW(selectStops({{1}}, {{0, 0}}, {1}, {0, 0}, {1, 1}, dist, o, {0.2}), InputError);
}

TEST(StopSelection, PaperFigurePathPlanningExample) {
  // Paper Fig. "path planning": 5 trays in a row; robust: the 5 singles and the 4 neighbouring
  // pairs (the triple 1-2-3 is thin and thus not a candidate). Minimum: 3 stops.
  std::vector<std::vector<int>> cand{{1}, {2}, {3}, {4}, {5}, {1, 2}, {2, 3}, {3, 4}, {4, 5}};
  std::vector<Eigen::Vector2d> pos;
  for (const auto& c : cand) {
    double x = 0;
    for (int t : c) x += t;
    pos.emplace_back(x / c.size(), 0.0);
  }
  const CoverResult covers = minimumExactCovers(cand, {1, 2, 3, 4, 5});
  EXPECT_EQ(covers.min_stops, 3);
  // {12,34,5}, {12,3,45}, {1,23,45}.
  EXPECT_EQ(covers.covers.size(), 3u);
  const StopSelection s =
      selectStops(cand, pos, {1, 2, 3, 4, 5}, {0, -1}, {6, -1}, StraightLineDistance());
  EXPECT_EQ(s.min_stops, 3);
  EXPECT_EQ(s.covers_evaluated, 3);
}

TEST(StopSelection, NothingToCoverAndBadInput) {
  const CoverResult r = minimumExactCovers({{7}}, {1, 2});
  EXPECT_EQ(r.status, CoverResult::Status::kNothingToCover);
  EXPECT_EQ(r.uncoverable_trays, (std::vector<int>{1, 2}));
  EXPECT_THROW(minimumExactCovers({{1}}, {1, 1}), InputError);
  EXPECT_THROW(selectStops({{1}}, {}, {1}, {0, 0}, {1, 1}, StraightLineDistance()), InputError);
  CoverOptions o;
  o.max_covers = 2;
  const CoverResult t =
      minimumExactCovers({{1}, {2}, {3}, {1, 2}, {2, 3}, {1, 3}, {1, 2, 3}}, {1, 2, 3}, o);
  EXPECT_EQ(t.min_stops, 1);
  EXPECT_EQ(t.covers.size(), 1u);
  EXPECT_FALSE(t.truncated);
  const CoverResult many = minimumExactCovers(
      {{1}, {2}, {3}, {4}, {1, 2}, {3, 4}, {1, 3}, {2, 4}, {1, 4}, {2, 3}}, {1, 2, 3, 4}, o);
  EXPECT_EQ(many.min_stops, 2);
  EXPECT_EQ(many.covers.size(), 2u);
  EXPECT_TRUE(many.truncated);
}

TEST(StopSelection, ExpectedTimeMatchesBruteForceOverAllCoversAndOrders) {
  // T = route / v + sum (overhead + (1 - P) recovery) over every partition and every order.
  std::mt19937 rng(41);
  const StraightLineDistance dist;
  StopSelectionOptions o;
  o.objective = StopObjective::kExpectedTime;
  o.time.base_speed = 0.5;
  o.time.stop_overhead = 4.0;
  o.time.recovery_time = 30.0;
  int more_stops = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const RandomInstance x(trial, rng);
    double best = 1e18;
    int best_m = 0, min_m = 1 << 30;
    x.forEachCover([&](const std::vector<int>& used, double len) {
      double t = len / o.time.base_speed;
      for (int c : used) t += o.time.stop_overhead + (1 - x.p[c]) * o.time.recovery_time;
      min_m = std::min(min_m, static_cast<int>(used.size()));
      if (t < best - 1e-9) best = t, best_m = static_cast<int>(used.size());
    });
    const StopSelection s = selectStops(x.candidates(), x.ids, x.start, x.goal, dist, o);
    ASSERT_EQ(s.status, StopSelection::Status::kOk) << s.message;
    EXPECT_NEAR(s.expected_time.total(), best, 1e-9) << "trial " << trial;
    EXPECT_EQ(static_cast<int>(s.stops.size()), best_m) << "trial " << trial;
    EXPECT_EQ(x.covered(s.stops), x.coverable);
    EXPECT_FALSE(s.truncated);
    double prod = 1;
    for (int c : s.stops) prod *= x.p[c];
    EXPECT_NEAR(s.success, prod, 1e-12);
    more_stops += best_m > min_m;
  }
  EXPECT_GT(more_stops, 0);  // not only minimum-stop covers win
  // Without P the objective cannot rank.
  EXPECT_THROW(selectStops(StopCandidates{{{1}}, {{0, 0}}, {}, {}}, {1}, {0, 0}, {1, 1}, dist, o),
               InputError);
}

TEST(StopSelection, WholePlanTargetMatchesBruteForce) {
  // Fewest stops among the covers whose product of P reaches the target, then the shortest route;
  // when none does, the plain choice, flagged.
  std::mt19937 rng(43);
  const StraightLineDistance dist;
  int met = 0, unmet = 0, grew = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const RandomInstance x(trial, rng);
    StopSelectionOptions o;
    o.plan_p_min = 0.2 + 0.025 * trial;
    int best_m = 1 << 30, min_m = 1 << 30;
    double best_len = 1e18;
    x.forEachCover([&](const std::vector<int>& used, double len) {
      const int m = static_cast<int>(used.size());
      min_m = std::min(min_m, m);
      double prod = 1;
      for (int c : used) prod *= x.p[c];
      if (prod < o.plan_p_min) return;
      if (m < best_m || (m == best_m && len < best_len - 1e-9)) best_m = m, best_len = len;
    });
    const StopSelection s = selectStops(x.candidates(), x.ids, x.start, x.goal, dist, o);
    ASSERT_EQ(s.status, StopSelection::Status::kOk) << s.message;
    if (best_m < (1 << 30)) {
      EXPECT_TRUE(s.target_met) << "trial " << trial;
      EXPECT_EQ(static_cast<int>(s.stops.size()), best_m) << "trial " << trial;
      EXPECT_NEAR(s.route.length, best_len, 1e-9) << "trial " << trial;
      EXPECT_GE(s.success, o.plan_p_min);
      ++met;
      grew += best_m > min_m;
    } else {
      EXPECT_FALSE(s.target_met) << "trial " << trial;
      EXPECT_EQ(static_cast<int>(s.stops.size()), min_m);
      EXPECT_NE(s.message.find("whole-plan target"), std::string::npos);
      ++unmet;
    }
  }
  EXPECT_GT(met, 0);
  EXPECT_GT(unmet, 0);
  EXPECT_GT(grew, 0);  // the target made some plans take more than the fewest stops
}

// 16 trays in a row 0.5 m apart, every single tray and every pair usable (a pair stops midway).
struct EveryPair {
  std::vector<int> ids;
  StopCandidates c;
  explicit EveryPair(int n) {
    for (int i = 0; i < n; ++i) {
      ids.push_back(i);
      c.trays.push_back({i});
      c.positions.emplace_back(0.5 * i, 0.0);
    }
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        c.trays.push_back({i, j});
        c.positions.emplace_back(0.25 * (i + j), -0.2);
      }
  }
  // The same problem with tray ids relabelled by `perm` and candidates listed in shuffled order.
  EveryPair relabelled(const std::vector<int>& perm, std::mt19937& rng) const {
    EveryPair r = *this;
    std::vector<int> order(c.trays.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    for (size_t k = 0; k < order.size(); ++k) {
      std::vector<int> t;
      for (int id : c.trays[order[k]]) t.push_back(perm[id]);
      std::sort(t.begin(), t.end());
      r.c.trays[k] = t;
      r.c.positions[k] = c.positions[order[k]];
    }
    for (int& id : r.ids) id = perm[id];
    std::shuffle(r.ids.begin(), r.ids.end(), rng);
    return r;
  }
};

TEST(StopSelection, TruncatedChoiceDoesNotDependOnNumbering) {
  const EveryPair base(16);
  StopSelectionOptions o;
  o.cover.max_covers = 100;  // 15!! = 2,027,025 minimum covers: the search is cut
  const StraightLineDistance dist;
  const Eigen::Vector2d start(-1, -1), goal(8.5, -1);
  const StopSelection ref = selectStops(base.c, base.ids, start, goal, dist, o);
  ASSERT_EQ(ref.status, StopSelection::Status::kOk);
  EXPECT_TRUE(ref.truncated);
  EXPECT_EQ(ref.min_stops, 8);
  std::vector<Eigen::Vector2d> ref_stops;
  for (int k : ref.stops) ref_stops.push_back(base.c.positions[k]);
  std::mt19937 rng(3);
  for (int t = 0; t < 4; ++t) {
    std::vector<int> perm(16);
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    for (int& p : perm) p = 10 * p + 7;
    const EveryPair x = base.relabelled(perm, rng);
    const StopSelection s = selectStops(x.c, x.ids, start, goal, dist, o);
    ASSERT_EQ(s.status, StopSelection::Status::kOk);
    EXPECT_TRUE(s.truncated);
    EXPECT_DOUBLE_EQ(s.route.length, ref.route.length) << "numbering " << t;
    ASSERT_EQ(s.stops.size(), ref.stops.size());
    for (size_t k = 0; k < s.stops.size(); ++k)
      EXPECT_EQ(x.c.positions[s.stops[k]], ref_stops[k]) << "numbering " << t << " stop " << k;
  }
  // A larger bound sees a superset of the covers (same canonical order): a route at least as short.
  o.cover.max_covers = 2000;
  const StopSelection more = selectStops(base.c, base.ids, start, goal, dist, o);
  EXPECT_LE(more.route.length, ref.route.length + 1e-9);
}

TEST(StopSelection, ExpectedTimeSearchIsBoundedAndSaysSo) {
  const EveryPair x(10);
  StopSelectionOptions o;
  o.objective = StopObjective::kExpectedTime;
  o.cover.max_covers = 50;
  StopCandidates c = x.c;
  c.p_success.assign(c.trays.size(), 0.9);
  const StopSelection s =
      selectStops(c, x.ids, {-1, -1}, {5.5, -1}, StraightLineDistance(), o);
  ASSERT_EQ(s.status, StopSelection::Status::kOk);
  EXPECT_TRUE(s.truncated);
  EXPECT_EQ(s.covers_evaluated, 50);
  o.cover.max_covers = 100000;
  const StopSelection full =
      selectStops(c, x.ids, {-1, -1}, {5.5, -1}, StraightLineDistance(), o);
  EXPECT_LE(full.expected_time.total(), s.expected_time.total() + 1e-9);
}

}  // namespace
}  // namespace baseplan::plan
