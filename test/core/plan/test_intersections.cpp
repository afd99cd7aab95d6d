#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include <map>
#include <random>

#include "baseplan/common/error.h"
#include "baseplan/plan/intersections.h"
#include "core/plan/synthetic_regions.h"

namespace baseplan::plan {
namespace {

using grid::BaseGrid;
using grid::RegionMask;

std::vector<TrayMask> randomTrays(const BaseGrid& g, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> ux(g.origin_x, g.origin_x + g.step * (g.nx - 1));
  std::uniform_real_distribution<double> uy(g.origin_y, g.origin_y + g.step * (g.ny - 1));
  std::uniform_real_distribution<double> ur(0.05, 0.5);
  std::vector<TrayMask> trays;
  for (int i = 0; i < n; ++i)
    trays.push_back({10 + i, test::discMask(g, {ux(rng), uy(rng)}, ur(rng)), 0.0, {}});
  return trays;
}

// Reference: every subset of trays, AND formed directly.
TEST(Intersections, WithoutThinPruningEqualsAllNonEmptySubsets) {
  std::mt19937 rng(3);
  const BaseGrid g{0, 0, 0.02, 60, 50};
  for (int trial = 0; trial < 8; ++trial) {
    const int n = 6;
    const auto trays = randomTrays(g, n, rng);
    IntersectionOptions opt;
    opt.sigma = 0.06;
    opt.prune_thin = false;
    const IntersectionResult r = enumerateIntersections(g, trays, opt);
    std::map<std::uint64_t, const Intersection*> found;
    for (const auto& x : r.intersections) found[x.tray_bits] = &x;
    int nonempty = 0;
    for (std::uint64_t s = 1; s < (1u << n); ++s) {
      RegionMask m(g.size(), true);
      std::vector<int> ids;
      for (int i = 0; i < n; ++i)
        if (s >> i & 1) {
          m &= trays[i].mask;
          ids.push_back(trays[i].tray_id);
        }
      if (m.empty()) {
        EXPECT_EQ(found.count(s), 0u);
        continue;
      }
      ++nonempty;
      ASSERT_EQ(found.count(s), 1u) << "subset " << s;
      const Intersection& x = *found[s];
      EXPECT_EQ(x.mask, m);
      EXPECT_EQ(x.trays, ids);
      const InscribedCircle c = inscribedCircle(g, m);
      EXPECT_DOUBLE_EQ(x.inscribed_radius, c.radius);
      EXPECT_EQ(x.robust, c.radius >= opt.sigma);
    }
    EXPECT_EQ(static_cast<int>(r.intersections.size()), nonempty);
    // Apriori pruning: a subset is formed only if all its sub-subsets are non-empty, so the number
    // visited is at most the non-empty ones plus their one-level extensions, and below 2^n - 1
    // whenever some pair is empty.
    EXPECT_LE(r.visited, (1 << n) - 1);
    EXPECT_EQ(r.visited - r.empty, nonempty);
  }
}

TEST(Intersections, ThinPruningKeepsEveryRobustIntersection) {
  std::mt19937 rng(11);
  const BaseGrid g{0, 0, 0.02, 60, 50};
  for (int trial = 0; trial < 8; ++trial) {
    const auto trays = randomTrays(g, 7, rng);
    IntersectionOptions all, pruned;
    all.prune_thin = false;
    all.sigma = pruned.sigma = 0.08;
    const auto ra = enumerateIntersections(g, trays, all);
    const auto rp = enumerateIntersections(g, trays, pruned);
    std::map<std::uint64_t, bool> robust_a, robust_p;
    for (const auto& x : ra.intersections)
      if (x.robust) robust_a[x.tray_bits] = true;
    for (const auto& x : rp.intersections)
      if (x.robust) robust_p[x.tray_bits] = true;
    EXPECT_EQ(robust_a, robust_p);
    EXPECT_LE(rp.visited, ra.visited);
    // No visited intersection has a thin or empty proper subset with one tray fewer.
    std::map<std::uint64_t, bool> kept;
    for (const auto& x : rp.intersections) kept[x.tray_bits] = x.robust;
    for (const auto& x : rp.intersections) {
      if (x.trays.size() < 2) continue;
      for (int i = 0; i < 64; ++i)
        if (x.tray_bits >> i & 1) {
          const auto sub = kept.find(x.tray_bits & ~(std::uint64_t{1} << i));
          ASSERT_NE(sub, kept.end());
          EXPECT_TRUE(sub->second);
        }
    }
  }
}

TEST(Intersections, Row9HasOnlyNeighbouringPairs) {
  const test::Row9 row;
  std::vector<TrayMask> trays;
  for (int i = 0; i < row.kTrays; ++i) trays.push_back({i + 1, row.trayMask(i), 0.0, {}});
  const auto r = enumerateIntersections(row.grid, trays, {});
  EXPECT_EQ(r.status, IntersectionResult::Status::kOk);
  EXPECT_EQ(r.max_order_found, 2);
  int pairs = 0;
  for (const auto& x : r.intersections) {
    if (x.trays.size() == 2) {
      EXPECT_EQ(x.trays[1] - x.trays[0], 1);
      EXPECT_TRUE(x.robust);
      // The lens between two ellipses 0.5 m apart with 0.38 m semi-axis is 0.26 m wide.
      EXPECT_NEAR(x.inscribed_radius, 0.13, 0.02);
      ++pairs;
    }
    EXPECT_LE(x.trays.size(), 2u);
  }
  EXPECT_EQ(pairs, 8);
  // All 36 pairs are formed (every tray is robust), no triple: each candidate triple would contain
  // a pair two trays apart, which is empty, so Apriori never forms it.
  EXPECT_EQ(r.visited, 9 + 36);
  EXPECT_EQ(r.empty, 36 - 8);
}

TEST(Intersections, ProbabilityRuleAcceptsByPAndPrunesOnlyHopelessSupersets) {
  std::mt19937 rng(13);
  const BaseGrid g{0, 0, 0.02, 60, 50};
  int accepted = 0, refused = 0, radius_differs = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const auto trays = randomTrays(g, 6, rng);
    IntersectionOptions pruned, all;
    pruned.rule = all.rule = AcceptanceRule::kProbability;
    pruned.p_min = all.p_min = 0.8;
    pruned.sigma = all.sigma = 0.06;
    all.prune_thin = false;
    const auto rp = enumerateIntersections(g, trays, pruned);
    const auto ra = enumerateIntersections(g, trays, all);
    EXPECT_EQ(rp.rule, AcceptanceRule::kProbability);
    std::map<std::uint64_t, bool> acc_a, acc_p;
    for (const auto& x : ra.intersections)
      if (x.robust) acc_a[x.tray_bits] = true;
    for (const auto& x : rp.intersections) {
      // P as the model says, at the three positions.
      const SuccessModelOptions m = pruned.successModel();
      EXPECT_NEAR(x.p_centre, successProbabilityAt(g, x.mask, x.box, x.centre, m), 1e-12);
      EXPECT_NEAR(x.p_naive, successProbabilityAt(g, x.mask, x.box, x.naive_position, m), 1e-12);
      EXPECT_NEAR(x.p_max, successProbabilityAt(g, x.mask, x.box, x.max_position, m), 2e-6);
      EXPECT_GE(x.p_max, x.p_centre - 2e-6);  // the centre is a member cell centre
      EXPECT_EQ(x.position, x.centre);        // default placement
      EXPECT_EQ(x.robust, x.p_centre >= 0.8);
      EXPECT_EQ(x.refusal.empty(), x.robust);
      radius_differs += (x.inscribed_radius >= pruned.sigma) != x.robust;
      if (x.robust) {
        acc_p[x.tray_bits] = true;
        ++accepted;
      } else {
        EXPECT_NE(x.refusal.find("success probability"), std::string::npos);
        ++refused;
      }
    }
    EXPECT_EQ(acc_a, acc_p);
    EXPECT_LE(rp.visited, ra.visited);
  }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(refused, 0);
  EXPECT_GT(radius_differs, 0);  // the rules disagree on some intersections
}

TEST(Intersections, MaxProbabilityPlacement) {
  const test::Row9 row;
  std::vector<TrayMask> trays;
  for (int i = 0; i < 3; ++i) {
    grid::RegionMask m = row.trayMask(i);
    // A lobe makes the regions asymmetric, so centre and argmax differ.
    m |= test::ellipseMask(row.grid, row.regionCentre(i) + Eigen::Vector2d(0.16, -0.34), 0.22,
                           0.16);
    trays.push_back({i + 1, m, 0.0, {}});
  }
  IntersectionOptions o;
  o.placement = StopPlacement::kMaxProbability;
  o.placement_margin = 0;  // always the argmax
  const auto r = enumerateIntersections(row.grid, trays, o);
  int moved = 0;
  std::vector<double> gains;
  for (const auto& x : r.intersections) {
    if (!x.robust) continue;
    EXPECT_EQ(x.position, x.max_position);
    EXPECT_DOUBLE_EQ(x.p_position, x.p_max);
    EXPECT_GE(x.p_max, x.p_centre - 2e-6);
    EXPECT_NEAR(x.clearance, clearance(row.grid, x.mask, x.position), 0.0);
    moved += x.max_position != x.centre;
    gains.push_back(x.p_max - x.p_centre);
  }
  EXPECT_GT(moved, 0);
  // With a margin between the smallest and the largest gain: the argmax exactly where it gains
  // at least the margin, the inscribed centre elsewhere.
  std::sort(gains.begin(), gains.end());
  ASSERT_GT(gains.back(), gains.front());
  o.placement_margin = 0.5 * (gains.front() + gains.back());
  int at_max = 0, at_centre = 0;
  for (const auto& x : enumerateIntersections(row.grid, trays, o).intersections) {
    if (!x.robust) continue;
    if (x.p_max >= x.p_centre + o.placement_margin) {
      EXPECT_EQ(x.position, x.max_position);
      EXPECT_DOUBLE_EQ(x.p_position, x.p_max);
      ++at_max;
    } else {
      EXPECT_EQ(x.position, x.centre);
      EXPECT_DOUBLE_EQ(x.p_position, x.p_centre);
      ++at_centre;
    }
  }
  EXPECT_GT(at_max, 0);
  EXPECT_GT(at_centre, 0);
  IntersectionOptions bad_margin;
  bad_margin.placement_margin = -0.1;
  EXPECT_FALSE(bad_margin.validate().empty());
  // The radius rule refuses by radius and does not evaluate P there.
  IntersectionOptions radius;
  radius.sigma = 0.2;
  for (const auto& x : enumerateIntersections(row.grid, trays, radius).intersections)
    if (!x.robust) {
      EXPECT_TRUE(std::isnan(x.p_max));
      EXPECT_NE(x.refusal.find("inscribed radius"), std::string::npos);
    }
  EXPECT_EQ(parseAcceptanceRule("Probability"), AcceptanceRule::kProbability);
  EXPECT_EQ(parseStopPlacement("max_probability"), StopPlacement::kMaxProbability);
  EXPECT_THROW(parseAcceptanceRule("area"), InputError);
  IntersectionOptions bad;
  bad.p_min = 0;
  EXPECT_FALSE(bad.validate().empty());
  bad = {};
  bad.kernel_extent = 2;
  EXPECT_FALSE(bad.validate().empty());
}

TEST(Intersections, BadInput) {
  const BaseGrid g{0, 0, 0.1, 4, 4};
  EXPECT_THROW(enumerateIntersections(g, {{1, RegionMask(3), 0.0, {}}}), InputError);
  EXPECT_THROW(enumerateIntersections(g, {{1, RegionMask(16), 0.0, {}}, {1, RegionMask(16), 0.0, {}}}), InputError);
  IntersectionOptions o;
  o.sigma = -1;
  EXPECT_THROW(enumerateIntersections(g, {}, o), InputError);
  const auto r = enumerateIntersections(g, {{1, RegionMask(16), 0.0, {}}});
  EXPECT_EQ(r.status, IntersectionResult::Status::kNoRobust);
  EXPECT_EQ(r.empty, 1);
}

}  // namespace
}  // namespace baseplan::plan
