#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "baseplan/common/error.h"
#include "baseplan/plan/inscribed_circle.h"
#include "baseplan/plan/success_probability.h"
#include "core/plan/synthetic_regions.h"

namespace baseplan::plan {
namespace {

// Independent reference: the model's sum written out cell by cell (erf, no tables, no filter).
double bruteForce(const grid::BaseGrid& g, const grid::RegionMask& m, const Eigen::Vector2d& x,
                  double s) {
  const double k = 1.0 / (s * std::sqrt(2.0));
  double sum = 0;
  for (int i = 0; i < g.size(); ++i) {
    if (!m.test(i)) continue;
    const Eigen::Vector2d c = g.cellCentre(i);
    const double h = g.step / 2;
    const double mx = 0.5 * (std::erf((c.x() + h - x.x()) * k) - std::erf((c.x() - h - x.x()) * k));
    const double my = 0.5 * (std::erf((c.y() + h - x.y()) * k) - std::erf((c.y() - h - x.y()) * k));
    sum += mx * my;
  }
  return sum;
}

// Random blobs: 1-3 ellipses, some cut by the grid border, with random single-cell holes.
grid::RegionMask randomMask(const grid::BaseGrid& g, std::mt19937& rng) {
  std::uniform_real_distribution<double> ux(g.origin_x, g.origin_x + g.step * (g.nx - 1)),
      uy(g.origin_y, g.origin_y + g.step * (g.ny - 1)), ua(0.05, 0.25), uyaw(0, M_PI);
  grid::RegionMask m(g.size());
  const int blobs = 1 + static_cast<int>(rng() % 3);
  for (int b = 0; b < blobs; ++b)
    m |= test::ellipseMask(g, {ux(rng), uy(rng)}, ua(rng), ua(rng), uyaw(rng));
  for (int i = 0; i < g.size(); ++i)
    if (rng() % 40 == 0) m.set(i, false);
  return m;
}

TEST(SuccessProbability, MapMatchesBruteForceOnRandomMasks) {
  const grid::BaseGrid g{0.0, 0.0, 0.02, 40, 30};
  std::mt19937 rng(7);
  SuccessModelOptions o;
  o.sigma = 0.10;
  const double s = o.axisStd();
  double worst = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const grid::RegionMask m = randomMask(g, rng);
    if (m.empty()) continue;
    const CellBox box = boundingBox(g, m);
    const SuccessMap map = successMap(g, m, box, o, 60);  // the whole grid
    ASSERT_EQ(map.box.x0, 0);
    ASSERT_EQ(map.box.y1, g.ny - 1);
    for (int iy = 0; iy < g.ny; iy += 3)
      for (int ix = 0; ix < g.nx; ix += 2) {
        const double ref = bruteForce(g, m, g.cellCentre(ix, iy), s);
        // Truncation at 5 s drops at most 4 Q(5) = 1.2e-6 of the mass.
        EXPECT_NEAR(map.at(ix, iy), ref, 1.2e-6) << trial << " " << ix << " " << iy;
        EXPECT_NEAR(successProbabilityAt(g, m, box, g.cellCentre(ix, iy), o), ref, 1e-12);
        worst = std::max(worst, std::abs(map.at(ix, iy) - ref));
      }
    // Margin 0 (the members' box only, smaller than the kernel): the same values there.
    const SuccessMap tight = successMap(g, m, box, o);
    EXPECT_EQ(tight.box.x0, box.x0);
    EXPECT_EQ(tight.box.y1, box.y1);
    for (int i = 0; i < g.size(); i += 5)
      if (m.test(i)) {
        EXPECT_NEAR(tight.at(g.ix(i), g.iy(i)), map.at(g.ix(i), g.iy(i)), 1e-12);
      }
    // Off-centre points: the direct sum equals the reference.
    std::uniform_real_distribution<double> ux(-0.1, 0.9), uy(-0.1, 0.7);
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector2d p(ux(rng), uy(rng));
      EXPECT_NEAR(successProbabilityAt(g, m, box, p, o), bruteForce(g, m, p, s), 1e-12);
    }
  }
  EXPECT_GT(worst, 0.0);  // the filter is not the direct sum, so it cannot agree to the last bit
}

TEST(SuccessProbability, TruncationAtFourSigmaWithinItsBound) {
  const grid::BaseGrid g{0.0, 0.0, 0.02, 50, 50};
  const grid::RegionMask m = test::discMask(g, {0.5, 0.5}, 0.3);
  SuccessModelOptions o;
  o.kernel_extent = 4.0;
  const SuccessMap map = successMap(g, m, boundingBox(g, m), o, 50);
  const double s = o.axisStd();
  const double q4 = 0.5 * std::erfc(4.0 / std::sqrt(2.0));
  for (int i = 0; i < g.size(); i += 7) {
    const double ref = bruteForce(g, m, g.cellCentre(i), s);
    EXPECT_LE(map.at(g.ix(i), g.iy(i)), ref + 1e-12);  // only mass is dropped
    EXPECT_GE(map.at(g.ix(i), g.iy(i)), ref - 4 * q4);
  }
}

TEST(SuccessProbability, GridBorderIsNonMember) {
  // Every cell a member: P at a cell = product of the per-axis masses that stay inside the grid.
  const grid::BaseGrid g{1.0, -2.0, 0.05, 12, 9};
  const grid::RegionMask m(g.size(), true);
  SuccessModelOptions o;
  o.sigma = 0.12;
  const double s = o.axisStd(), h = g.step;
  auto Phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  auto axis = [&](int i, int n) { return Phi((n - i - 0.5) * h / s) - Phi((-i - 0.5) * h / s); };
  const SuccessMap map = successMap(g, m, boundingBox(g, m), o);
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix)
      EXPECT_NEAR(map.at(ix, iy), axis(ix, g.nx) * axis(iy, g.ny), 2e-6) << ix << " " << iy;
  EXPECT_LT(map.at(0, 0), map.at(6, 4));  // a corner loses the arrivals off the grid
}

// P(|c + e - x| <= R) for a disc of radius R at distance d from x (Rice distribution), by
// Simpson's rule: the continuous region the disc mask samples.
double discProbability(double R, double d, double s) {
  const int n = 2000;
  auto f = [&](double r) {
    return r / (s * s) * std::exp(-(r * r + d * d) / (2 * s * s)) *
           std::cyl_bessel_i(0.0, r * d / (s * s));
  };
  double sum = f(0) + f(R);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4 : 2) * f(R * k / n);
  return sum * R / (3 * n);
}

TEST(SuccessProbability, DiscMaskAgreesWithTheContinuousDisc) {
  // The discretisation error of the union-of-squares model against the region it samples.
  const grid::BaseGrid g{-0.7, -0.7, 0.02, 71, 71};
  SuccessModelOptions o;
  const double s = o.axisStd();
  double worst = 0;
  for (double R : {0.10, 0.17, 0.25, 0.40}) {
    const Eigen::Vector2d c(0.003, -0.007);  // off the cell centres
    const grid::RegionMask m = test::discMask(g, c, R);
    const SuccessMap map = successMap(g, m, boundingBox(g, m), o, 71);
    for (int ix = 35; ix < 71; ix += 3) {
      const Eigen::Vector2d x = g.cellCentre(ix, 35);
      const double ref = discProbability(R, (x - c).norm(), s);
      worst = std::max(worst, std::abs(map.at(ix, 35) - ref));
    }
  }
  // The squares put the boundary half-way between the last member and the first non-member
  // centre, up to h/2 from the true one; along a boundary stretch where that offset has one sign
  // the error is at most (h/2) times the Gaussian's line density, 1 / (sqrt(2 pi) s).
  const double bound = g.step / 2 / (std::sqrt(2 * M_PI) * s);
  EXPECT_LT(worst, bound);
  EXPECT_GT(worst, 1e-3);  // the staircase is not the disc
  RecordProperty("worst_disc_error", std::to_string(worst));
}

TEST(SuccessProbability, MonteCarloOfTheSquaresModel) {
  // Arrivals drawn from the error model succeed when they land in a member square.
  const grid::BaseGrid g{0.0, 0.0, 0.02, 40, 30};
  std::mt19937 rng(11);
  const grid::RegionMask m = randomMask(g, rng);
  SuccessModelOptions o;
  const SuccessMap map = successMap(g, m, boundingBox(g, m), o, 40);
  std::mt19937_64 rng64(3);
  std::normal_distribution<double> n(0.0, o.axisStd());
  for (int cell : {g.index(20, 15), g.index(5, 5), g.index(38, 2)}) {
    const Eigen::Vector2d x = g.cellCentre(cell);
    const int trials = 40000;
    int ok = 0;
    for (int t = 0; t < trials; ++t) {
      const Eigen::Vector2d a = x + Eigen::Vector2d(n(rng64), n(rng64));
      const int ix = static_cast<int>(std::floor((a.x() - g.origin_x) / g.step + 0.5)),
                iy = static_cast<int>(std::floor((a.y() - g.origin_y) / g.step + 0.5));
      ok += ix >= 0 && iy >= 0 && ix < g.nx && iy < g.ny && m.test(g.index(ix, iy));
    }
    const double p = map.at(g.ix(cell), g.iy(cell));
    EXPECT_NEAR(static_cast<double>(ok) / trials, p, 4 * std::sqrt(p * (1 - p) / trials) + 1e-3);
  }
}

TEST(SuccessProbability, MaxCellIsTheBruteForceArgmaxWithTiesToTheCentre) {
  const grid::BaseGrid g{0.0, 0.0, 0.02, 40, 30};
  std::mt19937 rng(5);
  SuccessModelOptions o;
  for (int trial = 0; trial < 10; ++trial) {
    const grid::RegionMask m = randomMask(g, rng);
    if (m.empty()) continue;
    const InscribedCircle c = inscribedCircle(g, m);
    const SuccessMap map = successMap(g, m, c.box, o);
    const MaxSuccess best = maxSuccessCell(g, m, map, c.centre);
    double pmax = -1;
    for (int i = 0; i < g.size(); ++i)
      if (m.test(i)) pmax = std::max(pmax, bruteForce(g, m, g.cellCentre(i), o.axisStd()));
    EXPECT_NEAR(best.p, pmax, 2e-6);
    ASSERT_TRUE(m.test(best.cell));
    EXPECT_GE(best.p, map.at(g.ix(c.cell), g.iy(c.cell)) - 1e-15);
  }
  // A symmetric mask: a 5 x 3 rectangle, the argmax is its centre cell; a 4 x 3 one has two
  // tied middle cells and the tie goes to the one nearer the tie point.
  grid::RegionMask r(g.size());
  for (int iy = 10; iy < 13; ++iy)
    for (int ix = 10; ix < 14; ++ix) r.set(g.index(ix, iy));
  const SuccessMap rm = successMap(g, r, boundingBox(g, r), o);
  EXPECT_EQ(maxSuccessCell(g, r, rm, g.cellCentre(13, 11)).cell, g.index(12, 11));
  EXPECT_EQ(maxSuccessCell(g, r, rm, g.cellCentre(10, 11)).cell, g.index(11, 11));
}

TEST(SuccessProbability, ArgmaxBeatsTheInscribedCentreUnderMonteCarlo) {
  // Off-grid predicate: the continuous union of the ellipses the mask samples. Paired errors.
  const grid::BaseGrid g{0.0, 0.0, 0.02, 60, 50};
  std::mt19937 rng(21);
  SuccessModelOptions o;
  std::normal_distribution<double> n(0.0, o.axisStd());
  int strictly = 0, masks = 0;
  for (int trial = 0; trial < 15; ++trial) {
    struct E {
      Eigen::Vector2d c;
      double a, b, yaw;
    };
    std::vector<E> es;
    std::uniform_real_distribution<double> ux(0.3, 0.9), uy(0.3, 0.7), ua(0.08, 0.3),
        uyaw(0, M_PI);
    grid::RegionMask m(g.size());
    for (int k = 0; k < 2; ++k) {
      es.push_back({{ux(rng), uy(rng)}, ua(rng), ua(rng), uyaw(rng)});
      m |= test::ellipseMask(g, es.back().c, es.back().a, es.back().b, es.back().yaw);
    }
    auto inside = [&](const Eigen::Vector2d& p) {
      for (const E& e : es) {
        const Eigen::Vector2d d = p - e.c;
        const double u = std::cos(e.yaw) * d.x() + std::sin(e.yaw) * d.y(),
                     v = -std::sin(e.yaw) * d.x() + std::cos(e.yaw) * d.y();
        if (u * u / (e.a * e.a) + v * v / (e.b * e.b) <= 1.0) return true;
      }
      return false;
    };
    const InscribedCircle c = inscribedCircle(g, m);
    const MaxSuccess best = maxSuccessCell(g, m, successMap(g, m, c.box, o), c.centre);
    std::mt19937_64 r64(trial);
    const int trials = 20000;
    long at_max = 0, at_centre = 0, differ = 0;
    for (int t = 0; t < trials; ++t) {
      const Eigen::Vector2d e(n(r64), n(r64));
      const bool a = inside(best.position + e), b = inside(c.centre + e);
      at_max += a;
      at_centre += b;
      differ += a != b;
    }
    // Paired difference: its standard error is at most sqrt(differ) / trials.
    const double se = std::sqrt(static_cast<double>(differ)) / trials;
    EXPECT_GE(static_cast<double>(at_max - at_centre) / trials, -3 * se) << trial;
    strictly += at_max > at_centre;
    ++masks;
  }
  EXPECT_GT(strictly, masks / 2);  // the argmax is mostly a real gain, not a tie
}

TEST(SuccessProbability, Validation) {
  const grid::BaseGrid g{0.0, 0.0, 0.02, 4, 4};
  SuccessModelOptions o;
  o.kernel_extent = 3.0;
  EXPECT_FALSE(o.validate().empty());
  EXPECT_THROW(successMap(g, grid::RegionMask(16, true), {0, 3, 0, 3}, o), InputError);
  o = {};
  EXPECT_THROW(successMap(g, grid::RegionMask(15, true), {0, 3, 0, 3}, o), InputError);
  EXPECT_THROW(successMap(g, grid::RegionMask(16, true), {0, 3, 0, 3}, o, -1), InputError);
  // sigma = 0: P is the mask itself.
  o.sigma = 0;
  grid::RegionMask m(16);
  m.set(5);
  const SuccessMap map = successMap(g, m, {0, 3, 0, 3}, o, 1);
  EXPECT_DOUBLE_EQ(map.at(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(map.at(2, 1), 0.0);
  EXPECT_DOUBLE_EQ(successProbabilityAt(g, m, {0, 3, 0, 3}, g.cellCentre(5), o), 1.0);
}

}  // namespace
}  // namespace baseplan::plan
