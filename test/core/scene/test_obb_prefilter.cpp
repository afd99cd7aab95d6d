// The OBB pre-test of the collision scene (core/src/scene/obb_prefilter.h) against FCL's exact
// box-box test and distance, a hand-derived case, and the binned scene against a brute-force scan.
#include <gtest/gtest.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <random>

#include "obb_prefilter.h"

namespace baseplan::scene::detail {
namespace {

Eigen::Isometry3d randomPose(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return X;
}

Eigen::Vector3d randomHalf(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.005, 0.2);
  return {u(rng), u(rng), u(rng)};
}

TEST(ObbPrefilter, HandDerivedGapAlongX) {
  // Unit cubes centred 1 + gap apart along x: apart by exactly `gap`.
  const Eigen::Vector3d half(0.5, 0.5, 0.5);
  for (const double gap : {-1e-3, 0.0, 5e-6, 2e-5, 1e-2}) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation().x() = 1.0 + gap;
    const bool separated =
        obbSeparated(Obb::at(Eigen::Isometry3d::Identity(), half), Obb::at(X, half), 1e-5);
    EXPECT_EQ(separated, gap > 1e-5) << gap;
  }
  // Turned by 45 degrees about z, the second cube reaches sqrt(2)/2 towards the first.
  Eigen::Isometry3d X(Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()));
  X.translation().x() = 0.5 + std::sqrt(0.5) + 1e-3;
  EXPECT_TRUE(obbSeparated(Obb::at(Eigen::Isometry3d::Identity(), half), Obb::at(X, half), 1e-5));
  X.translation().x() = 0.5 + std::sqrt(0.5) - 1e-3;
  EXPECT_FALSE(obbSeparated(Obb::at(Eigen::Isometry3d::Identity(), half), Obb::at(X, half), 1e-5));
  // Overlapping by 1 mm, but with edges parallel (the z axes): left to FCL.
  EXPECT_FALSE(
      obbSurelyOverlap(Obb::at(Eigen::Isometry3d::Identity(), half), Obb::at(X, half), 1e-5));
  // Turned about a generic axis and 0.3 apart: in contact, found without FCL.
  Eigen::Isometry3d Y(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  Y.translation() = Eigen::Vector3d(0.3, 0.1, 0.0);
  EXPECT_TRUE(
      obbSurelyOverlap(Obb::at(Eigen::Isometry3d::Identity(), half), Obb::at(Y, half), 1e-5));
}

TEST(ObbPrefilter, SeparatedPairsAreApartAndSurelyOverlappingPairsInContactInFcl) {
  std::mt19937 rng(7);
  int separated = 0, far = 0, far_separated = 0, touching = 0, surely = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Isometry3d Xa = randomPose(rng, 0.3), Xb = randomPose(rng, 0.3);
    const Eigen::Vector3d ha = randomHalf(rng), hb = randomHalf(rng);
    const bool sep = obbSeparated(Obb::at(Xa, ha), Obb::at(Xb, hb), 1e-5);
    fcl::Boxd a(2 * ha.x(), 2 * ha.y(), 2 * ha.z()), b(2 * hb.x(), 2 * hb.y(), 2 * hb.z());
    fcl::CollisionRequestd creq;
    fcl::CollisionResultd cres;
    const bool hit = fcl::collide(&a, Xa, &b, Xb, creq, cres) > 0;
    touching += hit;
    fcl::DistanceRequestd dreq;
    fcl::DistanceResultd dres;
    const double d = hit ? 0.0 : fcl::distance(&a, Xa, &b, Xb, dreq, dres);
    const bool overlap = obbSurelyOverlap(Obb::at(Xa, ha), Obb::at(Xb, hb), 1e-5);
    if (overlap) {
      ++surely;
      ASSERT_TRUE(hit) << "pair " << k << " surely overlapping by the pre-test but apart in FCL";
    }
    if (sep) {
      ++separated;
      ASSERT_FALSE(hit) << "pair " << k << " separated by the pre-test but in contact in FCL";
      ASSERT_GT(d, 1e-5 - 1e-9) << "pair " << k;
    }
    if (d > 0.05) {
      ++far;
      far_separated += sep;
    }
  }
  EXPECT_GT(touching, 1000);  // both outcomes occur
  EXPECT_GT(surely, touching / 2);  // most contacts are found without FCL
  EXPECT_GT(separated, 1000);
  ASSERT_GT(far, 1000);
  // Boxes more than 5 cm apart are almost always separated by one of the 15 axes.
  EXPECT_GT(static_cast<double>(far_separated) / far, 0.95) << far_separated << "/" << far;
}

TEST(ObbPrefilter, BinnedSceneFindsWhatABruteForceScanFinds) {
  std::mt19937 rng(11);
  ObbScene scene;
  std::vector<Obb> boxes;
  std::vector<std::intptr_t> tags;
  for (int k = 0; k < 300; ++k) {
    Eigen::Isometry3d X = randomPose(rng, 2.0);
    const Obb o = Obb::at(X, randomHalf(rng) * (k % 10 == 0 ? 5.0 : 1.0));
    boxes.push_back(o);
    tags.push_back(k % 7);
    scene.add(o, tags.back());
  }
  scene.finish();
  ObbQueryScratch scratch;
  int found = 0;
  for (int q = 0; q < 2000; ++q) {
    const Obb query = Obb::at(randomPose(rng, 2.3), randomHalf(rng));
    const std::intptr_t exclude = q % 7;
    scene.mayTouch(query, exclude, 1e-5, scratch);
    std::vector<int> expected;
    Eigen::Vector3d lo, hi;
    query.bounds(lo, hi);
    for (int k = 0; k < static_cast<int>(boxes.size()); ++k) {
      if (tags[k] == exclude) continue;
      Eigen::Vector3d blo, bhi;
      boxes[k].bounds(blo, bhi);
      const bool aabb_apart = ((lo.array() - 1e-5) > bhi.array()).any() ||
                              ((hi.array() + 1e-5) < blo.array()).any();
      if (!aabb_apart && !obbSeparated(query, boxes[k], 1e-5)) expected.push_back(k);
    }
    ASSERT_EQ(scratch.maybe, expected) << "query " << q;
    found += !expected.empty();
  }
  EXPECT_GT(found, 100);
}

}  // namespace
}  // namespace baseplan::scene::detail
