#include <gtest/gtest.h>

#include <numeric>

#include "baseplan/common/error.h"
#include "baseplan/plan/update_schemes.h"
#include "core/plan/synthetic_regions.h"

namespace baseplan::plan {
namespace {

std::vector<TrayObjectMasks> regularRow(const test::Row9& row, int trays, int objects) {
  std::vector<TrayObjectMasks> out;
  for (int i = 0; i < trays; ++i) {
    TrayObjectMasks t;
    t.tray_id = i + 1;
    t.yaw = row.kYaw;
    for (int j = 0; j < objects; ++j) t.object_masks.push_back(row.objectMask(i, j));
    out.push_back(std::move(t));
  }
  return out;
}

// The full synthetic row (9 trays of 12 objects), straight-line distances.
struct FullRow {
  test::Row9 row;
  std::vector<TrayObjectMasks> trays = regularRow(row, 9, 12);
  StraightLineDistance d;
  SchemeResult run(Scheme s, UpdateStops u = UpdateStops::kFewest) const {
    return runRegularScheme(s, row.grid, trays, row.start(), row.goal(), d, {}, u);
  }
};

TEST(UpdateSchemes, RoundsCombineTheRightMasks) {
  const test::Row9 row;
  auto trays = regularRow(row, 3, 4);
  trays[1].pick_order = {2, 0, 3, 1};
  const StraightLineDistance d;
  const SchemeResult r =
      runRegularScheme(Scheme::kRegUpdateR, row.grid, trays, row.start(), row.goal(), d);
  ASSERT_EQ(r.rounds.size(), 4u);
  // Round 1 of tray 2 (pick order 2, 0, 3, 1): remaining objects 0, 3, 1.
  grid::RegionMask expected =
      trays[1].object_masks[0] & trays[1].object_masks[3] & trays[1].object_masks[1];
  const Plan& p1 = r.rounds[1].plan;
  bool found = false;
  for (const auto& x : p1.intersections.intersections)
    if (x.trays == std::vector<int>{2}) {
      EXPECT_EQ(x.mask, expected);
      found = true;
    }
  EXPECT_TRUE(found);
  // Stops of round 1 list the object picked this round.
  for (const auto& s : p1.stops)
    for (size_t k = 0; k < s.trays.size(); ++k)
      EXPECT_EQ(s.objects[k], std::vector<int>{s.trays[k] == 2 ? 0 : 1});
  // updateT round 2: tray 2's region is object 3 alone.
  const SchemeResult t =
      runRegularScheme(Scheme::kRegUpdateT, row.grid, trays, row.start(), row.goal(), d);
  for (const auto& x : t.rounds[2].plan.intersections.intersections)
    if (x.trays == std::vector<int>{2}) {
      EXPECT_EQ(x.mask, trays[1].object_masks[3]);
    }
  // Average = mean of the per-round means.
  double s = 0;
  for (const auto& round : t.rounds) s += round.plan.meanInscribedRadius();
  EXPECT_NEAR(t.average_robustness, s / t.rounds.size(), 1e-12);
}

TEST(UpdateSchemes, Row9OrderingAllUpdateRUpdateT) {
  // Reg/ALL <= Reg/updateR <= Reg/updateT (paper Table II ordering), on the synthetic row of 9.
  const FullRow f;
  const SchemeResult all = f.run(Scheme::kRegAll);
  const SchemeResult upR = f.run(Scheme::kRegUpdateR);
  const SchemeResult upT = f.run(Scheme::kRegUpdateT);
  EXPECT_TRUE(all.static_plan);
  EXPECT_EQ(all.rounds.size(), 12u);
  EXPECT_EQ(upR.rounds.size(), 12u);
  EXPECT_EQ(all.status, SchemeResult::Status::kOk) << all.message;
  EXPECT_EQ(upR.status, SchemeResult::Status::kOk) << upR.message;
  EXPECT_EQ(upT.status, SchemeResult::Status::kOk) << upT.message;
  EXPECT_LE(all.average_robustness, upR.average_robustness);
  EXPECT_LE(upR.average_robustness, upT.average_robustness);
  // updateR's first round targets every object, so it equals the static plan's robustness.
  EXPECT_NEAR(upR.rounds[0].robustness, all.rounds[0].robustness, 1e-12);
  // updateR: a tray's own region only grows as objects are removed (AND over fewer masks).
  for (size_t r = 1; r < upR.rounds.size(); ++r) {
    const auto& prev = upR.rounds[r - 1].plan.intersections.intersections;
    const auto& cur = upR.rounds[r].plan.intersections.intersections;
    for (const auto& x : cur)
      for (const auto& y : prev)
        if (x.trays.size() == 1 && x.trays == y.trays) {
          EXPECT_GE(x.cell_count, y.cell_count);
          EXPECT_GE(x.inscribed_radius, y.inscribed_radius);
        }
  }
}

TEST(UpdateSchemes, StaticCountOrdersEveryRoundAllUpdateRUpdateT) {
  // With at most Reg/ALL's stop count and the most robust cover, the ordering holds round by round
  // (update_schemes.h), and the rounds keep within the budget; re-planning for the fewest stops
  // instead never uses more stops than that.
  const FullRow f;
  const SchemeResult all = f.run(Scheme::kRegAll);
  const int budget = static_cast<int>(all.rounds[0].plan.stops.size());
  const SchemeResult upR = f.run(Scheme::kRegUpdateR, UpdateStops::kStaticCount);
  const SchemeResult upT = f.run(Scheme::kRegUpdateT, UpdateStops::kStaticCount);
  const SchemeResult upT_fewest = f.run(Scheme::kRegUpdateT, UpdateStops::kFewest);
  ASSERT_EQ(upR.status, SchemeResult::Status::kOk) << upR.message;
  ASSERT_EQ(upT.status, SchemeResult::Status::kOk) << upT.message;
  EXPECT_EQ(upR.stop_budget, budget);
  EXPECT_EQ(upT.update_stops, UpdateStops::kStaticCount);
  ASSERT_EQ(upR.rounds.size(), all.rounds.size());
  ASSERT_EQ(upT.rounds.size(), all.rounds.size());
  for (size_t r = 0; r < all.rounds.size(); ++r) {
    EXPECT_LE(all.rounds[r].robustness, upR.rounds[r].robustness + 1e-12) << "round " << r;
    EXPECT_LE(upR.rounds[r].robustness, upT.rounds[r].robustness + 1e-12) << "round " << r;
    EXPECT_LE(static_cast<int>(upR.rounds[r].plan.stops.size()), budget);
    EXPECT_LE(static_cast<int>(upT.rounds[r].plan.stops.size()), budget);
    EXPECT_LE(upT_fewest.rounds[r].plan.stops.size(), upT.rounds[r].plan.stops.size());
    EXPECT_LE(upT_fewest.rounds[r].robustness, upT.rounds[r].robustness + 1e-12);
  }
  EXPECT_LT(all.average_robustness, upT.average_robustness);
  EXPECT_EQ(parseUpdateStops("Static"), UpdateStops::kStaticCount);
  EXPECT_EQ(parseUpdateStops("fewest"), UpdateStops::kFewest);
  EXPECT_THROW(parseUpdateStops("most"), InputError);
}

TEST(UpdateSchemes, PairingPickOrder) {
  const test::Row9 row;
  std::vector<Eigen::Vector2d> layout;
  for (int j = 0; j < 12; ++j) layout.push_back(row.objectOffset(j));
  // Same layout in every tray: the identity.
  auto orders = pairingPickOrder({layout, layout, layout});
  std::vector<int> id(12);
  std::iota(id.begin(), id.end(), 0);
  for (const auto& o : orders) EXPECT_EQ(o, id);
  // A tray whose objects are listed in another order: pair i is the object at the same place.
  std::vector<int> perm{5, 2, 9, 0, 11, 7, 1, 3, 10, 4, 8, 6};
  std::vector<Eigen::Vector2d> shuffled(12);
  for (int j = 0; j < 12; ++j) shuffled[perm[j]] = layout[j] + Eigen::Vector2d(0.003, -0.002);
  orders = pairingPickOrder({layout, shuffled});
  EXPECT_EQ(orders[1], perm);
}

TEST(UpdateSchemes, RandomPlacement) {
  EXPECT_EQ(fillLevelFor({1.0, 0.75, 0.5, 0.25}, 1.0), 0);
  EXPECT_EQ(fillLevelFor({1.0, 0.75, 0.5, 0.25}, 0.8), 1);
  EXPECT_EQ(fillLevelFor({1.0, 0.75, 0.5, 0.25}, 0.625), 1);  // tie: the fuller level
  EXPECT_EQ(fillLevelFor({1.0, 0.75, 0.5, 0.25}, 1.0 / 12), 3);
  const test::Row9 row;
  std::vector<TrayLevelMasks> trays;
  for (int i = 0; i < 3; ++i) {
    TrayLevelMasks t;
    t.tray_id = i + 1;
    t.yaw = row.kYaw;
    t.all_mask = row.trayMask(i);
    t.fill_levels = {1.0, 0.75, 0.5, 0.25};
    for (double f : t.fill_levels)
      t.level_masks.push_back(test::ellipseMask(row.grid, row.regionCentre(i), 0.38 + 0.1 * (1 - f),
                                                0.30 + 0.1 * (1 - f)));
    t.objects = 8;
    trays.push_back(std::move(t));
  }
  const StraightLineDistance d;
  const SchemeResult all =
      runRandomScheme(Scheme::kRandAll, row.grid, trays, row.start(), row.goal(), d);
  const SchemeResult upR =
      runRandomScheme(Scheme::kRandUpdateR, row.grid, trays, row.start(), row.goal(), d);
  ASSERT_EQ(upR.rounds.size(), 8u);
  EXPECT_LE(all.average_robustness, upR.average_robustness);
  // Round 7 (1/8 remaining) uses the 25 % level of tray 1.
  for (const auto& x : upR.rounds[7].plan.intersections.intersections)
    if (x.trays == std::vector<int>{1}) {
      EXPECT_EQ(x.mask, trays[0].level_masks[3]);
    }
  trays[0].level_masks.pop_back();
  EXPECT_THROW(runRandomScheme(Scheme::kRandUpdateR, row.grid, trays, row.start(), row.goal(), d),
               InputError);
  EXPECT_THROW(runRandomScheme(Scheme::kRegAll, row.grid, trays, row.start(), row.goal(), d),
               InputError);
  auto reg = regularRow(row, 1, 3);
  reg[0].pick_order = {0, 0, 1};
  EXPECT_THROW(runRegularScheme(Scheme::kRegUpdateR, row.grid, reg, row.start(), row.goal(), d),
               InputError);
}

}  // namespace
}  // namespace baseplan::plan
