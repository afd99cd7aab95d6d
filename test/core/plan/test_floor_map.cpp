#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "baseplan/common/error.h"
#include "baseplan/plan/distance.h"
#include "baseplan/plan/floor_map.h"

namespace baseplan::plan {
namespace {

// Every point sampled densely along the polyline lies in a free cell.
void expectPolylineFree(const FloorMap& map, const std::vector<Eigen::Vector2d>& poly) {
  ASSERT_GE(poly.size(), 2u);
  for (size_t k = 1; k < poly.size(); ++k) {
    EXPECT_TRUE(map.lineOfSight(poly[k - 1], poly[k])) << "segment " << k;
    const int n =
        static_cast<int>(std::ceil((poly[k] - poly[k - 1]).norm() / (0.1 * map.step()))) + 1;
    for (int s = 0; s <= n; ++s) {
      const Eigen::Vector2d p =
          poly[k - 1] + (poly[k] - poly[k - 1]) * (static_cast<double>(s) / n);
      EXPECT_TRUE(map.isFree(p)) << "(" << p.x() << ", " << p.y() << ")";
    }
  }
}

TEST(FloorMap, WallForcesADetour) {
  // A 0.1 m thick wall from y = -1 to y = 1 at x = 0; stops at (-1, 0) and (1, 0).
  FloorMap map({-2.5, -2.5}, {2.5, 2.5});
  map.addRect({{0.0, 0.0}, {0.05, 1.0}, 0.0});
  const Eigen::Vector2d a(-1, 0), b(1, 0);
  EXPECT_FALSE(map.lineOfSight(a, b));
  const FloorPath p = map.shortestPath(a, b);
  ASSERT_EQ(p.status, FloorPath::Status::kOk);
  EXPECT_GT(p.length, 2.0 + 0.5);
  // The detour goes round a wall end inflated by 0.30 m: the blocked zone ends at y = 1.30, so
  // the path is at least the two segments through (0, ±1.30), and at most the 8-connected
  // (octile) length through the first free cell centre above it, (0, 1.35): 2 (sqrt(2) + 0.35).
  const double lower = 2.0 * std::hypot(1.0, 1.30);
  const double octile = 2.0 * (std::sqrt(2.0) * 1.0 + 0.35);
  EXPECT_GE(p.length, lower - 1e-9);
  EXPECT_LE(p.length, octile + 1e-9);
  EXPECT_EQ((p.polyline.front() - a).norm(), 0.0);
  EXPECT_EQ((p.polyline.back() - b).norm(), 0.0);
  expectPolylineFree(map, p.polyline);
  // The distance model agrees with the single query.
  auto shared = std::make_shared<FloorMap>(map);
  const FloorMapDistance dist(shared);
  const Eigen::MatrixXd d = dist.matrix({a, b, {0, -2.2}});
  EXPECT_NEAR(d(0, 1), p.length, 1e-9);
  EXPECT_NEAR(d(1, 0), p.length, 1e-9);
  EXPECT_NEAR(d(0, 2), std::hypot(1.0, 2.2), 1e-9);  // in free line of sight: straight
}

TEST(FloorMap, DistanceMatrixAndPathsAreOneNumber) {
  // Around obstacles the string-pulled path searched from a and from b can differ; the distance
  // model searches every pair from the same end, so path(a, b) is path(b, a) reversed and its
  // length is the matrix entry.
  auto map = std::make_shared<FloorMap>(Eigen::Vector2d(-2.5, -2.5), Eigen::Vector2d(2.5, 2.5));
  map->addRect({{0.0, 0.0}, {0.05, 1.0}, 0.0});
  map->addCircle({{-0.8, 1.2}, 0.1});
  map->addCircle({{0.9, -1.1}, 0.1});
  const FloorMapDistance dist(map);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-2.2, 2.2);
  std::vector<Eigen::Vector2d> pts;
  while (pts.size() < 8) {
    const Eigen::Vector2d p(u(rng), u(rng));
    if (map->isFree(p)) pts.push_back(p);
  }
  const Eigen::MatrixXd d = dist.matrix(pts);
  int detours = 0;
  for (size_t i = 0; i < pts.size(); ++i)
    for (size_t j = 0; j < pts.size(); ++j) {
      if (i == j) continue;
      const auto ab = dist.path(pts[i], pts[j]);
      auto ba = dist.path(pts[j], pts[i]);
      std::reverse(ba.begin(), ba.end());
      EXPECT_EQ(ab, ba);
      double len = 0;
      for (size_t k = 1; k < ab.size(); ++k) len += (ab[k] - ab[k - 1]).norm();
      EXPECT_NEAR(len, d(i, j), 1e-12);
      EXPECT_EQ(d(i, j), d(j, i));
      detours += ab.size() > 2;
    }
  EXPECT_GT(detours, 0);
}

TEST(FloorMap, OpenFloorGivesStraightLines) {
  FloorMap map({0, 0}, {4, 3});
  const Eigen::Vector2d a(0.51, 0.37), b(3.33, 2.71);
  const FloorPath p = map.shortestPath(a, b);
  ASSERT_EQ(p.status, FloorPath::Status::kOk);
  EXPECT_NEAR(p.length, (b - a).norm(), 1e-9);
  EXPECT_EQ(p.polyline.size(), 2u);
}

TEST(FloorMap, InflationIsExact) {
  FloorMapOptions o;
  o.step = 0.01;
  o.inflation_radius = 0.3;
  FloorMap map({-1, -1}, {1, 1}, o);
  map.addCircle({{0, 0}, 0.2});
  EXPECT_FALSE(map.isFree({0.49, 0.0}));
  EXPECT_TRUE(map.isFree({0.51, 0.0}));
  EXPECT_FALSE(map.isFree({0.35, 0.35}));  // |p| = 0.495
  EXPECT_TRUE(map.isFree({0.36, 0.36}));   // |p| = 0.509
  FloorMap rect({-1, -1}, {1, 1}, o);
  rect.addRect({{0, 0}, {0.2, 0.1}, M_PI / 2});  // long side along y after rotation
  EXPECT_FALSE(rect.isFree({0.0, 0.49}));
  EXPECT_TRUE(rect.isFree({0.0, 0.51}));
  EXPECT_FALSE(rect.isFree({0.39, 0.0}));
  EXPECT_TRUE(rect.isFree({0.41, 0.0}));
  FloorMap pts({-1, -1}, {1, 1}, o);
  pts.addOccupiedPoints({{0.5, 0.5}});
  EXPECT_FALSE(pts.isFree({0.5, 0.21}));
  EXPECT_TRUE(pts.isFree({0.5, 0.19}));
}

TEST(FloorMap, BlockedAndUnreachable) {
  FloorMap map({-2, -2}, {2, 2});
  // A closed box around the origin.
  map.addRect({{0, 1.0}, {1.0, 0.05}, 0});
  map.addRect({{0, -1.0}, {1.0, 0.05}, 0});
  map.addRect({{1.0, 0}, {0.05, 1.0}, 0});
  map.addRect({{-1.0, 0}, {0.05, 1.0}, 0});
  EXPECT_EQ(map.shortestPath({0, 0}, {1.8, 1.8}).status, FloorPath::Status::kUnreachable);
  EXPECT_EQ(map.shortestPath({1.0, 0}, {1.8, 1.8}).status, FloorPath::Status::kStartBlocked);
  EXPECT_EQ(map.shortestPath({1.8, 1.8}, {1.0, 0.0}).status, FloorPath::Status::kGoalBlocked);
  // Snapping: 0.1 m into the inflated zone from the inside is within snap_radius.
  const FloorPath snapped = map.shortestPath({0.0, 0.0}, {0.0, 0.70});
  EXPECT_EQ(snapped.status, FloorPath::Status::kOk);
  EXPECT_TRUE(std::isinf(map.shortestPath({0, 0}, {1.8, 1.8}).length));
  EXPECT_THROW(FloorMap({0, 0}, {0, 1}), InputError);
  FloorMapOptions bad;
  bad.step = 0;
  EXPECT_THROW(FloorMap({0, 0}, {1, 1}, bad), InputError);
}

TEST(FloorMap, FromFootprintCoversShapesAndPoints) {
  FloorFootprint fp;
  fp.rects.push_back({{1.0, 0.0}, {0.5, 0.2}, 0.3});
  fp.circles.push_back({{-1.0, 0.5}, 0.1});
  const FloorMap map = FloorMap::fromFootprint(fp, {{0.0, 2.0}}, 1.0);
  EXPECT_FALSE(map.isFree({1.0, 0.0}));
  EXPECT_FALSE(map.isFree({-1.0, 0.5}));
  EXPECT_FALSE(map.isFree({0.0, 2.0}));
  EXPECT_TRUE(map.isFree({0.0, 1.0}));
  EXPECT_GT(map.blockedCount(), 0);
}

}  // namespace
}  // namespace baseplan::plan
