// Timings of the sequencing stages (paper Table I) on a synthetic paper_row9-like instance (with
// the success maps, and with the probability rule and the expected-time objective), the route
// heuristic's gap to Held-Karp, synthetic Table II robustness per update scheme, and the Monte
// Carlo success rate of the row's plan (centre vs centroid vs argmax, beside the model's P).
//
//   build/test/bench/bench_plan_stages --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
//
// Instance (test/core/plan/synthetic_regions.h): 9 trays in a row 0.5 m apart, each tray's region
// an ellipse of semi-axes 0.38 x 0.30 m 0.6 m in front of it, on a 350 x 150 grid of 0.02 m; per
// object (3 x 4 per tray) an ellipse shifted by the object's offset and shrinking with depth.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <string>

#include "baseplan/plan/execution_check.h"
#include "baseplan/plan/plan.h"
#include "baseplan/plan/update_schemes.h"
#include "core/plan/synthetic_regions.h"

namespace {

using namespace baseplan;
using namespace baseplan::plan;

struct Row9Fixture {
  test::Row9 row;
  std::vector<TrayMask> regions;
  std::vector<TrayMask> targets;
  IntersectionResult inter;
  std::vector<std::vector<int>> cand_trays;
  std::vector<Eigen::Vector2d> cand_pos;
  std::vector<int> ids;
  std::shared_ptr<FloorMap> floor;
  std::shared_ptr<FloorMap> pillars;  // floor plus three pillars between the row and start/goal

  Row9Fixture() {
    for (int i = 0; i < row.kTrays; ++i) {
      regions.push_back({i + 1, row.trayMask(i)});
      targets.push_back({i + 1, row.trayMask(i), row.kYaw, {}});
      ids.push_back(i + 1);
    }
    inter = enumerateIntersections(row.grid, regions);
    for (const auto& x : inter.intersections)
      if (x.robust) {
        cand_trays.push_back(x.trays);
        cand_pos.push_back(x.centre);
      }
    // The trays as tables (0.4 x 0.3 m) on the floor, 0.05 m cells, inflated by 0.30 m.
    floor = std::make_shared<FloorMap>(Eigen::Vector2d(-1.5, -2.0), Eigen::Vector2d(5.5, 1.0));
    for (int i = 0; i < row.kTrays; ++i) floor->addRect({row.trayCentre(i), {0.2, 0.15}, 0.0});
    pillars = std::make_shared<FloorMap>(*floor);
    for (double x : {0.5, 2.0, 3.5}) pillars->addCircle({{x, -1.2}, 0.05});
  }
};

const Row9Fixture& fixture() {
  static const Row9Fixture f;
  return f;
}

void BM_ExploreIntersections(benchmark::State& state) {
  const auto& f = fixture();
  double explore = 0, circles = 0, success = 0;
  for (auto _ : state) {
    IntersectionResult r = enumerateIntersections(f.row.grid, f.regions);
    explore += r.explore_s;
    circles += r.circles_s;
    success += r.success_s;
    benchmark::DoNotOptimize(r);
  }
  state.counters["and_ms"] = 1e3 * explore / state.iterations();
  state.counters["circles_ms"] = 1e3 * circles / state.iterations();
  state.counters["success_ms"] = 1e3 * success / state.iterations();
  state.counters["visited"] = f.inter.visited;
  state.counters["nonempty"] = f.inter.intersections.size();
}
BENCHMARK(BM_ExploreIntersections)->Unit(benchmark::kMillisecond);

void BM_RobustPositions(benchmark::State& state) {
  const auto& f = fixture();
  for (auto _ : state)
    for (const auto& x : f.inter.intersections)
      benchmark::DoNotOptimize(inscribedCircle(f.row.grid, x.mask));
  state.counters["circles"] = f.inter.intersections.size();
}
BENCHMARK(BM_RobustPositions)->Unit(benchmark::kMillisecond);

void BM_StopSelection(benchmark::State& state) {
  const auto& f = fixture();
  CoverResult c;
  for (auto _ : state) {
    c = minimumExactCovers(f.cand_trays, f.ids);
    benchmark::DoNotOptimize(c);
  }
  state.counters["min_stops"] = c.min_stops;
  state.counters["covers"] = c.covers.size();
  state.counters["candidates"] = f.cand_trays.size();
}
BENCHMARK(BM_StopSelection)->Unit(benchmark::kMillisecond);

template <int kFloor>
void BM_ShortestPath(benchmark::State& state) {
  const auto& f = fixture();
  const CoverResult c = minimumExactCovers(f.cand_trays, f.ids);
  const StraightLineDistance line;
  const FloorMapDistance floor(kFloor == 2 ? f.pillars : f.floor);
  const DistanceModel& d = kFloor ? static_cast<const DistanceModel&>(floor) : line;
  StopSelection s;
  for (auto _ : state) {
    s = selectStopsFromCovers(c, f.cand_pos, f.row.start(), f.row.goal(), d);
    benchmark::DoNotOptimize(s);
  }
  state.counters["route_m"] = s.route.length;
  state.counters["covers_routed"] = s.covers_evaluated;
}
BENCHMARK_TEMPLATE(BM_ShortestPath, 0)
    ->Name("BM_ShortestPath_StraightLine")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ShortestPath, 1)
    ->Name("BM_ShortestPath_FloorMap")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_ShortestPath, 2)
    ->Name("BM_ShortestPath_FloorMapPillars")
    ->Unit(benchmark::kMillisecond);

// The whole sequencing stage on the floor map; argument: 0 the paper's rule and objective (radius,
// inscribed centre, fewest stops), 1 the probability rule (0.95) at the argmax of P, 2 that and
// the expected-time objective over all covers.
void BM_PlanSequence_FloorMap(benchmark::State& state) {
  const auto& f = fixture();
  const FloorMapDistance floor(f.floor);
  PlanOptions o;
  if (state.range(0) >= 1) {
    o.intersections.rule = AcceptanceRule::kProbability;
    o.intersections.placement = StopPlacement::kMaxProbability;
  }
  if (state.range(0) >= 2) o.selection.objective = StopObjective::kExpectedTime;
  Plan p;
  for (auto _ : state) {
    p = planSequence(f.row.grid, f.targets, f.row.start(), f.row.goal(), floor, o);
    benchmark::DoNotOptimize(p);
  }
  state.counters["stops"] = p.stops.size();
  state.counters["route_m"] = p.route_length;
  state.counters["mean_radius_m"] = p.meanInscribedRadius();
  state.counters["plan_p"] = p.success;
  state.counters["expected_time_s"] = p.expected_time.total();
  state.counters["covers_routed"] = p.covers_evaluated;
  state.counters["success_ms"] = 1e3 * p.timings.success_s;
}
BENCHMARK(BM_PlanSequence_FloorMap)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

Eigen::MatrixXd randomInstance(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 10);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n + 2; ++i) p.emplace_back(u(rng), u(rng));
  return StraightLineDistance().matrix(p);
}

void BM_HeldKarp(benchmark::State& state) {
  const Eigen::MatrixXd d = randomInstance(static_cast<int>(state.range(0)), 1);
  RouteOptions o;
  o.method = RouteOptions::Method::kExact;
  for (auto _ : state) benchmark::DoNotOptimize(orderStops(d, o));
}
BENCHMARK(BM_HeldKarp)
    ->Arg(8)
    ->Arg(12)
    ->Arg(16)
    ->Arg(20)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_Heuristic(benchmark::State& state) {
  const Eigen::MatrixXd d = randomInstance(static_cast<int>(state.range(0)), 1);
  RouteOptions o;
  o.method = RouteOptions::Method::kHeuristic;
  for (auto _ : state) benchmark::DoNotOptimize(orderStops(d, o));
}
BENCHMARK(BM_Heuristic)->Arg(8)->Arg(12)->Arg(16)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

// Gap of the heuristic (default options) to Held-Karp over 5 random instances per size.
void BM_HeuristicGap(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  double worst = 0, mean = 0;
  int optimal = 0;
  for (auto _ : state) {
    worst = mean = 0;
    optimal = 0;
    for (std::uint64_t seed = 100; seed < 105; ++seed) {
      const Eigen::MatrixXd d = randomInstance(n, seed);
      RouteOptions e, h;
      e.method = RouteOptions::Method::kExact;
      h.method = RouteOptions::Method::kHeuristic;
      const double le = orderStops(d, e).length, lh = orderStops(d, h).length;
      const double gap = lh / le - 1;
      worst = std::max(worst, gap);
      mean += gap / 5;
      optimal += gap < 1e-9;
    }
  }
  state.counters["gap_mean_pct"] = 100 * mean;
  state.counters["gap_worst_pct"] = 100 * worst;
  state.counters["optimal_of_5"] = optimal;
}
BENCHMARK(BM_HeuristicGap)->Arg(12)->Arg(16)->Arg(20)->Unit(benchmark::kSecond)->Iterations(1);

std::vector<TrayObjectMasks> trayObjectMasks(const test::Row9& row) {
  std::vector<TrayObjectMasks> trays;
  for (int i = 0; i < row.kTrays; ++i) {
    TrayObjectMasks t;
    t.tray_id = i + 1;
    t.yaw = row.kYaw;
    for (int j = 0; j < 12; ++j) t.object_masks.push_back(row.objectMask(i, j));
    trays.push_back(std::move(t));
  }
  return trays;
}

// Synthetic Table II: average robustness per regular scheme (straight-line distances); second
// argument: the update schemes' UpdateStops (0 fewest, 1 static count).
void BM_SchemeRobustness(benchmark::State& state) {
  const test::Row9 row;
  const auto trays = trayObjectMasks(row);
  const Scheme scheme = static_cast<Scheme>(state.range(0));
  const UpdateStops update = static_cast<UpdateStops>(state.range(1));
  SchemeResult r;
  for (auto _ : state)
    r = runRegularScheme(scheme, row.grid, trays, row.start(), row.goal(), StraightLineDistance(),
                         {}, update);
  state.SetLabel(std::string(toString(scheme)) + " " + toString(update));
  state.counters["avg_robustness_m"] = r.average_robustness;
  double stops = 0;
  for (const auto& round : r.rounds) stops += round.plan.stops.size();
  state.counters["mean_stops"] = stops / r.rounds.size();
}
BENCHMARK(BM_SchemeRobustness)
    ->Args({static_cast<int>(Scheme::kRegAll), 0})
    ->Args({static_cast<int>(Scheme::kRegUpdateR), 0})
    ->Args({static_cast<int>(Scheme::kRegUpdateT), 0})
    ->Args({static_cast<int>(Scheme::kRegUpdateR), 1})
    ->Args({static_cast<int>(Scheme::kRegUpdateT), 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// The Monte Carlo execution check (sigma 0.10 m, 10000 trials) timed, and its figures as counters:
// whole-plan and mean per-stop success at the inscribed centres and at the centroids, the
// centroids' mean offset, the mean radius.
template <typename Predicate>
ExecutionCheck measureExecutionCheck(benchmark::State& state, const Plan& plan,
                                     const Predicate& pred) {
  ExecutionCheckOptions o;
  o.sigma = 0.10;
  o.trials = 10000;
  ExecutionCheck r;
  for (auto _ : state) r = checkExecution(plan, pred, o);
  state.counters["stops"] = plan.stops.size();
  state.counters["plan_success_centre"] = r.plan_success_centre;
  state.counters["plan_success_centroid"] = r.plan_success_naive;
  double mc = 0, mn = 0, off = 0;
  for (size_t k = 0; k < r.stops.size(); ++k) {
    mc += r.stops[k].success_centre / r.stops.size();
    mn += r.stops[k].success_naive / r.stops.size();
    off += (plan.stops[k].naive_position - plan.stops[k].position).norm() / r.stops.size();
  }
  state.counters["stop_success_centre"] = mc;
  state.counters["stop_success_centroid"] = mn;
  state.counters["centroid_offset_m"] = off;
  state.counters["mean_radius_m"] = plan.meanInscribedRadius();
  return r;
}

// Monte Carlo execution check of the Reg/ALL row plan at sigma = 0.10 m. Off-grid predicate: an
// object is graspable when the base lies inside that object's (continuous) ellipse.
void BM_ExecutionCheck(benchmark::State& state) {
  const test::Row9 row;
  const auto trays = trayObjectMasks(row);
  const SchemeResult all = runRegularScheme(Scheme::kRegAll, row.grid, trays, row.start(),
                                            row.goal(), StraightLineDistance());
  const Plan& plan = all.rounds[0].plan;
  const auto pred = [&](const Eigen::Vector2d& p, double, int tray_id, int j) {
    const Eigen::Vector2d o = row.objectOffset(j);
    const Eigen::Vector2d c = row.regionCentre(tray_id - 1) + Eigen::Vector2d(o.x(), 0.0);
    const double a = 0.50 + 0.2 * (0.08 - o.y()), b = 0.30 + 0.25 * (0.08 - o.y());
    const Eigen::Vector2d d = p - c;
    return d.x() * d.x() / (a * a) + d.y() * d.y() / (b * b) <= 1.0;
  };
  const ExecutionCheck r = measureExecutionCheck(state, plan, pred);
}
BENCHMARK(BM_ExecutionCheck)->Unit(benchmark::kMillisecond)->Iterations(1);

// Same check on asymmetric regions, where the centroid and the inscribed centre differ: each
// tray's region is its ellipse plus a lobe (semi-axes 0.22 x 0.16 m) 0.16 m to the side and 0.34 m
// further from the tray. Tray-level predicate: the base inside the continuous shape.
void BM_ExecutionCheckLobed(benchmark::State& state) {
  const test::Row9 row;
  auto inside = [&](const Eigen::Vector2d& p, int i) {
    const Eigen::Vector2d c = row.regionCentre(i);
    const Eigen::Vector2d d1 = p - c, d2 = p - (c + Eigen::Vector2d(0.16, -0.34));
    return d1.x() * d1.x() / (0.38 * 0.38) + d1.y() * d1.y() / (0.30 * 0.30) <= 1.0 ||
           d2.x() * d2.x() / (0.22 * 0.22) + d2.y() * d2.y() / (0.16 * 0.16) <= 1.0;
  };
  std::vector<TrayMask> targets;
  for (int i = 0; i < row.kTrays; ++i) {
    grid::RegionMask m = row.trayMask(i);
    m |=
        test::ellipseMask(row.grid, row.regionCentre(i) + Eigen::Vector2d(0.16, -0.34), 0.22, 0.16);
    targets.push_back({i + 1, m, row.kYaw, {}});
  }
  const Plan plan =
      planSequence(row.grid, targets, row.start(), row.goal(), StraightLineDistance());
  const auto pred = [&](const Eigen::Vector2d& p, double, int tray_id, int) {
    return inside(p, tray_id - 1);
  };
  const ExecutionCheck r = measureExecutionCheck(state, plan, pred);
  // The model's P (success_probability.h) beside the Monte Carlo fractions.
  double pc = 0, pm = 0, mx = 0;
  for (size_t k = 0; k < r.stops.size(); ++k) {
    pc += plan.stops[k].p_centre / r.stops.size();
    pm += plan.stops[k].p_max / r.stops.size();
    mx += r.stops[k].success_max / r.stops.size();
  }
  state.counters["model_p_centre"] = pc;
  state.counters["model_p_max"] = pm;
  state.counters["stop_success_max"] = mx;
  state.counters["plan_success_max"] = r.plan_success_max;
  state.counters["model_plan_p"] = plan.success;
}
BENCHMARK(BM_ExecutionCheckLobed)->Unit(benchmark::kMillisecond)->Iterations(1);

// The cover search truncated at max_covers (default 100,000) on 16 trays in a row 0.5 m apart where
// every pair is usable (a pair stops midway, 0.2 m in front; 15!! = 2,027,025 minimum covers):
// route length for three numberings of the same problem, searched in index order
// (minimumExactCovers + selectStopsFromCovers, what planSequence did before) and in the canonical
// order of selectStops. Argument: the numbering's seed (0: identity).
void BM_TruncatedCoverNumbering(benchmark::State& state) {
  const int n = 16;
  std::vector<int> perm(n);
  for (int i = 0; i < n; ++i) perm[i] = i;
  std::mt19937 rng(static_cast<unsigned>(state.range(0)));
  if (state.range(0) > 0) std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<std::vector<int>> trays;
  std::vector<Eigen::Vector2d> pos;
  std::vector<int> ids(n);
  for (int i = 0; i < n; ++i) ids[i] = perm[i];
  std::vector<std::pair<std::vector<int>, Eigen::Vector2d>> cand;
  for (int i = 0; i < n; ++i) cand.push_back({{perm[i]}, {0.5 * i, 0.0}});
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      std::vector<int> t{perm[i], perm[j]};
      std::sort(t.begin(), t.end());
      cand.push_back({t, {0.25 * (i + j), -0.2}});
    }
  if (state.range(0) > 0) std::shuffle(cand.begin(), cand.end(), rng);
  for (const auto& [t, p] : cand) {
    trays.push_back(t);
    pos.push_back(p);
  }
  const Eigen::Vector2d start(-1, -1), goal(8.5, -1);
  const StraightLineDistance d;
  double index_order = 0, canonical = 0;
  bool truncated = false;
  for (auto _ : state) {
    const CoverResult covers = minimumExactCovers(trays, ids);
    index_order = selectStopsFromCovers(covers, pos, start, goal, d).route.length;
    const StopSelection s = selectStops(trays, pos, ids, start, goal, d);
    canonical = s.route.length;
    truncated = s.truncated && covers.truncated;
  }
  state.counters["route_index_order_m"] = index_order;
  state.counters["route_canonical_m"] = canonical;
  state.counters["truncated"] = truncated;
}
BENCHMARK(BM_TruncatedCoverNumbering)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
