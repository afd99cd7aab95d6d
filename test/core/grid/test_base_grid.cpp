// grid::BaseGrid's point-to-cell lookup and the 4-neighbourhood helpers, against hand-derived
// cells and brute force over every cell.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "baseplan/grid/base_grid.h"

namespace baseplan::grid {
namespace {

BaseGrid smallGrid() {
  // Cell (0, 0) centred at (-0.3, 1.0) m, 0.1 m cells, 5 columns, 4 rows.
  return BaseGrid{-0.3, 1.0, 0.1, 5, 4};
}

TEST(BaseGrid, CellAtIsTheCellWhoseSquareHoldsThePoint) {
  const BaseGrid g = smallGrid();
  for (int c = 0; c < g.size(); ++c) {
    const Eigen::Vector2d centre = g.cellCentre(c);
    EXPECT_EQ(g.cellAt(centre), c);
    // Anywhere inside the cell's square (0.049 m from the centre along each axis).
    EXPECT_EQ(g.cellAt(centre + Eigen::Vector2d(0.049, -0.049)), c);
    EXPECT_EQ(g.cellAt(centre + Eigen::Vector2d(-0.049, 0.049)), c);
  }
  // By hand: x = -0.14 is 1.6 steps from the origin (column 2), y = 1.26 is 2.6 steps (row 3).
  EXPECT_EQ(g.cellAt({-0.14, 1.26}), g.index(2, 3));
  // Outside: half a step beyond the first and last centres, and NaN.
  EXPECT_EQ(g.cellAt({-0.36, 1.0}), -1);
  EXPECT_EQ(g.cellAt({0.16, 1.0}), -1);
  EXPECT_EQ(g.cellAt({0.0, 0.94}), -1);
  EXPECT_EQ(g.cellAt({0.0, 1.36}), -1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(g.cellAt({nan, 1.1}), -1);
  EXPECT_EQ(g.cellAt({0.0, nan}), -1);
}

TEST(BaseGrid, NeighboursAndNextToMaskAgreeWithCentreDistances) {
  const BaseGrid g = smallGrid();
  // Order -x, +x, -y, +y; -1 off the grid.
  EXPECT_EQ(neighbourCell(g, g.index(0, 0), 0), -1);
  EXPECT_EQ(neighbourCell(g, g.index(0, 0), 1), g.index(1, 0));
  EXPECT_EQ(neighbourCell(g, g.index(0, 0), 2), -1);
  EXPECT_EQ(neighbourCell(g, g.index(0, 0), 3), g.index(0, 1));
  EXPECT_EQ(neighbourCell(g, g.index(4, 3), 1), -1);
  EXPECT_EQ(neighbourCell(g, g.index(4, 3), 3), -1);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    RegionMask mask(g.size());
    for (int c = 0; c < g.size(); ++c) mask.set(c, rng() % 4 == 0);
    for (int c = 0; c < g.size(); ++c) {
      // Brute force: some member cell whose centre is exactly one step away.
      bool next_to = false;
      for (int k = 0; k < g.size(); ++k)
        next_to |=
            mask.test(k) && std::abs((g.cellCentre(k) - g.cellCentre(c)).norm() - g.step) < 1e-9;
      EXPECT_EQ(nextToMask(g, mask, c), next_to) << "cell " << c;
    }
  }
}

TEST(BaseGrid, ResampleMaskMovesEachCellToTheNearestCentre) {
  const BaseGrid from = smallGrid();
  BaseGrid to = from;
  to.origin_x += 2 * from.step;  // shifted by two columns and one row, one column narrower
  to.origin_y -= from.step;
  to.nx = 4;
  RegionMask mask(from.size());
  for (int c = 0; c < from.size(); c += 3) mask.set(c);
  const RegionMask moved = resampleMask(mask, from, to);
  for (int k = 0; k < to.size(); ++k) {
    bool expected = false;  // brute force: a member of `from` at the same centre
    for (int c = 0; c < from.size(); ++c)
      expected |= mask.test(c) && (from.cellCentre(c) - to.cellCentre(k)).norm() < 1e-9;
    EXPECT_EQ(moved.test(k), expected) << "cell " << k;
  }
}

}  // namespace
}  // namespace baseplan::grid
