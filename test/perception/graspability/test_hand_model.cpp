// Hand masks: sizes derived by hand from the metric model, symmetry, and the finger/contact layout.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "baseplan/common/error.h"
#include "baseplan/perception/hand_model.h"

using namespace baseplan::perception;

namespace {
std::set<std::pair<int, int>> asSet(const PixelOffsets& p) {
  std::set<std::pair<int, int>> s;
  for (const auto& q : p) s.insert({q.x, q.y});
  return s;
}
}  // namespace

TEST(HandModel, AxisAlignedMasksHaveTheHandDerivedSizes) {
  HandModel hand;  // 0.05 opening, 0.02 finger width, 0.01 thickness
  // 700 px/m: opening 35 px -> half 17 (35 px), width 14 px -> half round(6.5) = 7 (15 px),
  // thickness 7 px -> half 3 (7 px).
  const HandMasks m = makeHandMasks(hand, 0.0, 700.0);
  EXPECT_EQ(m.half_opening, 17);
  EXPECT_EQ(m.half_width, 7);
  EXPECT_EQ(m.half_thickness, 3);
  EXPECT_EQ(m.contact.size(), 35u * 15u);
  EXPECT_EQ(m.finger.size(), 7u * 15u);
  EXPECT_EQ(m.collision.size(), 2u * 7u * 15u);
  EXPECT_EQ(m.finger_offset, cv::Point(17 + 1 + 3, 0));
  // Fingers touch the contact region without overlapping it: columns 18..24 and -24..-18.
  const auto contact = asSet(m.contact);
  for (const auto& p : m.collision) {
    EXPECT_EQ(contact.count({p.x, p.y}), 0u);
    EXPECT_TRUE((p.x >= 18 && p.x <= 24) || (p.x >= -24 && p.x <= -18)) << p.x;
    EXPECT_LE(std::abs(p.y), 7);
  }
  // At 90 degrees the closing axis is the image y axis.
  const HandMasks m90 = makeHandMasks(hand, M_PI / 2, 700.0);
  EXPECT_EQ(m90.finger_offset, cv::Point(0, 21));
  EXPECT_EQ(m90.contact.size(), 35u * 15u);
}

TEST(HandModel, MasksArePointSymmetricAndEqualForThetaAndThetaPlusPi) {
  HandModel hand;
  for (int k = 0; k < 16; ++k) {
    const double theta = M_PI * k / 16;
    const HandMasks a = makeHandMasks(hand, theta, 650.0);
    const HandMasks b = makeHandMasks(hand, theta + M_PI, 650.0);
    EXPECT_EQ(asSet(a.contact), asSet(b.contact)) << k;
    EXPECT_EQ(asSet(a.collision), asSet(b.collision)) << k;
    PixelOffsets reflected;
    for (const auto& p : a.contact) reflected.push_back(-p);
    EXPECT_EQ(asSet(reflected), asSet(a.contact)) << k;
    // A rotated rectangle keeps its area within the digitisation (about its perimeter).
    const double area = 35.0 * 15.0 * std::pow(650.0 / 700.0, 2);
    EXPECT_NEAR(static_cast<double>(a.contact.size()), area, 0.35 * area) << k;
    // No pixel of a finger lies in the contact region.
    const auto contact = asSet(a.contact);
    for (const auto& p : a.collision) EXPECT_EQ(contact.count({p.x, p.y}), 0u) << k;
  }
}

TEST(HandModel, DigitalSegmentHasNoGaps) {
  for (int k = 0; k < 8; ++k) {
    const PixelOffsets s = digitalSegment(10, M_PI * k / 8);
    // Consecutive samples (sorted along the direction) are 8-neighbours: the segment is connected.
    std::set<std::pair<int, int>> set = asSet(s);
    for (const auto& p : s) {
      int neighbours = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if ((dx || dy) && set.count({p.x + dx, p.y + dy})) ++neighbours;
      EXPECT_GE(neighbours, 1);
    }
    EXPECT_GE(s.size(), 21u);
  }
}

TEST(HandModel, BadInputThrows) {
  HandModel bad;
  bad.opening_width = 0;
  EXPECT_FALSE(bad.validate().empty());
  EXPECT_THROW(makeHandMasks(bad, 0, 700), baseplan::InputError);
  EXPECT_THROW(makeHandMasks(HandModel{}, 0, 0), baseplan::InputError);
  HandModel nan_depth;
  nan_depth.insertion_depth = NAN;
  EXPECT_FALSE(nan_depth.validate().empty());
}
