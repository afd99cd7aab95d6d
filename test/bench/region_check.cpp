// Region checks of the analytic IK against the database methods and against a fine search, on a
// scenario (paper_row9, paper_exp1, ...). Not Google Benchmark timings: a program printing its
// findings (the benchmark glob of test/bench builds it as bench_region_check).
//
//   bench_region_check compare SCENARIO [TODAY_REGIONS_JSON]
//     Regions of `analytic` with the paper-resolution database's resources and with a coarse
//     in-memory database's (the analytic IK does not read the database: the masks must be equal),
//     and of `query_refined` (paper-resolution database, witnesses kept). Per tray: cells only one
//     method has (tray and object masks). Every (object, cell) that query_refined has and analytic
//     lacks is diagnosed: its witness refined exactly (Ceres, 1e-6 m / 1e-5 rad) and checked in a
//     fresh collision scene; if exact, the analytic solution of the same branch at the witness's
//     free-joint value, and the free-joint window around it in which that branch stays within the
//     limits and collision-free (scanned every 1e-4 rad). Every (object, cell) that analytic has
//     and query_refined lacks is confirmed on analytic's witness (Ceres refinement from it, exact
//     FK, a fresh FCL scene). With TODAY_REGIONS_JSON (compute_regions' regions.json of main, e.g.
//     query_refined), tray masks are compared with it too.
//
//   bench_region_check complete SCENARIO
//     Completeness: cells just outside each tray's region (in its sampling domain, within
//     BASEPLAN_RING cells of the region, default 4), up to BASEPLAN_SAMPLES per tray (default 500,
//     every ring cell when fewer), each searched for the objects whose mask lacks the cell: every
//     grasp, the analytic IK at free-joint values lo + (k + 1/2) BASEPLAN_FINE_STEP (default
//     0.0013 rad, a grid offset from the solver's) and both ends of the free joint's range, every
//     branch, the full collision check. A cell where every target object is then graspable is a
//     tray-level miss; an (object, cell) found feasible is an object-level miss. Each miss is
//     confirmed by the independent check (Ceres + FK + a fresh FCL scene).
//
// Environment: BASEPLAN_PAPER_DB (default /work/ref/fetch_t038.bpdb), BASEPLAN_PADDING (default 0),
// BASEPLAN_BASE_HEIGHT (default 0), BASEPLAN_FREE_STEP (analytic's sampling step, default the
// RegionIkOptions default), BASEPLAN_BORDER_STEP (analytic's border search step, default the
// RegionIkOptions default, 0: off), BASEPLAN_REACH_TOLERANCE ("M,RAD": analytic's grasp tolerance
// at the reach limit, default the RegionIkOptions default; "0,0": exact grasps only),
// BASEPLAN_THREADS (default 2). Confirmations count exact ones and those within that tolerance
// (no exact solution near the witness; its own FK within the tolerance) separately.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <string>
#include <thread>

#include "baseplan/common/pose.h"
#include "baseplan/ik/analytic_ik.h"
#include "baseplan/ik/ceres_refine.h"
#include "baseplan/pipeline/planning_resources.h"
#include "baseplan/pipeline/region_cache.h"
#include "baseplan/pipeline/scenario_regions.h"
#include "baseplan/region/region_builder.h"
#include "baseplan/region/region_io.h"
#include "baseplan/robot/arm_chain.h"
#include "baseplan/scene/allowed_collisions.h"
#include "baseplan/scene/collision_scene.h"
#include "baseplan/scene/scenario_loader.h"
#include "witness_check.h"

namespace bp = baseplan;

namespace {

std::string env(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

using CellKey = std::pair<long, long>;
CellKey keyOf(const bp::region::RegionSet& r, int c) {
  const Eigen::Vector2d p = r.grid.cellCentre(c);
  return {std::lround(p.x() / r.grid.step), std::lround(p.y() / r.grid.step)};
}
std::set<CellKey> cellsOf(const bp::region::RegionSet& r, const bp::region::RegionMask& m) {
  std::set<CellKey> out;
  for (int c = 0; c < r.grid.size(); ++c)
    if (m.test(c)) out.insert(keyOf(r, c));
  return out;
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double load1() {
  std::ifstream f("/proc/loadavg");
  double l = 0;
  f >> l;
  return l;
}

struct World {
  bp::scene::Scenario scenario;
  bp::pipeline::PlanningResources paper, coarse;
  double padding = 0, base_height = 0;
  int threads = 2;
};

World makeWorld(const std::string& scenario_path) {
  World w;
  w.scenario = bp::scene::loadScenario(scenario_path);
  w.padding = std::stod(env("BASEPLAN_PADDING", "0"));
  w.base_height = std::stod(env("BASEPLAN_BASE_HEIGHT", "0"));
  w.threads = std::stoi(env("BASEPLAN_THREADS", "2"));
  w.scenario.robot.padding = w.padding;
  w.scenario.robot.base_height = w.base_height;
  bp::pipeline::DatabaseOptions paper;
  paper.path = env("BASEPLAN_PAPER_DB", "/work/ref/fetch_t038.bpdb");
  w.paper = bp::pipeline::loadPlanningResources(w.scenario, paper);
  bp::pipeline::DatabaseOptions coarse;  // the apps' in-memory default
  coarse.threads = w.threads;
  w.coarse = bp::pipeline::loadPlanningResources(w.scenario, coarse);
  return w;
}

bp::pipeline::RegionIkOptions ikOptions(bp::pipeline::RegionIk method) {
  bp::pipeline::RegionIkOptions o;
  o.method = method;
  if (const char* s = std::getenv("BASEPLAN_FREE_STEP"); s && *s) o.free_joint_step = std::stod(s);
  if (const char* s = std::getenv("BASEPLAN_BORDER_STEP"); s && *s)
    o.border_free_joint_step = std::stod(s);
  if (const char* s = std::getenv("BASEPLAN_REACH_TOLERANCE"); s && *s) {
    const std::string v = s;
    const size_t comma = v.find(',');
    o.reach_position_tolerance = std::stod(v.substr(0, comma));
    o.reach_orientation_tolerance =
        comma == std::string::npos ? 0.0 : std::stod(v.substr(comma + 1));
  }
  return o;
}

// The independent check of one (object, cell) witness (witness_check.h), with the grasp tolerance
// of the regions' analytic IK (RegionIkOptions::reach_*_tolerance).
using bp::bench::Confirmation;
struct Independent {
  const World& world;
  std::shared_ptr<const bp::scene::CollisionScene> fresh;
  std::unique_ptr<bp::validity::CheckerScratch> scratch;
  bp::robot::ArmChain chain;
  bp::pipeline::RegionIkOptions tolerance = ikOptions(bp::pipeline::RegionIk::kAnalytic);
  explicit Independent(const World& w)
      : world(w),
        fresh(bp::scene::makeCollisionScene(w.paper.model, w.scenario, 0, w.padding)),
        scratch(fresh->makeScratch()),
        chain(*w.paper.model) {}
  Confirmation check(const bp::region::RegionProblem& problem, const bp::region::ObjectRegion& orr,
                     const Eigen::Vector2d& p, double yaw, const Eigen::Isometry3d& X_BaseGrasp,
                     const Eigen::VectorXd& q, int grasp, Eigen::VectorXd* exact = nullptr) {
    const Eigen::Isometry3d X_MapBase = bp::region::basePose(problem, p.x(), p.y(), yaw);
    bp::validity::GraspContext context{
        orr.global_object,
        problem.trays[orr.tray].objects[orr.object].grasps.grasps[grasp].opening_width};
    return bp::bench::checkWitness(chain, *fresh, *scratch, X_MapBase, X_BaseGrasp, q, context,
                                   tolerance.reach_position_tolerance,
                                   tolerance.reach_orientation_tolerance, exact);
  }
};

double jointDistance(const bp::robot::ArmChain& chain, const Eigen::VectorXd& a,
                     const Eigen::VectorXd& b) {
  double d = 0;
  for (int i = 0; i < chain.dof(); ++i) {
    double di = a[i] - b[i];
    if (chain.joints()[i].continuous) di = std::remainder(di, 2 * M_PI);
    d = std::max(d, std::abs(di));
  }
  return d;
}

// The free-joint window around `q` in which its analytic branch stays within the limits and free of
// collision, scanned every `step` up to `span` on each side. reason: "limit", "collision" or "span".
struct Window {
  double lo = 0, hi = 0;
  std::string lo_reason, hi_reason;
};
Window scanWindow(const bp::ik::AnalyticIk& ik, const bp::robot::ArmChain& chain,
                  const bp::validity::ConfigurationChecker& checker,
                  bp::validity::CheckerScratch& scratch, const Eigen::Isometry3d& X_MapBase,
                  const Eigen::Isometry3d& X_BaseGrasp, const bp::validity::GraspContext& context,
                  const Eigen::VectorXd& q, double step, double span) {
  Window w;
  for (int side : {-1, 1}) {
    Eigen::VectorXd prev = q;
    double v = q[0], last_ok = q[0];
    std::string reason = "span";
    bp::ik::AnalyticSolutions s;
    while (std::abs(v - q[0]) < span) {
      v += side * step;
      ik.solveAt(X_BaseGrasp, v, s);
      int best = -1;
      double best_d = 0.05;
      for (int k = 0; k < s.count; ++k) {
        const double d = jointDistance(chain, s.q[k], prev);
        if (d < best_d) best_d = d, best = k;
      }
      if (best < 0) {
        reason = "limit";
        break;
      }
      prev = s.q[best];
      if (!checker.isCollisionFree(X_MapBase, prev, bp::ik::kNoConfigId, context, scratch)) {
        reason = static_cast<const bp::scene::CollisionScene&>(checker).isSelfCollisionFree(
                     prev, bp::ik::kNoConfigId, scratch)
                     ? "scene"
                     : "self";
        break;
      }
      last_ok = v;
    }
    (side < 0 ? w.lo : w.hi) = last_ok;
    (side < 0 ? w.lo_reason : w.hi_reason) = reason;
  }
  return w;
}

int compare(const std::string& scenario_path, const std::string& today_json) {
  const World world = makeWorld(scenario_path);
  std::printf("scenario %s, padding %.4f m, base height %.4f m, %d threads\n",
              world.scenario.name.c_str(), world.padding, world.base_height, world.threads);
  bp::region::RegionOptions options;
  options.grid_step = 0.02;
  options.threads = world.threads;
  options.keep_witnesses = true;
  // Analytic with each database's resources.
  const bp::pipeline::ScenarioRegionContext an_paper(
      world.scenario, world.paper, ikOptions(bp::pipeline::RegionIk::kAnalytic));
  const bp::pipeline::ScenarioRegionContext an_coarse(
      world.scenario, world.coarse, ikOptions(bp::pipeline::RegionIk::kAnalytic));
  double l0 = load1();
  auto t0 = std::chrono::steady_clock::now();
  const bp::region::RegionSet A = an_paper.compute(options);
  std::printf("analytic (paper-resolution db resources): %.2f s, load %.2f\n", seconds(t0), l0);
  l0 = load1();
  t0 = std::chrono::steady_clock::now();
  const bp::region::RegionSet A2 = an_coarse.compute(options);
  std::printf("analytic (coarse in-memory db resources): %.2f s, load %.2f\n", seconds(t0), l0);
  bool same = A.grid.nx == A2.grid.nx && A.grid.ny == A2.grid.ny &&
              A.grid.origin_x == A2.grid.origin_x && A.grid.origin_y == A2.grid.origin_y;
  int differing_objects = 0;
  for (size_t o = 0; o < A.objects.size(); ++o)
    differing_objects += !(A.objects[o].mask == A2.objects[o].mask);
  int differing_trays = 0;
  for (size_t t = 0; t < A.trays.size(); ++t) differing_trays += !(A.trays[t].mask == A2.trays[t].mask);
  std::printf("analytic paper-db vs coarse-db: same grid %s, %d/%zu object masks and %d/%zu tray "
              "masks differ\n",
              same ? "yes" : "no", differing_objects, A.objects.size(), differing_trays,
              A.trays.size());

  const bp::pipeline::ScenarioRegionContext qr(
      world.scenario, world.paper, ikOptions(bp::pipeline::RegionIk::kQueryRefined));
  l0 = load1();
  t0 = std::chrono::steady_clock::now();
  const bp::region::RegionSet Q = qr.compute(options);
  std::printf("query_refined (paper-resolution db): %.2f s, load %.2f\n", seconds(t0), l0);

  // Today's tray masks (main's compute_regions output).
  std::map<std::string, std::set<CellKey>> today;
  if (!today_json.empty()) {
    std::ifstream f(today_json);
    const nlohmann::json j = nlohmann::json::parse(f);
    bp::region::RegionSet T;
    T.grid.origin_x = j["grid"]["origin_x"];
    T.grid.origin_y = j["grid"]["origin_y"];
    T.grid.step = j["grid"]["step"];
    T.grid.nx = j["grid"]["nx"];
    T.grid.ny = j["grid"]["ny"];
    for (const auto& t : j["trays"])
      today[t["id"]] = cellsOf(T, bp::region::decodeRle(t["rle"].get<std::vector<int>>(),
                                                        T.grid.size()));
    for (const auto& o : j["objects"])
      today[o["tray"].get<std::string>() + "/" + o["id"].get<std::string>()] = cellsOf(
          T, bp::region::decodeRle(o["rle"].get<std::vector<int>>(), T.grid.size()));
  }

  Independent independent(world);
  const auto& ik = static_cast<const bp::ik::AnalyticIk&>(an_paper.ik());
  const bp::robot::ArmChain chain(*world.paper.model);
  auto scratch = an_paper.checker().makeScratch();
  std::printf("\n%-6s %8s %8s %8s | %7s %7s | %9s %9s %9s | %8s %8s\n", "tray", "analytic",
              "q_refnd", "today", "only_q", "only_a", "obj_onlyq", "obj_onlya", "confirmed",
              "today-a", "a-today");
  int total_only_q = 0, total_only_a = 0, total_today_missing = 0, total_confirmed_tol = 0;
  struct Missing {
    std::string what;
    Eigen::Vector2d p;
  };
  std::map<std::string, int> diagnosis;
  std::vector<std::string> examples;
  int tray_cells_genuine = 0, tray_cells_inexact = 0;
  for (size_t t = 0; t < A.trays.size(); ++t) {
    const auto& ta = A.trays[t];
    const auto& tq = *Q.tray(ta.tray_id);
    std::map<std::pair<int, CellKey>, bool> genuine;  // (object, cell) only in Q: exact?
    const auto ca = cellsOf(A, ta.mask), cq = cellsOf(Q, tq.mask);
    int only_q = 0, only_a = 0;
    for (const auto& c : cq) only_q += !ca.count(c);
    for (const auto& c : ca) only_a += !cq.count(c);
    int obj_only_q = 0, obj_only_a = 0, confirmed = 0, confirmed_tol = 0;
    int today_minus_a = -1, a_minus_today = -1;
    if (today.count(ta.tray_id)) {
      today_minus_a = a_minus_today = 0;
      for (const auto& c : today[ta.tray_id]) today_minus_a += !ca.count(c);
      for (const auto& c : ca) a_minus_today += !today[ta.tray_id].count(c);
      total_today_missing += today_minus_a;
    }
    for (const auto& oa : A.objects) {
      if (oa.tray != ta.tray) continue;
      const bp::region::ObjectRegion& oq = *Q.object(oa.tray, oa.object);
      const auto sa = cellsOf(A, oa.mask), sq = cellsOf(Q, oq.mask);
      // Extra analytic cells: confirmed independently.
      for (const auto& [cell, w] : oa.witnesses) {
        if (sq.count(keyOf(A, cell))) continue;
        ++obj_only_a;
        const Confirmation how = independent.check(an_paper.problem(), oa, A.grid.cellCentre(cell),
                                                   ta.yaw, w.X_BaseGrasp, w.q, w.grasp);
        confirmed += how != Confirmation::kNotConfirmed;
        confirmed_tol += how == Confirmation::kWithinTolerance;
      }
      // Cells only query_refined has: diagnosed.
      for (const auto& [cell, w] : oq.witnesses) {
        if (sa.count(keyOf(Q, cell))) continue;
        ++obj_only_q;
        const Eigen::Vector2d p = Q.grid.cellCentre(cell);
        Eigen::VectorXd exact;
        const bool ok = independent.check(qr.problem(), oq, p, ta.yaw, w.X_BaseGrasp, w.q, w.grasp,
                                          &exact) == Confirmation::kExact;
        std::string d;
        char line[512];
        if (!ok) {
          const bp::ik::RefineResult r = bp::ik::refineIk(chain, w.X_BaseGrasp, w.q);
          d = r.converged() ? "exact solution in collision" : "no exact solution near witness";
          std::snprintf(line, sizeof line, "%s/%s (%.2f, %.2f): %s (witness pos err %.2e m)",
                        ta.tray_id.c_str(), oq.object_id.c_str(), p.x(), p.y(), d.c_str(),
                        (chain.tipPose(w.q).translation() - w.X_BaseGrasp.translation()).norm());
        } else {
          bp::ik::AnalyticSolutions s;
          ik.solveAt(w.X_BaseGrasp, exact[0], s);
          int match = -1;
          for (int k = 0; k < s.count; ++k)
            if (jointDistance(chain, s.q[k], exact) < 1e-3) match = k;
          const Eigen::Isometry3d X_MapBase =
              bp::region::basePose(an_paper.problem(), p.x(), p.y(), ta.yaw);
          bp::validity::GraspContext context{
              oq.global_object,
              qr.problem().trays[oq.tray].objects[oq.object].grasps.grasps[w.grasp].opening_width};
          if (match < 0) {
            d = "analytic lacks the branch at the witness's free value";
            std::snprintf(line, sizeof line, "%s/%s (%.2f, %.2f): %s", ta.tray_id.c_str(),
                          oq.object_id.c_str(), p.x(), p.y(), d.c_str());
          } else {
            const Window win = scanWindow(ik, chain, an_paper.checker(), *scratch, X_MapBase,
                                          w.X_BaseGrasp, context, s.q[match], 1e-4, 0.3);
            const std::vector<double> samples = ik.freeJointSamples(w.X_BaseGrasp);
            int inside = 0;
            for (double v : samples) inside += v >= win.lo && v <= win.hi;
            d = inside ? "a sample lies in the window" : "window between samples";
            d += " (" + win.lo_reason + "/" + win.hi_reason + ")";
            Eigen::IOFormat fmt(4, 0, " ", " ", "", "", "[", "]");
            std::ostringstream qs;
            qs << s.q[match].transpose().format(fmt);
            std::snprintf(line, sizeof line,
                          "%s/%s (%.2f, %.2f) grasp %d: %s: window [%.4f, %.4f] width %.4f rad, "
                          "q %s",
                          ta.tray_id.c_str(), oq.object_id.c_str(), p.x(), p.y(), w.grasp,
                          d.c_str(), win.lo, win.hi, win.hi - win.lo, qs.str().c_str());
          }
        }
        ++diagnosis[d];
        genuine[{oq.object, keyOf(Q, cell)}] = ok;
        if (examples.size() < 60) examples.push_back(line);
      }
    }
    // Tray cells only query_refined has: genuine when every object analytic lacks there has an
    // exact collision-free solution (the independent check of query_refined's witness).
    for (const auto& c : cq) {
      if (ca.count(c)) continue;
      bool all = true;
      for (int o : ta.target_objects) {
        const auto it = genuine.find({o, c});
        if (it != genuine.end() && !it->second) all = false;
      }
      (all ? tray_cells_genuine : tray_cells_inexact)++;
    }
    total_only_q += only_q;
    total_only_a += only_a;
    total_confirmed_tol += confirmed_tol;
    std::printf("%-6s %8.4f %8.4f %8s | %7d %7d | %9d %9d %9d | %8d %8d\n", ta.tray_id.c_str(),
                A.area(ta.mask), Q.area(tq.mask),
                today.count(ta.tray_id)
                    ? std::to_string(today[ta.tray_id].size() * 0.0004).substr(0, 6).c_str()
                    : "-",
                only_q, only_a, obj_only_q, obj_only_a, confirmed, today_minus_a, a_minus_today);
  }
  std::printf("\ntray cells only query_refined has: %d; only analytic has: %d; today's tray cells "
              "analytic lacks: %d\n",
              total_only_q, total_only_a, total_today_missing);
  std::printf("of the tray cells only query_refined has: %d with an exact collision-free solution "
              "for every object analytic lacks there, %d where some object has none (query_refined "
              "accepted its 0.5 mm / 5 mrad DLS tolerance)\n",
              tray_cells_genuine, tray_cells_inexact);
  std::printf(
      "of the (object, cell) pairs only analytic has, confirmed only within the grasp "
      "tolerance (no exact solution): %d\n",
      total_confirmed_tol);
  std::printf("\ndiagnosis of the (object, cell) pairs only query_refined has:\n");
  for (const auto& [d, n] : diagnosis) std::printf("  %5d  %s\n", n, d.c_str());
  for (const auto& e : examples) std::printf("  %s\n", e.c_str());
  return 0;
}

// A fine search for (object, cell): every grasp with a collision-free tip, the analytic IK at
// free-joint values every `step` over the free joint's range (plus both ends), every branch, the
// full collision check at X_MapBase. Returns whether a feasible configuration exists (written to
// q, grasp).
bool fineSearch(const bp::pipeline::ScenarioRegionContext& ctx, const bp::ik::AnalyticIk& ik,
                const bp::region::TrayTask& task, int object, const Eigen::Isometry3d& X_MapBase,
                double step, bp::validity::CheckerScratch& scratch, Eigen::VectorXd& q,
                int& grasp, Eigen::Isometry3d& X_BaseGrasp) {
  const bp::robot::ArmChain& chain = ctx.resources().model->armChain();
  const int f = ik.structure().free_joint;
  const double lo = f >= 0 ? chain.joints()[f].lower : 0.0, hi = f >= 0 ? chain.joints()[f].upper : 0.0;
  const auto& o = task.objects[object];
  bp::ik::AnalyticSolutions sols;
  for (size_t g = 0; g < o.grasps.grasps.size(); ++g) {
    const Eigen::Isometry3d X_MapGrasp =
        task.X_MapTray * o.X_TrayObject * o.grasps.grasps[g].X_ObjectGrasp;
    const Eigen::Isometry3d X = X_MapBase.inverse() * X_MapGrasp;
    if (!ik.mayHaveCandidates(X)) continue;
    bp::validity::GraspContext context{o.global_index, o.grasps.grasps[g].opening_width};
    // Values lo + (k + 1/2) step and both ends: a grid offset from the solver's own samples.
    const int n = f >= 0 ? static_cast<int>(std::floor((hi - lo) / step)) + 2 : 1;
    for (int k = 0; k <= n; ++k) {
      const double v = f < 0 ? 0.0 : k == n ? lo : std::min(hi, lo + (k + 0.5) * step);
      ik.solveAt(X, v, sols);
      for (int s = 0; s < sols.count; ++s)
        if (ctx.checker().isArmCollisionFree(X_MapBase, sols.q[s], bp::ik::kNoConfigId, context,
                                             scratch)) {
          q = sols.q[s];
          grasp = static_cast<int>(g);
          X_BaseGrasp = X;
          return true;
        }
    }
  }
  return false;
}

// Completeness (see the top of the file).
int complete(const std::string& scenario_path) {
  const World world = makeWorld(scenario_path);
  const int ring = std::stoi(env("BASEPLAN_RING", "4"));
  const int samples = std::stoi(env("BASEPLAN_SAMPLES", "500"));
  const double step = std::stod(env("BASEPLAN_FINE_STEP", "0.0013"));
  const bp::pipeline::ScenarioRegionContext an(world.scenario, world.paper,
                                               ikOptions(bp::pipeline::RegionIk::kAnalytic));
  const auto& ik = static_cast<const bp::ik::AnalyticIk&>(an.ik());
  bp::region::RegionOptions options;
  options.grid_step = 0.02;
  options.threads = world.threads;
  const auto t0 = std::chrono::steady_clock::now();
  const bp::region::RegionSet r = an.compute(options);
  std::printf("scenario %s: analytic regions %.2f s (free step %.3f rad), fine search every %.4f "
              "rad, ring %d cells, up to %d cells per tray, padding %.4f, base height %.4f\n",
              world.scenario.name.c_str(), seconds(t0), ik.options().free_joint_step, step, ring,
              samples, world.padding, world.base_height);
  // Work list: (tray slot, cell).
  std::vector<std::pair<int, int>> cells;
  std::vector<int> per_tray(r.trays.size(), 0);
  for (size_t t = 0; t < r.trays.size(); ++t) {
    const auto& tr = r.trays[t];
    std::vector<int> ring_cells;
    for (int c = 0; c < r.grid.size(); ++c) {
      if (!tr.domain.test(c) || tr.mask.test(c)) continue;
      bool near = false;
      for (int dy = -ring; dy <= ring && !near; ++dy)
        for (int dx = -ring; dx <= ring && !near; ++dx) {
          const int jx = r.grid.ix(c) + dx, jy = r.grid.iy(c) + dy;
          if (jx >= 0 && jy >= 0 && jx < r.grid.nx && jy < r.grid.ny &&
              tr.mask.test(r.grid.index(jx, jy)))
            near = true;
        }
      if (near) ring_cells.push_back(c);
    }
    std::mt19937 rng(static_cast<unsigned>(17 + t));
    std::shuffle(ring_cells.begin(), ring_cells.end(), rng);
    if (static_cast<int>(ring_cells.size()) > samples) ring_cells.resize(samples);
    per_tray[t] = static_cast<int>(ring_cells.size());
    for (int c : ring_cells) cells.emplace_back(static_cast<int>(t), c);
  }
  struct Result {
    int base_collides = 0, tray_miss = 0, object_tested = 0, object_miss = 0, confirmed = 0;
  };
  std::vector<Result> results(r.trays.size());
  std::vector<std::string> examples;
  std::mutex mutex;
  std::atomic<size_t> next{0};
  const auto t1 = std::chrono::steady_clock::now();
  const bp::robot::ArmChain& ctx_chain = world.paper.model->armChain();
  const bp::scene::AllowedCollisions allowed =
      bp::scene::AllowedCollisions::load(world.scenario.robot.allowed_collisions, *world.paper.model);
  const auto o_index = [](const bp::region::ObjectRegion& orr) { return orr.object; };
  auto worker = [&]() {
    auto scratch = an.checker().makeScratch();
    Independent independent(world);
    Result local;
    for (size_t i = next++; i < cells.size(); i = next++) {
      const auto [t, c] = cells[i];
      const auto& tr = r.trays[t];
      const auto& task = an.problem().trays[tr.tray];
      const Eigen::Vector2d p = r.grid.cellCentre(c);
      const Eigen::Isometry3d X_MapBase = bp::region::basePose(an.problem(), p.x(), p.y(), tr.yaw);
      Result res;
      if (!an.checker().isBaseCollisionFree(X_MapBase, *scratch)) {
        res.base_collides = 1;
      } else {
        bool all = true;
        for (int o : tr.target_objects) {
          const bp::region::ObjectRegion& orr = *r.object(tr.tray, o);
          if (orr.mask.test(c)) continue;
          ++res.object_tested;
          Eigen::VectorXd q;
          int grasp = -1;
          Eigen::Isometry3d X_BaseGrasp;
          if (!fineSearch(an, ik, task, o, X_MapBase, step, *scratch, q, grasp, X_BaseGrasp)) {
            all = false;
            continue;
          }
          ++res.object_miss;
          const bool ok = independent.check(an.problem(), orr, p, tr.yaw, X_BaseGrasp, q, grasp) !=
                          Confirmation::kNotConfirmed;
          res.confirmed += ok;
          std::lock_guard<std::mutex> lock(mutex);
          if (examples.size() < 40) {
            const auto& o = task.objects[o_index(orr)];
            bp::validity::GraspContext context{o.global_index, o.grasps.grasps[grasp].opening_width};
            const Window win = scanWindow(ik, ctx_chain, an.checker(), *scratch, X_MapBase,
                                          X_BaseGrasp, context, q, 1e-4, 0.3);
            Eigen::IOFormat fmt(3, 0, " ", " ", "", "", "[", "]");
            std::ostringstream qs;
            qs << q.transpose().format(fmt);
            // The colliding pairs of the same branch at the coarse samples around the window.
            std::string pairs;
            if (std::getenv("BASEPLAN_PAIRS")) {
              const double st = ik.options().free_joint_step, lo0 = ctx_chain.joints()[0].lower;
              const double below = lo0 + st * std::floor((q[0] - lo0) / st), above = below + st;
              for (double v : {below, above}) {
                // Follow the branch from q to v in small steps.
                Eigen::VectorXd b = q;
                bp::ik::AnalyticSolutions ss;
                bool lost = false;
                const int n_steps = static_cast<int>(std::ceil(std::abs(v - q[0]) / 1e-4));
                for (int k = 1; k <= n_steps && !lost; ++k) {
                  const double vv = q[0] + (v - q[0]) * k / n_steps;
                  ik.solveAt(X_BaseGrasp, vv, ss);
                  int best = -1;
                  double bd = 0.05;
                  for (int m = 0; m < ss.count; ++m)
                    if (const double d = jointDistance(ctx_chain, ss.q[m], b); d < bd) bd = d, best = m;
                  if (best < 0) lost = true; else b = ss.q[best];
                }
                pairs += " @" + std::to_string(v).substr(0, 6) + ":";
                if (lost) { pairs += "branch-lost"; continue; }
                for (const auto& [a, c] : bp::scene::selfCollidingPairs(*world.paper.model, b, &allowed))
                  pairs += " " + a + "/" + c;
              }
            }
            char line[900];
            std::snprintf(line, sizeof line, "  %s/%s (%.2f, %.2f): feasible at free joint %.4f "
                          "(grasp %d), independent check %s; window [%.4f, %.4f] (%s/%s), q %s%s",
                          tr.tray_id.c_str(), orr.object_id.c_str(), p.x(), p.y(), q[0], grasp,
                          ok ? "yes" : "NO", win.lo, win.hi, win.lo_reason.c_str(),
                          win.hi_reason.c_str(), qs.str().c_str(), pairs.c_str());
            examples.push_back(line);
          }
        }
        res.tray_miss = all ? 1 : 0;
      }
      std::lock_guard<std::mutex> lock(mutex);
      Result& R = results[t];
      R.base_collides += res.base_collides;
      R.tray_miss += res.tray_miss;
      R.object_tested += res.object_tested;
      R.object_miss += res.object_miss;
      R.confirmed += res.confirmed;
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < world.threads; ++k) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
  std::printf("fine search: %.1f s, load %.2f\n", seconds(t1), load1());
  std::printf("%-8s %6s %6s %10s | %9s %9s %9s\n", "tray", "cells", "base", "tray_miss",
              "obj_tests", "obj_miss", "confirmed");
  Result total;
  for (size_t t = 0; t < r.trays.size(); ++t) {
    const Result& R = results[t];
    std::printf("%-8s %6d %6d %10d | %9d %9d %9d\n", r.trays[t].tray_id.c_str(), per_tray[t],
                R.base_collides, R.tray_miss, R.object_tested, R.object_miss, R.confirmed);
    total.base_collides += R.base_collides;
    total.tray_miss += R.tray_miss;
    total.object_tested += R.object_tested;
    total.object_miss += R.object_miss;
    total.confirmed += R.confirmed;
  }
  std::printf("%-8s %6zu %6d %10d | %9d %9d %9d\n", "all", cells.size(), total.base_collides,
              total.tray_miss, total.object_tested, total.object_miss, total.confirmed);
  for (const auto& e : examples) std::printf("%s\n", e.c_str());
  return 0;
}

// Region cache on the scenario: a cold run filling a fresh cache, a warm run, then each tray in turn
// moved by 5 cm along Map y (BASEPLAN_MOVE_DY) from the warm cache: how many trays are recomputed
// and why, with the time, and whether the masks equal a cold run of the moved scenario.
int cacheCheck(const std::string& scenario_path) {
  const World world = makeWorld(scenario_path);
  const double dy = std::stod(env("BASEPLAN_MOVE_DY", "0.05"));
  bp::region::RegionOptions options;
  options.grid_step = 0.02;
  options.threads = world.threads;
  const auto ik = ikOptions(bp::pipeline::RegionIk::kAnalytic);
  const std::string dir = "/tmp/baseplan_region_check_cache_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  bp::pipeline::RegionCacheOptions cache;
  cache.dir = dir;
  const bp::pipeline::ScenarioRegionContext ctx(world.scenario, world.paper, ik);
  const auto digest = [](const bp::region::RegionSet& r) {
    std::uint64_t h = 1469598103934665603ull;
    for (const auto& o : r.objects)
      for (int c = 0; c < r.grid.size(); ++c)
        if (o.mask.cells[c]) {
          const Eigen::Vector2d p = r.grid.cellCentre(c);
          for (long v : {static_cast<long>(o.tray), static_cast<long>(o.object),
                         std::lround(p.x() / r.grid.step), std::lround(p.y() / r.grid.step)})
            h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
        }
    return h;
  };
  bp::pipeline::RegionCacheReport rep;
  auto t0 = std::chrono::steady_clock::now();
  const bp::region::RegionSet cold = bp::pipeline::computeRegionsCached(ctx, options, cache, &rep);
  std::printf("cold (filling %s): %.2f s, %d computed; load %.2f\n", dir.c_str(), seconds(t0),
              rep.trays_computed, load1());
  t0 = std::chrono::steady_clock::now();
  const bp::region::RegionSet warm = bp::pipeline::computeRegionsCached(ctx, options, cache, &rep);
  std::printf("warm: %.3f s, %d from the cache, %d computed, masks %s the cold run's\n",
              seconds(t0), rep.trays_from_cache, rep.trays_computed,
              digest(warm) == digest(cold) ? "equal" : "DIFFER from");
  for (size_t t = 0; t < world.scenario.trays.size(); ++t) {
    bp::scene::Scenario moved = world.scenario;
    moved.trays[t].X_MapTray.translation().y() += dy;
    const bp::pipeline::ScenarioRegionContext mctx(moved, world.paper, ik);
    // Each move starts from the unmoved scenario's entries: a copy of the warm cache.
    const std::string copy = dir + "_move";
    std::filesystem::remove_all(copy);
    std::filesystem::copy(dir, copy, std::filesystem::copy_options::recursive);
    bp::pipeline::RegionCacheOptions c2;
    c2.dir = copy;
    t0 = std::chrono::steady_clock::now();
    const bp::region::RegionSet r = bp::pipeline::computeRegionsCached(mctx, options, c2, &rep);
    const double sec = seconds(t0);
    const bp::region::RegionSet reference = mctx.compute(options);
    std::printf("move %s by %.3f m: %.2f s, %d recomputed, %d from the cache, masks %s a cold "
                "run's\n",
                world.scenario.trays[t].id.c_str(), dy, sec, rep.trays_computed,
                rep.trays_from_cache, digest(r) == digest(reference) ? "equal" : "DIFFER from");
    for (const std::string& why : rep.recomputed) std::printf("    %s\n", why.c_str());
    std::filesystem::remove_all(copy);
  }
  std::filesystem::remove_all(dir);
  return 0;
}

// Analytic regions `runs` times (no database needed by the solver; the paper-resolution database's
// resources are loaded once for the context), median wall time, CPU time and the counts.
int timing(const std::string& scenario_path, int runs) {
  const World world = makeWorld(scenario_path);
  const bp::pipeline::ScenarioRegionContext an(world.scenario, world.paper,
                                               ikOptions(bp::pipeline::RegionIk::kAnalytic));
  bp::region::RegionOptions options;
  options.grid_step = 0.02;
  options.threads = world.threads;
  if (const char* t = std::getenv("BASEPLAN_TRAYS_LIMIT"))  // only the first N trays
    for (int k = 0; k < std::stoi(t); ++k) options.trays.push_back(k);
  std::vector<double> wall, cpu;
  bp::region::RegionSet r;
  for (int k = 0; k < runs; ++k) {
    const double l = load1();
    std::timespec c0, c1;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
    r = an.compute(options);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
    wall.push_back(r.seconds);
    cpu.push_back((c1.tv_sec - c0.tv_sec) + 1e-9 * (c1.tv_nsec - c0.tv_nsec));
    std::printf("run %d: %.3f s wall, %.3f s cpu, load %.2f\n", k, wall.back(), cpu.back(), l);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  const auto& c = r.counts;
  std::printf("median %.3f s wall, %.3f s cpu (%d runs, %d threads)\n", wall[runs / 2],
              cpu[runs / 2], runs, r.threads);
  std::printf("cells %llu base_collisions %llu grasp_tests %llu voxel_skips %llu tip_collisions "
              "%llu shared_targets %llu candidates %llu graspable %llu grown %llu\n",
              (unsigned long long)c.cells, (unsigned long long)c.base_collisions,
              (unsigned long long)c.grasp_tests, (unsigned long long)c.voxel_skips,
              (unsigned long long)c.tip_collisions, (unsigned long long)c.shared_targets,
              (unsigned long long)c.candidates, (unsigned long long)c.graspable,
              (unsigned long long)c.grown);
  for (const auto& t : r.trays) std::printf("%s %.4f  ", t.tray_id.c_str(), r.area(t.mask));
  std::uint64_t h = 1469598103934665603ull, object_cells = 0;
  for (const auto& o : r.objects)
    for (int c = 0; c < r.grid.size(); ++c) {
      h = (h ^ o.mask.cells[c]) * 1099511628211ull;
      object_cells += o.mask.cells[c];
    }
  std::printf("\nobject cells %llu, digest of every object mask %016llx\n",
              (unsigned long long)object_cells, (unsigned long long)h);
  if (std::getenv("BASEPLAN_COUNT_POSES")) {
    // Distinct base-frame grasp poses passing the prefilter at base-free cells.
    std::set<std::array<long, 12>> poses;
    std::uint64_t tests = 0, in_region = 0;
    auto scratch = an.checker().makeScratch();
    for (const auto& t : r.trays) {
      const auto& task = an.problem().trays[t.tray];
      for (int c = 0; c < r.grid.size(); ++c) {
        if (!t.domain.test(c)) continue;
        const Eigen::Vector2d p = r.grid.cellCentre(c);
        const Eigen::Isometry3d X_MapBase = bp::region::basePose(an.problem(), p.x(), p.y(), t.yaw);
        if (!an.checker().isBaseCollisionFree(X_MapBase, *scratch)) continue;
        for (size_t o = 0; o < task.objects.size(); ++o) {
          const bool member = r.object(t.tray, o)->mask.test(c);
          for (const auto& g : task.objects[o].grasps.grasps) {
            const Eigen::Isometry3d X = X_MapBase.inverse() * task.X_MapTray *
                                        task.objects[o].X_TrayObject * g.X_ObjectGrasp;
            if (!an.ik().mayHaveCandidates(X)) continue;
            ++tests;
            in_region += member;
            std::array<long, 12> k;
            for (int i = 0; i < 3; ++i) k[i] = std::lround(X.translation()[i] / 1e-7);
            for (int i = 0; i < 9; ++i) k[3 + i] = std::lround(X.linear().data()[i] * 1e9);
            poses.insert(k);
          }
        }
      }
    }
    std::printf("prefiltered grasp tests at base-free cells %llu (%llu of them at region cells), "
                "distinct base-frame poses %zu\n",
                (unsigned long long)tests, (unsigned long long)in_region, poses.size());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s compare|complete SCENARIO [TODAY_REGIONS_JSON]\n", argv[0]);
    return 2;
  }
  const std::string mode = argv[1];
  if (mode == "complete") return complete(argv[2]);
  if (mode == "cache") return cacheCheck(argv[2]);
  if (mode == "time") return timing(argv[2], argc > 3 ? std::stoi(argv[3]) : 3);
  if (mode == "compare") return compare(argv[2], argc > 3 ? argv[3] : "");
  std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
  return 2;
}
