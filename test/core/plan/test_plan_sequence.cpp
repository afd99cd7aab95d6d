#include <gtest/gtest.h>

#include "baseplan/common/error.h"
#include "baseplan/plan/plan.h"
#include "core/plan/synthetic_regions.h"

namespace baseplan::plan {
namespace {

TEST(PlanSequence, PaperExp1StopsAtTrays1And2ThenTray4) {
  // Trays 1..4 in a row 0.5 m apart; the targets are trays 1, 2 and 4 (as in the paper's first
  // experiment): 1 and 2 share a robust intersection, 4 is alone.
  const test::Row9 row;
  std::vector<TrayMask> trays;
  for (int id : {1, 2, 4}) trays.push_back({id, row.trayMask(id - 1), row.kYaw, {0, 1, 2}});
  const Plan plan =
      planSequence(row.grid, trays, {-0.5, -1.5}, {2.5, -1.5}, StraightLineDistance());
  ASSERT_EQ(plan.status, Plan::Status::kOk) << plan.message;
  ASSERT_EQ(plan.stops.size(), 2u);
  EXPECT_EQ(plan.stops[0].trays, (std::vector<int>{1, 2}));
  EXPECT_EQ(plan.stops[1].trays, (std::vector<int>{4}));
  // The first stop lies midway between the two regions' centres (symmetric lens).
  EXPECT_NEAR(plan.stops[0].position.x(), 0.25, 0.011);
  EXPECT_NEAR(plan.stops[0].position.y(), -0.6, 0.011);
  EXPECT_GE(plan.stops[0].inscribed_radius, 0.10);
  EXPECT_EQ(plan.stops[0].yaws, (std::vector<double>{row.kYaw, row.kYaw}));
  EXPECT_EQ(plan.stops[1].objects, (std::vector<std::vector<int>>{{0, 1, 2}}));
  const double expected = (plan.stops[0].position - plan.start).norm() +
                          (plan.stops[1].position - plan.stops[0].position).norm() +
                          (plan.goal - plan.stops[1].position).norm();
  EXPECT_NEAR(plan.route_length, expected, 1e-9);
  EXPECT_EQ(plan.polyline.size(), 4u);
}

TEST(PlanSequence, Row9NeedsFiveStopsAndCoversEveryTrayOnce) {
  const test::Row9 row;
  std::vector<TrayMask> trays;
  for (int i = 0; i < row.kTrays; ++i) trays.push_back({i + 1, row.trayMask(i), row.kYaw, {}});
  const Plan plan = planSequence(row.grid, trays, row.start(), row.goal(), StraightLineDistance());
  ASSERT_EQ(plan.status, Plan::Status::kOk);
  EXPECT_EQ(plan.min_stops, 5);
  EXPECT_EQ(plan.covers_evaluated, 5);  // the single tray at position 1, 3, 5, 7 or 9
  std::vector<int> count(10, 0);
  for (const auto& s : plan.stops)
    for (int t : s.trays) ++count[t];
  for (int t = 1; t <= 9; ++t) EXPECT_EQ(count[t], 1) << "tray " << t;
  EXPECT_TRUE(plan.route_exact);
}

TEST(PlanSequence, ThinAndEmptyTraysAreReported) {
  const test::Row9 row;
  std::vector<TrayMask> trays;
  trays.push_back({1, row.trayMask(0), row.kYaw, {}});
  trays.push_back({2, test::discMask(row.grid, row.regionCentre(3), 0.05), row.kYaw, {}});  // thin
  trays.push_back({3, grid::RegionMask(row.grid.size()), row.kYaw, {}});                  // empty
  const Plan plan = planSequence(row.grid, trays, row.start(), row.goal(), StraightLineDistance());
  EXPECT_EQ(plan.status, Plan::Status::kPartial);
  ASSERT_EQ(plan.trays.size(), 3u);
  EXPECT_EQ(plan.trays[0].status, TrayStatus::Status::kCovered);
  EXPECT_EQ(plan.trays[1].status, TrayStatus::Status::kThinRegion);
  EXPECT_NE(plan.trays[1].message.find("below sigma"), std::string::npos);
  EXPECT_EQ(plan.trays[2].status, TrayStatus::Status::kEmptyRegion);
  ASSERT_EQ(plan.stops.size(), 1u);
  EXPECT_EQ(plan.stops[0].trays, std::vector<int>{1});

  std::vector<TrayMask> none{{5, grid::RegionMask(row.grid.size()), 0.0, {}}};
  const Plan empty = planSequence(row.grid, none, row.start(), row.goal(), StraightLineDistance());
  EXPECT_EQ(empty.status, Plan::Status::kNoPlan);
  EXPECT_TRUE(empty.stops.empty());
  EXPECT_THROW(planSequence(row.grid, trays, {NAN, 0}, row.goal(), StraightLineDistance()),
               InputError);
}

TEST(PlanSequence, RouteGoesAroundATable) {
  // Two trays far apart so they need two stops; a table between the two regions.
  const test::Row9 row;
  std::vector<TrayMask> trays{{1, row.trayMask(0), row.kYaw, {}},
                                {2, row.trayMask(6), row.kYaw, {}}};
  FloorFootprint fp;
  fp.rects.push_back({{1.5, -0.9}, {0.1, 0.9}, 0.0});  // a table reaching down to y = -1.8
  auto map = std::make_shared<FloorMap>(Eigen::Vector2d(-1.5, -3.0), Eigen::Vector2d(5.5, 1.0));
  map->addFootprint(fp);
  const FloorMapDistance dist(map);
  const Eigen::Vector2d start(-1.0, -0.6), goal(4.0, -0.6);
  const Plan plan = planSequence(row.grid, trays, start, goal, dist);
  ASSERT_EQ(plan.status, Plan::Status::kOk);
  ASSERT_EQ(plan.stops.size(), 2u);
  const double straight = (plan.stops[0].position - start).norm() +
                          (plan.stops[1].position - plan.stops[0].position).norm() +
                          (goal - plan.stops[1].position).norm();
  EXPECT_GT(plan.route_length, straight + 0.5);
  for (size_t k = 1; k < plan.polyline.size(); ++k)
    EXPECT_TRUE(map->lineOfSight(plan.polyline[k - 1], plan.polyline[k]));
  double poly = 0;
  for (size_t k = 1; k < plan.polyline.size(); ++k)
    poly += (plan.polyline[k] - plan.polyline[k - 1]).norm();
  EXPECT_NEAR(poly, plan.route_length, 1e-9);
  // One number: the selection's route over the distance matrix has the same length.
  std::vector<Eigen::Vector2d> pts{start};
  for (const auto& st : plan.stops) pts.push_back(st.position);
  pts.push_back(goal);
  const Eigen::MatrixXd d = dist.matrix(pts);
  double matrix_length = 0;
  for (size_t k = 1; k < pts.size(); ++k) matrix_length += d(k - 1, k);
  EXPECT_NEAR(matrix_length, plan.route_length, 1e-12);
}

TEST(PlanSequence, NaiveStopIsSnappedIntoTheRegion) {
  // An annulus (0.20 .. 0.55 m): its centroid is the centre, outside the region; the naive stop is
  // the member cell nearest to it, just beyond the inner radius.
  const test::Row9 row;
  const Eigen::Vector2d c = row.regionCentre(4);
  grid::RegionMask ring = test::discMask(row.grid, c, 0.55);
  const grid::RegionMask hole = test::discMask(row.grid, c, 0.20);
  for (int i = 0; i < ring.size(); ++i)
    if (hole.test(i)) ring.set(i, false);
  const Plan plan = planSequence(row.grid, {{7, ring, row.kYaw, {}}}, row.start(), row.goal(),
                                 StraightLineDistance());
  ASSERT_EQ(plan.stops.size(), 1u);
  const PlanStop& s = plan.stops[0];
  const double dn = (s.naive_position - c).norm();
  EXPECT_GT(dn, 0.20);
  EXPECT_LT(dn, 0.20 + row.grid.step * 1.5);
  const Eigen::Vector2d f = (s.naive_position - row.grid.cellCentre(0)) / row.grid.step;
  EXPECT_TRUE(ring.test(
      row.grid.index(static_cast<int>(std::lround(f.x())), static_cast<int>(std::lround(f.y())))));
  // The inscribed circle sits in the ring: radius about half its width, centre mid-ring.
  EXPECT_NEAR(s.inscribed_radius, 0.175, row.grid.step);
  EXPECT_NEAR((s.position - c).norm(), 0.375, 2 * row.grid.step);
}

// The lobed row (asymmetric regions, where centre, centroid and argmax differ).
std::vector<TrayMask> lobedRow(const test::Row9& row) {
  std::vector<TrayMask> trays;
  for (int i = 0; i < row.kTrays; ++i) {
    grid::RegionMask m = row.trayMask(i);
    m |= test::ellipseMask(row.grid, row.regionCentre(i) + Eigen::Vector2d(0.16, -0.34), 0.22,
                           0.16);
    trays.push_back({i + 1, m, row.kYaw, {}});
  }
  return trays;
}

TEST(PlanSequence, StopsCarryTheirSuccessProbabilities) {
  const test::Row9 row;
  const auto trays = lobedRow(row);
  const Plan plan = planSequence(row.grid, trays, row.start(), row.goal(), StraightLineDistance());
  ASSERT_EQ(plan.status, Plan::Status::kOk);
  EXPECT_EQ(plan.rule, AcceptanceRule::kRadius);
  double product = 1;
  for (const auto& st : plan.stops) {
    const Intersection& x = plan.intersections.intersections[st.intersection];
    const SuccessModelOptions m;
    EXPECT_EQ(st.position, st.centre);  // default placement: the inscribed centre
    EXPECT_NEAR(st.p_success, successProbabilityAt(row.grid, x.mask, x.box, st.position, m), 1e-12);
    EXPECT_NEAR(st.p_naive, successProbabilityAt(row.grid, x.mask, x.box, st.naive_position, m),
                1e-12);
    EXPECT_GE(st.p_max, st.p_centre - 2e-6);
    EXPECT_LE(st.clearance, st.inscribed_radius + 1e-12);
    product *= st.p_success;
  }
  EXPECT_NEAR(plan.success, product, 1e-12);
  const ExpectedTimeOptions t;
  double expected = plan.route_length / t.base_speed;
  for (const auto& st : plan.stops) expected += t.stop_overhead + (1 - st.p_success) * t.recovery_time;
  EXPECT_NEAR(plan.expected_time.total(), expected, 1e-9);
  EXPECT_DOUBLE_EQ(plan.objectiveValue(), plan.route_length);

  // Argmax placement: every stop at least as likely to succeed, the plan too.
  PlanOptions o;
  o.intersections.placement = StopPlacement::kMaxProbability;
  o.intersections.placement_margin = 0;  // always the argmax
  const Plan best = planSequence(row.grid, trays, row.start(), row.goal(), StraightLineDistance(), o);
  ASSERT_EQ(best.stops.size(), plan.stops.size());
  for (const auto& st : best.stops) {
    EXPECT_EQ(st.position, st.max_position);
    EXPECT_DOUBLE_EQ(st.p_success, st.p_max);
  }
  EXPECT_GE(best.success, plan.success - 1e-12);
}

TEST(PlanSequence, ProbabilityRuleKeepsEveryStopAboveItsThreshold) {
  const test::Row9 row;
  const auto trays = lobedRow(row);
  PlanOptions o;
  o.intersections.rule = AcceptanceRule::kProbability;
  o.intersections.p_min = 0.95;
  o.intersections.placement = StopPlacement::kMaxProbability;
  const Plan plan = planSequence(row.grid, trays, row.start(), row.goal(), StraightLineDistance(), o);
  ASSERT_NE(plan.status, Plan::Status::kNoPlan) << plan.message;
  for (const auto& st : plan.stops) EXPECT_GE(st.p_success, 0.95);
  const Plan radius = planSequence(row.grid, trays, row.start(), row.goal(), StraightLineDistance());
  double worst = 1;
  for (const auto& st : radius.stops) worst = std::min(worst, st.p_success);
  EXPECT_LT(worst, 0.95);  // the paper's rule accepts stops the probability rule refuses
  EXPECT_GT(plan.stops.size(), radius.stops.size());  // ... which costs stops
  EXPECT_GT(plan.success, radius.success);

  // A whole-plan target: the expected-time objective trades stops against P.
  o.selection.objective = StopObjective::kExpectedTime;
  o.selection.plan_p_min = 0.9;
  const Plan timed = planSequence(row.grid, trays, row.start(), row.goal(), StraightLineDistance(), o);
  EXPECT_TRUE(timed.plan_target_met);
  EXPECT_GE(timed.success, 0.9);
  EXPECT_EQ(timed.objective, StopObjective::kExpectedTime);
  EXPECT_DOUBLE_EQ(timed.objectiveValue(), timed.expected_time.total());
}

TEST(PlanSequence, TruncatedCoverSearchIsReported) {
  const test::Row9 row;
  std::vector<TrayMask> trays;
  for (int i = 0; i < row.kTrays; ++i) trays.push_back({i + 1, row.trayMask(i), row.kYaw, {}});
  PlanOptions o;
  o.selection.cover.max_covers = 2;  // 5 minimum covers exist
  const Plan plan =
      planSequence(row.grid, trays, row.start(), row.goal(), StraightLineDistance(), o);
  EXPECT_TRUE(plan.covers_truncated);
  EXPECT_EQ(plan.max_covers, 2);
  EXPECT_NE(plan.message.find("max_covers = 2"), std::string::npos) << plan.message;
  const Plan full = planSequence(row.grid, trays, row.start(), row.goal(), StraightLineDistance());
  EXPECT_FALSE(full.covers_truncated);
  EXPECT_LE(full.route_length, plan.route_length + 1e-12);
}

}  // namespace
}  // namespace baseplan::plan
