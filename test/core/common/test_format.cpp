// Number formatting of messages and reports (common/format.h): hand-written values, and
// significant() against a second method (an output stream at the same precision, which is how the
// messages were written before it) over random doubles of every magnitude.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "baseplan/common/format.h"

namespace baseplan {
namespace {

TEST(Format, HandWrittenValues) {
  EXPECT_EQ(fixed(0.12345, 3), "0.123");
  EXPECT_EQ(fixed(-2.5, 0), "-2");  // round half to even, as printf
  EXPECT_EQ(fixed(1e308, 1).size(), 311u);
  EXPECT_EQ(significant(0.1), "0.1");
  EXPECT_EQ(significant(1e-9), "1e-09");
  EXPECT_EQ(significant(0.123456789, 4), "0.1235");
  EXPECT_EQ(significant(1000), "1000");
  EXPECT_EQ(significant(1234567), "1.23457e+06");
  EXPECT_EQ(significant(0.3, 15), "0.3");
  EXPECT_EQ(significant(0.1 + 0.2, 17), "0.30000000000000004");
  EXPECT_EQ(significant(-std::numeric_limits<double>::max(), 17), "-1.7976931348623157e+308");
  EXPECT_EQ(significant(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(significant(std::nan("")), "nan");
}

TEST(Format, SignificantMatchesAStreamAtTheSamePrecision) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-300, 300), digits(1, 17);
  for (int i = 0; i < 20000; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    const int d = digits(rng);
    std::ostringstream s;
    s.precision(d);
    s << v;
    ASSERT_EQ(significant(v, d), s.str()) << v << " at " << d << " digits";
  }
}

}  // namespace
}  // namespace baseplan
