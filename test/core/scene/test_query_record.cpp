// validity::QueryRecord, the volume a region computation examined (query_record.h), against a
// brute-force reference: every recorded box is kept and a query box is tested against each.
// - conservative: a box that overlaps a recorded box always meets the record;
// - several z ranges per bin: a base near the floor and an arm above a bench, recorded in the same
//   bins, do not make a tray between them (on the bench) meet the record, as one range would;
// - a bin over capacity joins its two closest ranges (hand-derived case);
// - columns() / fromColumns() and merge() keep the answers.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "baseplan/validity/query_record.h"

namespace baseplan::validity {
namespace {

using Box = std::pair<Eigen::Vector3d, Eigen::Vector3d>;

bool overlap(const Box& a, const Box& b) {
  return (a.first.array() <= b.second.array()).all() && (b.first.array() <= a.second.array()).all();
}

Box randomBox(std::mt19937& rng, double extent) {
  std::uniform_real_distribution<double> pos(-0.5, 0.5), size(0.0, extent), z(0.0, 1.5);
  Eigen::Vector3d lo(pos(rng), pos(rng), z(rng));
  Eigen::Vector3d hi = lo + Eigen::Vector3d(size(rng), size(rng), size(rng));
  return {lo, hi};
}

TEST(QueryRecordTest, EveryBoxOverlappingARecordedBoxMeetsTheRecord) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    QueryRecord record(0.05);
    std::vector<Box> boxes;
    for (int i = 0; i < 40; ++i) {
      boxes.push_back(randomBox(rng, 0.3));
      record.addFree(boxes.back().first, boxes.back().second);
    }
    int overlapping = 0;
    for (int q = 0; q < 500; ++q) {
      const Box query = randomBox(rng, 0.1);
      bool any = false;
      for (const Box& b : boxes) any = any || overlap(query, b);
      if (any) {
        ++overlapping;
        EXPECT_TRUE(record.meets(query.first, query.second)) << "trial " << trial << " query " << q;
      }
    }
    EXPECT_GT(overlapping, 50);  // the check above ran on enough queries
  }
}

TEST(QueryRecordTest, ABaseAndAnArmInTheSameBinsDoNotCoverTheBenchBetweenThem) {
  QueryRecord record(0.05);
  // A base under a bench top (z 0 to 0.36) and an arm above it (z 0.8 to 1.2), same xy.
  record.addFree({0.41, -0.09, 0.0}, {0.59, 0.09, 0.36});
  record.addFree({0.41, -0.09, 0.8}, {0.59, 0.09, 1.2});
  EXPECT_FALSE(record.meets({0.45, -0.05, 0.55}, {0.55, 0.05, 0.66}));  // a tray on the bench
  EXPECT_TRUE(record.meets({0.45, -0.05, 0.30}, {0.55, 0.05, 0.40}));   // touches the base
  EXPECT_TRUE(record.meets({0.45, -0.05, 0.70}, {0.55, 0.05, 0.85}));   // touches the arm
  EXPECT_FALSE(record.meets({0.70, -0.05, 0.0}, {0.80, 0.05, 2.0}));    // beside both
  // Each of the 4 x 4 bins (x 0.40 to 0.60, y -0.10 to 0.10) holds the two ranges.
  const std::vector<QueryRecord::Column> columns = record.columns();
  EXPECT_EQ(columns.size(), 2u * 4u * 4u);
}

TEST(QueryRecordTest, ABinOverCapacityJoinsItsTwoClosestRanges) {
  QueryRecord record(0.05);
  ASSERT_EQ(QueryRecord::kRangesPerBin, 4);
  // One bin (x, y in [0, 0.05)); gaps between the ranges: 0.2, 0.1, 0.3, 0.05 (between the last
  // two), so the fifth range joins the fourth.
  const double ranges[5][2] = {{0.0, 0.1}, {0.3, 0.4}, {0.5, 0.6}, {0.9, 1.0}, {1.05, 1.1}};
  for (const auto& r : ranges) record.addFree({0.01, 0.01, r[0]}, {0.02, 0.02, r[1]});
  const std::vector<QueryRecord::Column> c = record.columns();
  ASSERT_EQ(c.size(), 4u);
  EXPECT_DOUBLE_EQ(c[3].zlo, 0.9);
  EXPECT_DOUBLE_EQ(c[3].zhi, 1.1);
  EXPECT_TRUE(record.meets({0.01, 0.01, 1.02}, {0.02, 0.02, 1.03}));  // the joined gap
  EXPECT_FALSE(record.meets({0.01, 0.01, 0.15}, {0.02, 0.02, 0.25}));  // a gap kept
  // A range overlapping two of them joins them: 0.35 to 0.55 spans ranges 2 and 3.
  record.addFree({0.01, 0.01, 0.35}, {0.02, 0.02, 0.55});
  const std::vector<QueryRecord::Column> d = record.columns();
  ASSERT_EQ(d.size(), 3u);
  EXPECT_DOUBLE_EQ(d[1].zlo, 0.3);
  EXPECT_DOUBLE_EQ(d[1].zhi, 0.6);
}

TEST(QueryRecordTest, ColumnsAndMergeKeepTheAnswers) {
  std::mt19937 rng(11);
  QueryRecord all(0.05), first(0.05), second(0.05);
  std::vector<Box> boxes;
  for (int i = 0; i < 60; ++i) {
    const Box b = randomBox(rng, 0.25);
    boxes.push_back(b);
    all.addFree(b.first, b.second);
    (i % 2 == 0 ? first : second).addFree(b.first, b.second);
  }
  first.addHit(3);
  second.addHit(5);
  second.addHit(3);
  QueryRecord merged = first;
  merged.merge(second);
  EXPECT_EQ(merged.hits(), (std::vector<int>{3, 5}));
  const QueryRecord copy = QueryRecord::fromColumns(all.bin(), all.columns(), {});
  for (int q = 0; q < 2000; ++q) {
    const Box query = randomBox(rng, 0.1);
    EXPECT_EQ(copy.meets(query.first, query.second), all.meets(query.first, query.second));
    // Joining ranges in another order may join other gaps, but never drops a recorded box.
    bool any = false;
    for (const Box& b : boxes) any = any || overlap(query, b);
    if (any) {
      EXPECT_TRUE(merged.meets(query.first, query.second)) << "query " << q;
    }
  }
}

}  // namespace
}  // namespace baseplan::validity
