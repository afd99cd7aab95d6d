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

TEST(StopSelection, MatchesBruteForceOverAllPartitions) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0, 4);
  const StraightLineDistance dist;
  for (int trial = 0; trial < 25; ++trial) {
    const int n = 3 + trial % 5;  // 3..7 trays (Bell(7) = 877 partitions)
    std::vector<int> ids(n);
    for (int i = 0; i < n; ++i) ids[i] = 100 + 3 * i;
    // Candidates: every single tray (except sometimes one: uncoverable) and random groups.
    std::vector<std::vector<int>> cand;
    std::vector<Eigen::Vector2d> pos;
    const int missing = trial % 3 == 0 ? static_cast<int>(rng() % n) : -1;
    for (int i = 0; i < n; ++i)
      if (i != missing) {
        cand.push_back({ids[i]});
        pos.emplace_back(u(rng), u(rng));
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
    const Eigen::Vector2d start(u(rng), u(rng)), goal(u(rng), u(rng));

    // Brute force: partitions of the coverable trays whose every block is a candidate.
    std::vector<int> coverable;
    for (int i = 0; i < n; ++i)
      if (i != missing) coverable.push_back(ids[i]);
    std::map<std::vector<int>, int> cand_of;
    for (size_t c = 0; c < cand.size(); ++c) cand_of[cand[c]] = static_cast<int>(c);
    int best_m = 1 << 30;
    double best_len = 1e18;
    partitions(static_cast<int>(coverable.size()),
               [&](const std::vector<std::vector<int>>& blocks) {
                 std::vector<Eigen::Vector2d> stops;
                 for (const auto& b : blocks) {
                   std::vector<int> t;
                   for (int k : b) t.push_back(coverable[k]);
                   auto it = cand_of.find(t);
                   if (it == cand_of.end()) return;
                   stops.push_back(pos[it->second]);
                 }
                 const int m = static_cast<int>(blocks.size());
                 const double len = bruteRoute(stops, start, goal);
                 if (m < best_m || (m == best_m && len < best_len)) {
                   best_m = m;
                   best_len = len;
                 }
               });

    const StopSelection s = selectStops(cand, pos, ids, start, goal, dist);
    ASSERT_EQ(s.status, StopSelection::Status::kOk);
    EXPECT_EQ(s.min_stops, best_m) << "trial " << trial;
    EXPECT_EQ(static_cast<int>(s.stops.size()), best_m);
    EXPECT_NEAR(s.route.length, best_len, 1e-9) << "trial " << trial;
    // The stops form an exact cover of the coverable trays.
    std::vector<int> covered;
    for (int c : s.stops) covered.insert(covered.end(), cand[c].begin(), cand[c].end());
    std::sort(covered.begin(), covered.end());
    EXPECT_EQ(covered, coverable);
    if (missing >= 0) {
      EXPECT_EQ(s.uncoverable_trays, std::vector<int>{ids[missing]});
    } else {
      EXPECT_TRUE(s.uncoverable_trays.empty());
    }
  }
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

}  // namespace
}  // namespace baseplan::plan
