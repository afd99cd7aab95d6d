// Region output: run-length encoding round trip and hand-checked runs.
#include <gtest/gtest.h>

#include <random>

#include "baseplan/common/error.h"
#include "baseplan/region/region_io.h"

namespace baseplan::region {
namespace {

TEST(RegionIo, RleByHand) {
  RegionMask m(7);
  m.set(2);
  m.set(3);
  m.set(6);
  EXPECT_EQ(encodeRle(m), (std::vector<int>{2, 2, 2, 1}));
  RegionMask first(3, true);
  EXPECT_EQ(encodeRle(first), (std::vector<int>{0, 3}));
  EXPECT_EQ(decodeRle({2, 2, 2, 1}, 7), m);
  EXPECT_THROW(decodeRle({2, 2}, 7), InputError);
  EXPECT_THROW(decodeRle({5, 5}, 7), InputError);
}

TEST(RegionIo, RleRoundTripOnRandomMasks) {
  std::mt19937 rng(3);
  for (int t = 0; t < 50; ++t) {
    RegionMask m(1 + t * 13);
    for (int i = 0; i < m.size(); ++i) m.set(i, rng() % 3 == 0);
    EXPECT_EQ(decodeRle(encodeRle(m), m.size()), m);
  }
}

}  // namespace
}  // namespace baseplan::region
