#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "baseplan/common/error.h"
#include "baseplan/plan/inscribed_circle.h"
#include "core/plan/synthetic_regions.h"

namespace baseplan::plan {
namespace {

using grid::BaseGrid;
using grid::RegionMask;

// Brute force per the definition: for each member cell, the distance to the nearest non-member
// cell centre, where the ring of cells just outside the grid counts as non-members.
double bruteForceD(const BaseGrid& g, const RegionMask& m, int* best_cell) {
  double best = -1;
  for (int i = 0; i < g.size(); ++i) {
    if (!m.test(i)) continue;
    double dmin = 1e18;
    for (int y = -1; y <= g.ny; ++y)
      for (int x = -1; x <= g.nx; ++x) {
        const bool outside = x < 0 || y < 0 || x >= g.nx || y >= g.ny;
        if (!outside && m.test(g.index(x, y))) continue;
        dmin = std::min(dmin, std::hypot(x - g.ix(i), y - g.iy(i)));
      }
    if (dmin > best) {
      best = dmin;
      *best_cell = i;
    }
  }
  return best;
}

TEST(InscribedCircle, MatchesBruteForceOnRandomMasks) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    BaseGrid g{0.3, -0.2, 0.05, 4 + static_cast<int>(rng() % 14), 4 + static_cast<int>(rng() % 14)};
    RegionMask m(g.size());
    // Blobby random masks: random discs plus salt noise.
    std::uniform_real_distribution<double> u(0, 1);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d c = g.cellCentre(static_cast<int>(rng() % g.size()));
      m |= test::discMask(g, c, u(rng) * 0.4);
    }
    for (int i = 0; i < g.size(); ++i)
      if (u(rng) < 0.15) m.set(i, !m.test(i));
    int bf_cell = -1;
    const double d = bruteForceD(g, m, &bf_cell);
    const InscribedCircle c = inscribedCircle(g, m);
    if (m.empty()) {
      EXPECT_FALSE(c.found);
      continue;
    }
    ASSERT_TRUE(c.found);
    EXPECT_NEAR(c.radius, g.step * (d - 0.5), 1e-5) << "trial " << trial;
    // The chosen centre attains the maximum too (ties may pick another cell than brute force).
    double dc = 1e18;
    for (int y = -1; y <= g.ny; ++y)
      for (int x = -1; x <= g.nx; ++x) {
        const bool outside = x < 0 || y < 0 || x >= g.nx || y >= g.ny;
        if (!outside && m.test(g.index(x, y))) continue;
        dc = std::min(dc, std::hypot(x - g.ix(c.cell), y - g.iy(c.cell)));
      }
    EXPECT_NEAR(dc, d, 1e-5);
    EXPECT_TRUE(m.test(c.cell));
    EXPECT_EQ(c.cell_count, m.count());
  }
}

TEST(InscribedCircle, DiscOfKnownRadius) {
  // Disc of radius 0.3025 m on a 0.01 m grid, centred on a cell centre: radius within step/2.
  BaseGrid g{-1.0, -1.0, 0.01, 201, 201};
  const Eigen::Vector2d centre(0.0, 0.0);
  const RegionMask m = test::discMask(g, centre, 0.3025);
  const InscribedCircle c = inscribedCircle(g, m);
  ASSERT_TRUE(c.found);
  EXPECT_NEAR(c.radius, 0.3025, g.step / 2);
  EXPECT_NEAR((c.centre - centre).norm(), 0.0, 1e-9);
  EXPECT_NEAR((c.centroid - centre).norm(), 0.0, 1e-3);
}

TEST(InscribedCircle, RectangleIsHalfItsShortSide) {
  // 12 x 7 cells: the edge-to-edge width is 7 cells, so the radius is 3.5 cells exactly; the
  // maximising cells form a horizontal run at the middle row: the tie goes to the centroid.
  BaseGrid g{0.0, 0.0, 0.02, 20, 15};
  RegionMask m(g.size());
  for (int y = 4; y < 11; ++y)
    for (int x = 3; x < 15; ++x) m.set(g.index(x, y));
  const InscribedCircle c = inscribedCircle(g, m);
  EXPECT_NEAR(c.radius, 3.5 * 0.02, 1e-6);
  EXPECT_EQ(g.iy(c.cell), 7);
  // Centroid x = 8.5: cells 8 and 9 tie; the lower index wins.
  EXPECT_EQ(g.ix(c.cell), 8);
}

TEST(InscribedCircle, GridBorderCountsAsOutside) {
  BaseGrid g{0.0, 0.0, 0.1, 5, 5};
  RegionMask m(g.size(), true);  // the whole grid: 5 cells wide -> radius 2.5 cells
  const InscribedCircle c = inscribedCircle(g, m);
  EXPECT_NEAR(c.radius, 0.25, 1e-6);
  EXPECT_EQ(c.cell, g.index(2, 2));
  RegionMask one(g.size());
  one.set(g.index(0, 4));
  EXPECT_NEAR(inscribedCircle(g, one).radius, 0.05, 1e-9);  // a single cell: step/2
}

TEST(InscribedCircle, SubcellRefinementStaysInTheCell) {
  BaseGrid g{-1.0, -1.0, 0.02, 101, 101};
  const Eigen::Vector2d centre(0.013, -0.007);  // off the cell centres
  const RegionMask m = test::discMask(g, centre, 0.35);
  const InscribedCircle plain = inscribedCircle(g, m);
  const InscribedCircle fine = inscribedCircle(g, m, {true});
  EXPECT_LE((fine.centre - plain.centre).cwiseAbs().maxCoeff(), g.step / 2 + 1e-12);
  // The radius is within step/2 of the disc's true clearance at the chosen cell centre; the refined
  // centre moves towards the true centre (0.0099 m away at the cell, off-cell disc centre).
  EXPECT_NEAR(plain.radius, 0.35 - (plain.centre - centre).norm(), g.step / 2);
  EXPECT_DOUBLE_EQ(fine.radius, plain.radius);
  EXPECT_LT((fine.centre - centre).norm(), (plain.centre - centre).norm());
}

TEST(InscribedCircle, ClearanceIsTheDistanceToTheNearestNonMemberSquare) {
  // Brute force over every non-member square (the ring outside the grid included); the radius
  // convention overstates it by at most (sqrt 2 - 1) / 2 step and never understates it.
  std::mt19937 rng(9);
  double worst_over = 0;
  for (int trial = 0; trial < 40; ++trial) {
    BaseGrid g{0.3, -0.2, 0.05, 5 + static_cast<int>(rng() % 14), 5 + static_cast<int>(rng() % 14)};
    RegionMask m(g.size());
    for (int i = 0; i < g.size(); ++i) m.set(i, rng() % 5 != 0);
    const InscribedCircle c = inscribedCircle(g, m);
    if (!c.found) continue;
    std::uniform_real_distribution<double> off(-0.5 * g.step, 0.5 * g.step);
    for (const Eigen::Vector2d& p :
         {c.centre, Eigen::Vector2d(c.centre + Eigen::Vector2d(off(rng), off(rng)))}) {
      double ref = 1e18;
      for (int y = -1; y <= g.ny; ++y)
        for (int x = -1; x <= g.nx; ++x) {
          const bool outside = x < 0 || y < 0 || x >= g.nx || y >= g.ny;
          if (!outside && m.test(g.index(x, y))) continue;
          const Eigen::Vector2d q = g.cellCentre(0) + g.step * Eigen::Vector2d(x, y);
          ref = std::min(ref, std::hypot(std::max(std::abs(p.x() - q.x()) - g.step / 2, 0.0),
                                         std::max(std::abs(p.y() - q.y()) - g.step / 2, 0.0)));
        }
      EXPECT_NEAR(clearance(g, m, p), ref, 1e-12) << trial;
    }
    const double cl = clearance(g, m, c.centre);
    EXPECT_LE(cl, c.radius + 1e-12);
    EXPECT_GE(cl, c.radius - (std::sqrt(2.0) - 1) / 2 * g.step - 1e-12);
    worst_over = std::max(worst_over, (c.radius - cl) / g.step);
  }
  EXPECT_GT(worst_over, 0.1);  // the bias is real on some masks
  const BaseGrid g{0, 0, 0.1, 4, 4};
  EXPECT_DOUBLE_EQ(clearance(g, RegionMask(16), {0.1, 0.1}), 0.0);  // not in the region
  EXPECT_NEAR(clearance(g, RegionMask(16, true), {0.1, 0.1}), 0.15, 1e-12);  // the grid border
}

TEST(InscribedCircle, EmptyAndMismatch) {
  BaseGrid g{0, 0, 0.1, 4, 4};
  EXPECT_FALSE(inscribedCircle(g, RegionMask(g.size())).found);
  EXPECT_THROW(inscribedCircle(g, RegionMask(3)), InputError);
  EXPECT_EQ(nearestMemberCell(g, RegionMask(g.size()), {0, 0}), -1);
}

}  // namespace
}  // namespace baseplan::plan
