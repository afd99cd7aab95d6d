#include <gtest/gtest.h>

#include "baseplan/common/error.h"
#include "baseplan/plan/mask_spacing_sweep.h"
#include "core/plan/synthetic_regions.h"

namespace baseplan::plan {
namespace {

TEST(MaskSpacingSweep, TwoDiscsLens) {
  // Two discs of radius R at distance d: the lens's inscribed circle, centred at the midpoint, has
  // radius R - d/2, so the largest spacing with radius >= sigma is 2 (R - sigma).
  const grid::BaseGrid g{-1.0, -1.0, 0.01, 301, 201};
  const double R = 0.4, sigma = 0.1;
  const grid::RegionMask disc = test::discMask(g, {0.0, 0.0}, R);
  MaskSpacingSweepOptions o;
  o.sigma = sigma;
  const MaskSpacingSweep s = sweepMaskSpacing(g, disc, o);
  ASSERT_EQ(s.spacings.size(), s.radii.size());
  for (size_t k = 0; k < s.spacings.size(); ++k) {
    const double expected = std::max(0.0, R - s.spacings[k] / 2);
    if (expected > 2 * g.step) {
      EXPECT_NEAR(s.radii[k], expected, g.step) << "spacing " << s.spacings[k];
    }
    if (k > 0) {
      EXPECT_LE(s.radii[k], s.radii[k - 1] + 1e-12);  // monotone in the spacing
    }
  }
  // Radius accurate to step/2 with slope 1/2 in the spacing (±step), swept every step (+step).
  EXPECT_NEAR(s.largest_spacing, 2 * (R - sigma), 2.5 * g.step);
  // Along y (row direction (0, 1)) the same disc gives the same answer.
  o.row_direction = {0.0, 1.0};
  o.spacings = {0.3, 0.58, 0.7};
  const MaskSpacingSweep sy = sweepMaskSpacing(g, disc, o);
  EXPECT_NEAR(sy.radii[1], 0.11, g.step);
  EXPECT_DOUBLE_EQ(sy.largest_spacing, 0.58);
}

TEST(MaskSpacingSweep, BadInput) {
  const grid::BaseGrid g{0, 0, 0.1, 5, 5};
  MaskSpacingSweepOptions o;
  o.row_direction = {0, 0};
  EXPECT_THROW(sweepMaskSpacing(g, grid::RegionMask(25), o), InputError);
  EXPECT_THROW(sweepMaskSpacing(g, grid::RegionMask(3)), InputError);
  const MaskSpacingSweep none = sweepMaskSpacing(g, grid::RegionMask(25));
  EXPECT_DOUBLE_EQ(none.largest_spacing, -1.0);
}

}  // namespace
}  // namespace baseplan::plan
