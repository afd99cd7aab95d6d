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
  HandModel hand;                          // 0.05 opening, 0.02 finger width, 0.01 thickness
  hand.contact_width = hand.finger_width;  // the whole region between the fingers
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
  hand.contact_width = hand.finger_width;
  for (int k = 0; k < 16; ++k) {
    const double theta = M_PI * k / 16;
    const HandMasks a = makeHandMasks(hand, theta, 650.0);
    const HandMasks b = makeHandMasks(hand, theta + M_PI, 650.0);
    EXPECT_EQ(asSet(a.contact), asSet(b.contact)) << k;
    EXPECT_EQ(asSet(a.collision), asSet(b.collision)) << k;
    PixelOffsets reflected;
    for (const auto& p : a.contact) reflected.push_back(-p);
    EXPECT_EQ(asSet(reflected), asSet(a.contact)) << k;
    // A rotated rectangle keeps its area within the digitisation (4-connected staircase edges
    // thicken it by up to about its perimeter), and has no holes: every pixel inside the bounding
    // parallelogram of the ideal rectangle shrunk by one pixel belongs to it.
    const double area = (2 * a.half_opening + 1) * (2 * a.half_width + 1);
    EXPECT_GE(static_cast<double>(a.contact.size()), 0.9 * area) << k;
    EXPECT_LE(static_cast<double>(a.contact.size()), 1.6 * area) << k;
    const double cu = std::cos(theta), su = std::sin(theta);
    const auto contact_set = asSet(a.contact);
    for (int y = -30; y <= 30; ++y)
      for (int x = -30; x <= 30; ++x) {
        const double pu = x * cu + y * su, pv = -x * su + y * cu;
        if (std::abs(pu) <= a.half_opening - 1 && std::abs(pv) <= a.half_width - 1) {
          EXPECT_EQ(contact_set.count({x, y}), 1u) << k << " hole at " << x << "," << y;
        }
      }
    // Fingers and contact region touch: at most one digitised boundary line of each finger
    // (2 x (2 half_width + 1) px) is shared, and the fingers lie beyond the contact centre line.
    const auto contact = asSet(a.contact);
    size_t shared = 0;
    for (const auto& p : a.collision) shared += contact.count({p.x, p.y});
    EXPECT_LE(shared, 2u * (2u * a.half_width + 1u)) << k;
    const double c = std::cos(theta), s = std::sin(theta);
    for (const auto& p : a.collision)
      EXPECT_GE(std::abs(p.x * c + p.y * s), a.half_opening - 1.0) << k;
  }
}

TEST(HandModel, DigitalSegmentHasNoGaps) {
  for (int k = 0; k < 8; ++k) {
    const PixelOffsets s = digitalSegment(10, M_PI * k / 8);
    // Every pixel has a 4-neighbour in the segment (4-connected, so sums of segments have no
    // holes).
    std::set<std::pair<int, int>> set = asSet(s);
    for (const auto& p : s) {
      int neighbours = 0;
      for (const auto& d : {cv::Point(1, 0), cv::Point(-1, 0), cv::Point(0, 1), cv::Point(0, -1)})
        if (set.count({p.x + d.x, p.y + d.y})) ++neighbours;
      EXPECT_GE(neighbours, 1);
    }
    // Half-pixel steps: at least as many pixels as the longer axis extent (21 px at 0 deg, 15 at
    // 45).
    const double c = std::abs(std::cos(M_PI * k / 8)), sn = std::abs(std::sin(M_PI * k / 8));
    EXPECT_GE(s.size(), static_cast<size_t>(2 * std::lround(10 * std::max(c, sn)) + 1));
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
