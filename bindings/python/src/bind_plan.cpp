// Bindings of core/plan: inscribed circles, intersections, stop selection, routes, floor maps,
// the whole sequencing stage, update schemes, the Monte Carlo check and the writers.

#include "bindings.h"

#include <memory>

#include "baseplan/plan/distance.h"
#include "baseplan/plan/expected_time.h"
#include "baseplan/plan/execution_check.h"
#include "baseplan/plan/floor_map.h"
#include "baseplan/plan/inscribed_circle.h"
#include "baseplan/plan/intersections.h"
#include "baseplan/plan/plan.h"
#include "baseplan/plan/plan_writer.h"
#include "baseplan/plan/route.h"
#include "baseplan/plan/stop_selection.h"
#include "baseplan/plan/success_probability.h"
#include "baseplan/plan/update_schemes.h"

namespace baseplan::python {

namespace {

using namespace plan;
using grid::BaseGrid;

void bindCircles(py::module_& m) {
  py::class_<InscribedCircleOptions>(m, "InscribedCircleOptions", "Options of inscribed_circle.")
      .def(py::init<>())
      .def_readwrite("subcell_refine", &InscribedCircleOptions::subcell_refine,
                     "parabolic sub-cell refinement of the centre (radius unchanged)");
  py::class_<InscribedCircle>(m, "InscribedCircle",
                              "Largest inscribed circle of a mask: radius = step (max d - 1/2).")
      .def_readonly("found", &InscribedCircle::found, "False for an empty mask")
      .def_readonly("radius", &InscribedCircle::radius, "[m]")
      .def_readonly("centre", &InscribedCircle::centre, "Map (x, y) [m]")
      .def_readonly("cell", &InscribedCircle::cell, "BaseGrid index of the maximising cell")
      .def_readonly("centroid", &InscribedCircle::centroid, "mean of member cell centres [m]")
      .def_readonly("cell_count", &InscribedCircle::cell_count, "member cells");
  m.def("inscribed_circle", &inscribedCircle, py::arg("grid"), py::arg("mask"),
        py::arg("options") = InscribedCircleOptions{},
        "Largest inscribed circle of a mask (flat or (ny, nx) uint8) on grid (paper V-D).");
  m.def("nearest_member_cell", &nearestMemberCell, py::arg("grid"), py::arg("mask"),
        py::arg("p_Map"), "Member cell index nearest to a Map point, -1 for an empty mask.");
  m.def("clearance", &clearance, py::arg("grid"), py::arg("mask"), py::arg("p_Map"),
        "Distance [m] from a Map point to the nearest non-member cell square (0 outside the "
        "region); a lower bound of the free radius, unlike inscribed_circle's radius.");
}

void bindSuccess(py::module_& m) {
  py::class_<CellBox>(m, "CellBox", "Inclusive cell bounds [x0, x1] x [y0, y1].")
      .def(py::init<>())
      .def(py::init([](int x0, int x1, int y0, int y1) { return CellBox{x0, x1, y0, y1}; }),
           py::arg("x0"), py::arg("x1"), py::arg("y0"), py::arg("y1"))
      .def_readwrite("x0", &CellBox::x0, "first column")
      .def_readwrite("x1", &CellBox::x1, "last column")
      .def_readwrite("y0", &CellBox::y0, "first row")
      .def_readwrite("y1", &CellBox::y1, "last row")
      .def("empty", &CellBox::empty, "True when no cell is inside.");
  m.def("bounding_box", &boundingBox, py::arg("grid"), py::arg("mask"),
        "Tight CellBox of the mask's members.");
  py::class_<SuccessModelOptions>(
      m, "SuccessModelOptions",
      "Base positioning error model of success_map: mean deviation sigma [m], kernel extent [s].")
      .def(py::init<>())
      .def_readwrite("sigma", &SuccessModelOptions::sigma, "mean deviation (the paper's) [m]")
      .def_readwrite("kernel_extent", &SuccessModelOptions::kernel_extent,
                     "Gaussian cut at this many per-axis std (>= 4)")
      .def("axis_std", &SuccessModelOptions::axisStd, "sigma / sqrt(pi/2) [m]")
      .def("validate", &SuccessModelOptions::validate,
           "Empty string when valid, else what is wrong.");
  m.def(
      "success_map",
      [](const BaseGrid& g, const grid::RegionMask& mask, const SuccessModelOptions& o,
         int margin) {
        if (margin < 0 && o.validate().empty())
          margin = o.axisStd() > 0 ? static_cast<int>(std::ceil(o.kernel_extent * o.axisStd() /
                                                                g.step))
                                   : 0;
        const SuccessMap map = successMap(g, mask, boundingBox(g, mask), o, std::max(margin, 0));
        py::array_t<double> a({g.ny, g.nx});
        auto r = a.mutable_unchecked<2>();
        for (int y = 0; y < g.ny; ++y)
          for (int x = 0; x < g.nx; ++x) r(y, x) = map.at(x, y);
        return a;
      },
      py::arg("grid"), py::arg("mask"), py::arg("options") = SuccessModelOptions{},
      py::arg("margin") = -1,
      "(ny, nx) success probability of a base stop at every cell centre: the mask blurred by "
      "the error's Gaussian (success_probability.h); computed on the mask's box grown by margin "
      "cells (default: the kernel radius), 0 elsewhere.");
  m.def("success_probability_at", &successProbabilityAt, py::arg("grid"), py::arg("mask"),
        py::arg("members"), py::arg("p_Map"), py::arg("options") = SuccessModelOptions{},
        "Success probability at a Map point by direct summation over the members (members: "
        "a CellBox containing them).");
  py::class_<ExpectedTimeOptions>(
      m, "ExpectedTimeOptions",
      "Expected time T = route / base_speed + sum(stop_overhead + (1 - P) recovery_time).")
      .def(py::init<>())
      .def_readwrite("base_speed", &ExpectedTimeOptions::base_speed, "[m/s]")
      .def_readwrite("stop_overhead", &ExpectedTimeOptions::stop_overhead, "per stop [s]")
      .def_readwrite("recovery_time", &ExpectedTimeOptions::recovery_time,
                     "per failed arrival [s]")
      .def("validate", &ExpectedTimeOptions::validate,
           "Empty string when valid, else what is wrong.");
  py::class_<ExpectedTime>(m, "ExpectedTime", "Expected time of a plan and its parts [s].")
      .def_readonly("travel_s", &ExpectedTime::travel_s, "route / base_speed [s]")
      .def_readonly("stops_s", &ExpectedTime::stops_s, "stops * stop_overhead [s]")
      .def_readonly("recovery_s", &ExpectedTime::recovery_s, "sum (1 - P) recovery_time [s]")
      .def("total", &ExpectedTime::total, "[s]");
  m.def("expected_time", &expectedTime, py::arg("route_length"), py::arg("stop_success"),
        py::arg("options") = ExpectedTimeOptions{},
        "Expected time of a route [m] with these stop success probabilities.");
}

void bindIntersections(py::module_& m) {
  py::class_<TrayMask>(m, "TrayMask",
                       "One tray's base region as planning input: id, mask, and for the plan the "
                       "base yaw facing the tray [rad] and the objects picked at its stop.")
      .def(py::init<>())
      .def(py::init([](int id, grid::RegionMask mask, double yaw, std::vector<int> objects) {
             return TrayMask{id, std::move(mask), yaw, std::move(objects)};
           }),
           py::arg("tray_id"), py::arg("mask"), py::arg("yaw") = 0.0,
           py::arg("objects") = std::vector<int>{})
      .def_readwrite("tray_id", &TrayMask::tray_id, "tray id")
      .def_readwrite("mask", &TrayMask::mask, "uint8 mask on the grid")
      .def_readwrite("yaw", &TrayMask::yaw, "base yaw facing the tray, Map [rad]")
      .def_readwrite("objects", &TrayMask::objects, "object indices picked at its stop");
  py::class_<Intersection>(m, "Intersection", "The AND of a subset of trays' regions.")
      .def_readonly("trays", &Intersection::trays, "tray ids, ascending")
      .def_readonly("tray_bits", &Intersection::tray_bits, "bit i: i-th input tray")
      .def_readonly("mask", &Intersection::mask, "flat uint8 mask")
      .def_readonly("inscribed_radius", &Intersection::inscribed_radius, "[m]")
      .def_readonly("centre", &Intersection::centre, "Map [m]")
      .def_readonly("centroid", &Intersection::centroid, "Map [m]")
      .def_readonly("cell_count", &Intersection::cell_count, "member cells")
      .def_readonly("naive_position", &Intersection::naive_position,
                    "centroid, snapped to the nearest member cell if outside, Map [m]")
      .def_readonly("max_position", &Intersection::max_position,
                    "member cell of highest success probability, Map [m]")
      .def_readonly("position", &Intersection::position, "stop position per the placement [m]")
      .def_readonly("p_centre", &Intersection::p_centre, "P at the inscribed centre (NaN: not evaluated)")
      .def_readonly("p_naive", &Intersection::p_naive, "P at naive_position")
      .def_readonly("p_max", &Intersection::p_max, "P at max_position")
      .def_readonly("p_position", &Intersection::p_position, "P at position")
      .def_readonly("clearance", &Intersection::clearance,
                    "distance from position to the nearest non-member square [m]")
      .def_readonly("robust", &Intersection::robust, "accepted by the rule")
      .def_readonly("refusal", &Intersection::refusal, "why the rule refuses it (empty: accepted)");
  py::enum_<AcceptanceRule>(m, "AcceptanceRule", "Which intersections may be stops.")
      .value("RADIUS", AcceptanceRule::kRadius, "inscribed radius >= sigma (the paper's)")
      .value("PROBABILITY", AcceptanceRule::kProbability, "success probability >= p_min");
  py::enum_<StopPlacement>(m, "StopPlacement", "Where the base stops in an intersection.")
      .value("INSCRIBED_CENTRE", StopPlacement::kInscribedCentre, "the paper's")
      .value("MAX_PROBABILITY", StopPlacement::kMaxProbability,
             "the member cell of highest success probability");
  py::class_<IntersectionOptions>(
      m, "IntersectionOptions",
      "Options of enumerate_intersections: sigma [m], max order (lambda), pruning.")
      .def(py::init<>())
      .def_readwrite("sigma", &IntersectionOptions::sigma, "[m]")
      .def_readwrite("max_order", &IntersectionOptions::max_order, "lambda; 0: number of trays")
      .def_readwrite("prune_thin", &IntersectionOptions::prune_thin,
                     "do not extend intersections whose every superset the rule refuses")
      .def_readwrite("rule", &IntersectionOptions::rule, "AcceptanceRule")
      .def_readwrite("p_min", &IntersectionOptions::p_min, "PROBABILITY: least P, in (0, 1]")
      .def_readwrite("placement", &IntersectionOptions::placement, "StopPlacement")
      .def_readwrite("placement_margin", &IntersectionOptions::placement_margin,
                     "MAX_PROBABILITY: least gain in P over the inscribed centre to move there")
      .def_readwrite("kernel_extent", &IntersectionOptions::kernel_extent,
                     "Gaussian cut at this many std (>= 4)")
      .def_readwrite("circle", &IntersectionOptions::circle, "inscribed circle options")
      .def("success_model", &IntersectionOptions::successModel, "SuccessModelOptions of these")
      .def("validate", &IntersectionOptions::validate,
           "Empty string when valid, else what is wrong.");
  py::class_<IntersectionResult> ir(
      m, "IntersectionResult", "Every visited non-empty intersection, with counts and timings.");
  py::enum_<IntersectionResult::Status>(ir, "Status", "Status of the result.")
      .value("OK", IntersectionResult::Status::kOk)
      .value("NO_ROBUST", IntersectionResult::Status::kNoRobust);
  ir.def_readonly("status", &IntersectionResult::status, "status enum")
      .def_readonly("message", &IntersectionResult::message, "why (empty when OK)")
      .def_readonly("intersections", &IntersectionResult::intersections,
                    "intersection enumeration (options or result)")
      .def_readonly("visited", &IntersectionResult::visited, "subsets whose AND was formed")
      .def_readonly("empty", &IntersectionResult::empty, "visited subsets with an empty AND")
      .def_readonly("thin", &IntersectionResult::thin, "non-empty but refused by the rule")
      .def_readonly("rule", &IntersectionResult::rule, "the rule applied")
      .def_readonly("max_order_found", &IntersectionResult::max_order_found,
                    "largest k with a robust intersection")
      .def("robust_indices", &IntersectionResult::robustIndices,
           "Indices of the robust intersections.");
  m.def("enumerate_intersections", &enumerateIntersections, py::arg("grid"), py::arg("trays"),
        py::arg("options") = IntersectionOptions{},
        "k-th order intersections of the trays' regions, Apriori style (paper V-C).");
}

void bindRoutes(py::module_& m) {
  py::class_<RouteOptions> ro(m, "RouteOptions", "Visiting order: Held-Karp or seeded ILS.");
  py::enum_<RouteOptions::Method>(ro, "Method", "Algorithm.")
      .value("AUTO", RouteOptions::Method::kAuto)
      .value("EXACT", RouteOptions::Method::kExact)
      .value("HEURISTIC", RouteOptions::Method::kHeuristic);
  ro.def(py::init<>())
      .def_readwrite("method", &RouteOptions::method, "algorithm choice")
      .def_readwrite("exact_max_stops", &RouteOptions::exact_max_stops, "Held-Karp limit for AUTO")
      .def_readwrite("restarts", &RouteOptions::restarts, "ILS perturbation rounds")
      .def_readwrite("seed", &RouteOptions::seed, "random seed (same seed, same result)")
      .def("validate", &RouteOptions::validate, "Empty string when valid, else what is wrong.");
  py::class_<Route> route(m, "Route", "Visiting order of the stops and the route length [m].");
  py::enum_<Route::Status>(route, "Status", "Status of the result.")
      .value("OK", Route::Status::kOk)
      .value("UNREACHABLE", Route::Status::kUnreachable);
  route.def_readonly("status", &Route::status, "status enum")
      .def_readonly("message", &Route::message, "why (empty when OK)")
      .def_readonly("order", &Route::order, "stop indices in visiting order")
      .def_readonly("length", &Route::length, "[m]")
      .def_readonly("exact", &Route::exact, "optimal (Held-Karp)");
  m.def("order_stops", &orderStops, py::arg("d"), py::arg("options") = RouteOptions{},
        "Shortest open path start -> stops -> goal; d is (n+2)x(n+2) (0 start, n+1 goal) [m].");
  m.def("route_length", &routeLength, py::arg("d"), py::arg("order"),
        "Length [m] of start -> order -> goal in d.");

  py::class_<DistanceModel, std::shared_ptr<DistanceModel>>(m, "DistanceModel",
                                                            "Travel distance on the floor [m].")
      .def(
          "matrix",
          [](const DistanceModel& d, const py::object& pts) {
            return d.matrix(arrayPoints<2>(pts));
          },
          py::arg("points_Map"), "Symmetric distance matrix of (N, 2) Map points [m] (inf: none).")
      .def(
          "path",
          [](const DistanceModel& d, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
            return pointsArray<2>(d.path(a, b));
          },
          py::arg("a_Map"), py::arg("b_Map"), "(K, 2) polyline a -> b [m]; empty when none.")
      .def_property_readonly("name", &DistanceModel::name, "name");
  py::class_<StraightLineDistance, DistanceModel, std::shared_ptr<StraightLineDistance>>(
      m, "StraightLineDistance", "Straight lines (ignores obstacles).")
      .def(py::init<>());

  py::class_<FloorRect>(m, "FloorRect", "Oriented rectangle on the floor (Map).")
      .def(py::init<>())
      .def(py::init([](const Eigen::Vector2d& c, const Eigen::Vector2d& h, double yaw) {
             return FloorRect{c, h, yaw};
           }),
           py::arg("centre"), py::arg("half_extents"), py::arg("yaw") = 0.0)
      .def_readwrite("centre", &FloorRect::centre, "[m]")
      .def_readwrite("half_extents", &FloorRect::half_extents, "[m]")
      .def_readwrite("yaw", &FloorRect::yaw, "[rad]");
  py::class_<FloorCircle>(m, "FloorCircle", "A circle on the floor (Map) [m].")
      .def(py::init<>())
      .def(py::init([](const Eigen::Vector2d& c, double r) {
             return FloorCircle{c, r};
           }),
           py::arg("centre"), py::arg("radius"))
      .def_readwrite("centre", &FloorCircle::centre, "[m]")
      .def_readwrite("radius", &FloorCircle::radius, "[m]");
  py::class_<FloorFootprint>(m, "FloorFootprint", "Floor obstacles (Map): rectangles and circles.")
      .def(py::init<>())
      .def_readwrite("rects", &FloorFootprint::rects, "oriented rectangles")
      .def_readwrite("circles", &FloorFootprint::circles, "circles");
  py::class_<FloorMapOptions>(
      m, "FloorMapOptions",
      "FloorMap cell size, base radius (inflation) and endpoint snap radius [m].")
      .def(py::init<>())
      .def_readwrite("step", &FloorMapOptions::step, "[m]")
      .def_readwrite("inflation_radius", &FloorMapOptions::inflation_radius, "base radius [m]")
      .def_readwrite("snap_radius", &FloorMapOptions::snap_radius, "[m]")
      .def("validate", &FloorMapOptions::validate, "Empty string when valid, else what is wrong.");
  py::class_<FloorPath> fp(m, "FloorPath",
                           "A shortest path on a FloorMap: status, length [m], polyline (Map).");
  py::enum_<FloorPath::Status>(fp, "Status", "Status of the result.")
      .value("OK", FloorPath::Status::kOk)
      .value("START_BLOCKED", FloorPath::Status::kStartBlocked)
      .value("GOAL_BLOCKED", FloorPath::Status::kGoalBlocked)
      .value("UNREACHABLE", FloorPath::Status::kUnreachable);
  fp.def_readonly("status", &FloorPath::status, "status enum")
      .def_readonly("message", &FloorPath::message, "why (empty when OK)")
      .def_readonly("length", &FloorPath::length, "[m]; inf when not OK")
      .def_property_readonly(
          "polyline", [](const FloorPath& p) { return pointsArray<2>(p.polyline); }, "(K, 2) [m]");
  py::class_<FloorMap, std::shared_ptr<FloorMap>>(
      m, "FloorMap", "Occupancy grid of the base centre's free space (Map) for routing.")
      .def(py::init<const Eigen::Vector2d&, const Eigen::Vector2d&, const FloorMapOptions&>(),
           py::arg("min_Map"), py::arg("max_Map"), py::arg("options") = FloorMapOptions{})
      .def_static(
          "from_footprint",
          [](const FloorFootprint& f, const py::object& extra, double margin,
             const FloorMapOptions& o) {
            return std::make_shared<FloorMap>(
                FloorMap::fromFootprint(f, arrayPoints<2>(extra), margin, o));
          },
          py::arg("footprint"), py::arg("extra_points") = py::list(), py::arg("margin") = 1.0,
          py::arg("options") = FloorMapOptions{})
      .def("add_rect", &FloorMap::addRect, py::arg("rect"),
           "Blocks cells within the base radius of a rectangle.")
      .def("add_circle", &FloorMap::addCircle, py::arg("circle"),
           "Blocks cells within the base radius of a circle.")
      .def("add_footprint", &FloorMap::addFootprint, py::arg("footprint"),
           "Blocks every shape of a footprint.")
      .def(
          "add_occupied_points",
          [](FloorMap& f, const py::object& p) { f.addOccupiedPoints(arrayPoints<2>(p)); },
          py::arg("points_Map"), "Blocks cells within the base radius of (N, 2) Map points [m].")
      .def_property_readonly("nx", &FloorMap::nx, "columns (along Map x)")
      .def_property_readonly("ny", &FloorMap::ny, "rows (along Map y)")
      .def_property_readonly("step", &FloorMap::step, "spacing")
      .def_property_readonly("origin", &FloorMap::origin, "centre of cell (0, 0) [m]")
      .def("blocked", &FloorMap::blocked, py::arg("ix"), py::arg("iy"),
           "Cell blocked (or outside the map).")
      .def("is_free", &FloorMap::isFree, py::arg("p_Map"), "The point's cell is inside and free.")
      .def("line_of_sight", &FloorMap::lineOfSight, py::arg("a_Map"), py::arg("b_Map"),
           "Every cell on segment a-b is free.")
      .def("blocked_count", &FloorMap::blockedCount, "Number of blocked cells.")
      .def(
          "occupancy",
          [](const FloorMap& f) {
            py::array_t<std::uint8_t> a({f.ny(), f.nx()});
            auto r = a.mutable_unchecked<2>();
            for (int y = 0; y < f.ny(); ++y)
              for (int x = 0; x < f.nx(); ++x) r(y, x) = f.blocked(x, y) ? 1 : 0;
            return a;
          },
          "(ny, nx) uint8 image, 1 = blocked.")
      .def("shortest_path", &FloorMap::shortestPath, py::arg("a_Map"), py::arg("b_Map"),
           "Shortest free path a -> b (Map, m).");
  py::class_<FloorMapDistance, DistanceModel, std::shared_ptr<FloorMapDistance>>(
      m, "FloorMapDistance", "Shortest paths on a FloorMap.")
      .def(py::init([](std::shared_ptr<FloorMap> map) {
             return std::make_shared<FloorMapDistance>(std::move(map));
           }),
           py::arg("map"));
}

void bindSelection(py::module_& m) {
  py::class_<CoverOptions>(m, "CoverOptions", "Options of minimum_exact_covers.")
      .def(py::init<>())
      .def_readwrite("max_covers", &CoverOptions::max_covers,
                     "phase 2 stops after this many covers")
      .def_readwrite("max_stops", &CoverOptions::max_stops,
                     "stop budget: also covers with up to this many stops (0: minimum only)");
  py::class_<CoverResult> cr(m, "CoverResult", "Every minimum exact cover of the target trays.");
  py::enum_<CoverResult::Status>(cr, "Status", "Status of the result.")
      .value("OK", CoverResult::Status::kOk)
      .value("NOTHING_TO_COVER", CoverResult::Status::kNothingToCover);
  cr.def_readonly("status", &CoverResult::status, "status enum")
      .def_readonly("message", &CoverResult::message, "why (empty when OK)")
      .def_readonly("uncoverable_trays", &CoverResult::uncoverable_trays,
                    "tray ids in no candidate")
      .def_readonly("min_stops", &CoverResult::min_stops, "fewest stops covering the trays")
      .def_readonly("covers", &CoverResult::covers, "candidate index lists, one per minimum cover")
      .def_readonly("truncated", &CoverResult::truncated, "more minimum covers than max_covers")
      .def_readonly("nodes", &CoverResult::nodes, "search nodes expanded");
  m.def("minimum_exact_covers", &minimumExactCovers, py::arg("candidate_trays"),
        py::arg("target_trays"), py::arg("options") = CoverOptions{},
        "Every exact cover of the targets with the fewest candidates (branch and bound).");
  py::enum_<StopObjective>(m, "StopObjective", "What select_stops ranks the covers by.")
      .value("SHORTEST_ROUTE", StopObjective::kShortestRoute,
             "fewest stops, then shortest route (the paper's)")
      .value("MOST_ROBUST", StopObjective::kMostRobust,
             "highest mean inscribed radius, then fewest stops, then shortest route")
      .value("EXPECTED_TIME", StopObjective::kExpectedTime,
             "lowest expected time over all covers (needs the candidates' P)");
  py::class_<StopSelectionOptions>(m, "StopSelectionOptions",
                                   "Options of select_stops: exact cover, route and objective.")
      .def(py::init<>())
      .def_readwrite("cover", &StopSelectionOptions::cover, "exact cover options")
      .def_readwrite("route", &StopSelectionOptions::route, "visiting order and length")
      .def_readwrite("objective", &StopSelectionOptions::objective, "StopObjective")
      .def_readwrite("time", &StopSelectionOptions::time, "ExpectedTimeOptions")
      .def_readwrite("plan_p_min", &StopSelectionOptions::plan_p_min,
                     "whole-plan target: product of P >= this (0: none)");
  py::class_<StopSelection> ss(m, "StopSelection",
                               "Selected and ordered stops (candidate indices) with the route.");
  py::enum_<StopSelection::Status>(ss, "Status", "Status of the result.")
      .value("OK", StopSelection::Status::kOk)
      .value("NOTHING_TO_COVER", StopSelection::Status::kNothingToCover)
      .value("UNREACHABLE", StopSelection::Status::kUnreachable);
  ss.def_readonly("status", &StopSelection::status, "status enum")
      .def_readonly("message", &StopSelection::message, "why (empty when OK)")
      .def_readonly("stops", &StopSelection::stops, "candidate indices in visiting order")
      .def_readonly("route", &StopSelection::route, "visiting order and length")
      .def_readonly("min_stops", &StopSelection::min_stops, "fewest stops covering the trays")
      .def_readonly("covers_evaluated", &StopSelection::covers_evaluated, "covers routed")
      .def_readonly("mean_radius", &StopSelection::mean_radius,
                    "MOST_ROBUST: mean radius of the chosen stops [m]")
      .def_readonly("uncoverable_trays", &StopSelection::uncoverable_trays,
                    "tray ids in no candidate")
      .def_readonly("truncated", &StopSelection::truncated,
                    "max_covers cut the search (the choice is the best seen)")
      .def_readonly("success", &StopSelection::success, "product of the stops' P (NaN without P)")
      .def_readonly("expected_time", &StopSelection::expected_time, "ExpectedTime")
      .def_readonly("target_met", &StopSelection::target_met, "plan_p_min met");
  m.def(
      "select_stops",
      [](const std::vector<std::vector<int>>& ct, const py::object& pos,
         const std::vector<int>& targets, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
         const DistanceModel& d, const StopSelectionOptions& o, const std::vector<double>& radii,
         const std::vector<double>& p) {
        return selectStops(StopCandidates{ct, arrayPoints<2>(pos), radii, p}, targets, start, goal,
                           d, o);
      },
      py::arg("candidate_trays"), py::arg("candidate_positions"), py::arg("target_trays"),
      py::arg("start_Map"), py::arg("goal_Map"), py::arg("distance"),
      py::arg("options") = StopSelectionOptions{},
      py::arg("candidate_radii") = std::vector<double>{},
      py::arg("candidate_p") = std::vector<double>{},
      "Stops covering every target tray once and their order (stop_selection.h): fewest stops "
      "then shortest route (paper V-E); MOST_ROBUST: highest mean candidate_radii first; "
      "EXPECTED_TIME (and plan_p_min): needs candidate_p, the success probabilities.");
}

void bindPlanStage(py::module_& m) {

  py::class_<PlanOptions>(m, "PlanOptions",
                          "Options of plan_sequence: intersections (sigma [m]) and stop selection.")
      .def(py::init<>())
      .def(py::init([](double sigma) {
             PlanOptions o;
             o.intersections.sigma = sigma;
             return o;
           }),
           py::arg("sigma"))
      .def_readwrite("intersections", &PlanOptions::intersections, "sigma lives here [m]")
      .def_readwrite("selection", &PlanOptions::selection, "stop selection options")
      .def_property(
          "sigma", [](const PlanOptions& o) { return o.intersections.sigma; },
          [](PlanOptions& o, double s) { o.intersections.sigma = s; },
          "shortcut for intersections.sigma [m]")
      .def("validate", &PlanOptions::validate, "Empty string when valid, else what is wrong.");
  py::class_<PlanStop>(m, "PlanStop", "One base stop.")
      .def_readonly("position", &PlanStop::position, "where the base stops (placement), Map [m]")
      .def_readonly("centre", &PlanStop::centre, "inscribed circle centre, Map [m]")
      .def_readonly("naive_position", &PlanStop::naive_position, "centroid stop, Map [m]")
      .def_readonly("max_position", &PlanStop::max_position, "argmax of P, Map [m]")
      .def_readonly("p_success", &PlanStop::p_success, "success probability at position")
      .def_readonly("p_centre", &PlanStop::p_centre, "... at the inscribed centre")
      .def_readonly("p_naive", &PlanStop::p_naive, "... at the centroid stop")
      .def_readonly("p_max", &PlanStop::p_max, "... at max_position")
      .def_readonly("clearance", &PlanStop::clearance,
                    "position to the nearest non-member square [m]")
      .def_readonly("trays", &PlanStop::trays, "tray ids served (ascending)")
      .def_readonly("yaws", &PlanStop::yaws, "base yaw per tray [rad]")
      .def_readonly("objects", &PlanStop::objects, "object indices per tray")
      .def_readonly("inscribed_radius", &PlanStop::inscribed_radius, "[m]")
      .def_readonly("cell_count", &PlanStop::cell_count, "member cells")
      .def_readonly("intersection", &PlanStop::intersection,
                    "index into Plan.intersections.intersections");
  py::class_<TrayStatus> ts(m, "TrayStatus", "Whether a tray is covered by the plan, and why not.");
  py::enum_<TrayStatus::Status>(ts, "Status", "Status of the result.")
      .value("COVERED", TrayStatus::Status::kCovered)
      .value("EMPTY_REGION", TrayStatus::Status::kEmptyRegion)
      .value("THIN_REGION", TrayStatus::Status::kThinRegion)
      .value("UNREACHABLE", TrayStatus::Status::kUnreachable);
  ts.def_readonly("tray_id", &TrayStatus::tray_id, "tray id")
      .def_readonly("status", &TrayStatus::status, "status enum")
      .def_readonly("message", &TrayStatus::message, "why (empty when OK)");
  py::class_<StageTimings>(m, "StageTimings", "[s]")
      .def_readonly("explore_s", &StageTimings::explore_s, "forming the ANDs [s]")
      .def_readonly("robust_s", &StageTimings::robust_s, "inscribed circles [s]")
      .def_readonly("success_s", &StageTimings::success_s, "success maps [s]")
      .def_readonly("select_s", &StageTimings::select_s, "exact cover search [s]")
      .def_readonly("route_s", &StageTimings::route_s, "routing [s]");
  py::class_<Plan> plan(m, "Plan", "Stops in visiting order, route and per-tray status.");
  py::enum_<Plan::Status>(plan, "Status", "Status of the result.")
      .value("OK", Plan::Status::kOk)
      .value("PARTIAL", Plan::Status::kPartial)
      .value("NO_PLAN", Plan::Status::kNoPlan);
  plan.def_readonly("status", &Plan::status, "status enum")
      .def_readonly("message", &Plan::message, "why (empty when OK)")
      .def_readonly("start", &Plan::start, "Map [m]")
      .def_readonly("goal", &Plan::goal, "Map [m]")
      .def_readonly("stops", &Plan::stops, "stops in visiting order")
      .def_readonly("route_length", &Plan::route_length, "[m]")
      .def_readonly("route_exact", &Plan::route_exact, "route from Held-Karp (optimal)")
      .def_property_readonly(
          "polyline", [](const Plan& p) { return pointsArray<2>(p.polyline); },
          "(K, 2) travelled path, Map [m]")
      .def_readonly("trays", &Plan::trays, "tray ids / trays")
      .def_readonly("min_stops", &Plan::min_stops, "fewest stops covering the trays")
      .def_readonly("covers_evaluated", &Plan::covers_evaluated, "covers routed")
      .def_readonly("covers_truncated", &Plan::covers_truncated,
                    "the cover search hit max_covers (the choice is the best seen)")
      .def_readonly("max_covers", &Plan::max_covers, "the search bound in force")
      .def_readonly("rule", &Plan::rule, "AcceptanceRule used")
      .def_readonly("placement", &Plan::placement, "StopPlacement used")
      .def_readonly("placement_margin", &Plan::placement_margin, "placement margin used")
      .def_readonly("objective", &Plan::objective, "StopObjective used")
      .def_readonly("sigma", &Plan::sigma, "[m]")
      .def_readonly("p_min", &Plan::p_min, "PROBABILITY rule threshold")
      .def_readonly("plan_p_min", &Plan::plan_p_min, "whole-plan target (0: none)")
      .def_readonly("plan_target_met", &Plan::plan_target_met, "plan_p_min met")
      .def_readonly("success", &Plan::success, "product of the stops' p_success")
      .def_readonly("expected_time", &Plan::expected_time, "ExpectedTime [s]")
      .def_readonly("time", &Plan::time, "ExpectedTimeOptions it was computed with")
      .def_readonly("intersections", &Plan::intersections,
                    "intersection enumeration (options or result)")
      .def_readonly("timings", &Plan::timings, "stage wall times [s]")
      .def("mean_inscribed_radius", &Plan::meanInscribedRadius, "[m]")
      .def("mean_success", &Plan::meanSuccess, "mean p_success of the stops")
      .def("objective_value", &Plan::objectiveValue,
           "route [m], mean radius [m] or expected time [s], per the objective")
      .def("to_json", &planToJson, py::arg("indent") = 2, "plan.json text (see plan_writer.h)");
  m.def("plan_sequence", &planSequence, py::arg("grid"), py::arg("trays"), py::arg("start_Map"),
        py::arg("goal_Map"), py::arg("distance"), py::arg("options") = PlanOptions{},
        py::call_guard<py::gil_scoped_release>(),
        "Tray regions -> intersections -> robust stops -> fewest-stop, shortest-route plan.");
}

void bindSchemes(py::module_& m) {
  py::class_<TrayObjectMasks>(m, "TrayObjectMasks", "A regularly filled tray: one mask per object.")
      .def(py::init<>())
      .def_readwrite("tray_id", &TrayObjectMasks::tray_id, "tray id")
      .def_readwrite("yaw", &TrayObjectMasks::yaw, "[rad]")
      .def_readwrite("object_masks", &TrayObjectMasks::object_masks, "list of uint8 masks")
      .def_readwrite("pick_order", &TrayObjectMasks::pick_order, "object indices; empty: 0, 1, ...");
  py::class_<TrayLevelMasks>(m, "TrayLevelMasks", "A randomly filled tray: masks per fill level.")
      .def(py::init<>())
      .def_readwrite("tray_id", &TrayLevelMasks::tray_id, "tray id")
      .def_readwrite("yaw", &TrayLevelMasks::yaw, "[rad]")
      .def_readwrite("all_mask", &TrayLevelMasks::all_mask, "Rand/ALL mask")
      .def_readwrite("fill_levels", &TrayLevelMasks::fill_levels, "fractions in (0, 1]")
      .def_readwrite("level_masks", &TrayLevelMasks::level_masks, "one mask per fill level")
      .def_readwrite("objects", &TrayLevelMasks::objects, "object indices per tray");
  py::enum_<Scheme>(m, "Scheme", "Update schemes of paper section VI.")
      .value("REG_ALL", Scheme::kRegAll)
      .value("REG_UPDATE_R", Scheme::kRegUpdateR)
      .value("REG_UPDATE_T", Scheme::kRegUpdateT)
      .value("RAND_ALL", Scheme::kRandAll)
      .value("RAND_UPDATE_R", Scheme::kRandUpdateR);
  py::enum_<UpdateStops>(m, "UpdateStops", "What the update schemes spend larger regions on.")
      .value("FEWEST", UpdateStops::kFewest, "re-plan each round for the fewest stops")
      .value("STATIC_COUNT", UpdateStops::kStaticCount,
             "keep at most the static plan's stop count, most robust cover");
  py::class_<SchemeRound>(m, "SchemeRound",
                          "One pick round of a scheme: its plan and robustness [m].")
      .def_readonly("round", &SchemeRound::round, "round index (0-based)")
      .def_readonly("plan", &SchemeRound::plan, "the round's plan")
      .def_readonly("robustness", &SchemeRound::robustness, "[m]")
      .def_readonly("success", &SchemeRound::success, "mean P of the round's stops")
      .def_readonly("plan_success", &SchemeRound::plan_success, "P of the round's plan");
  py::class_<SchemeResult> sr(m, "SchemeResult",
                              "Every round of an update scheme and the average robustness [m].");
  py::enum_<SchemeResult::Status>(sr, "Status", "Status of the result.")
      .value("OK", SchemeResult::Status::kOk)
      .value("PARTIAL", SchemeResult::Status::kPartial)
      .value("NO_PLAN", SchemeResult::Status::kNoPlan);
  sr.def_readonly("status", &SchemeResult::status, "status enum")
      .def_readonly("message", &SchemeResult::message, "why (empty when OK)")
      .def_readonly("scheme", &SchemeResult::scheme, "update scheme")
      .def_readonly("static_plan", &SchemeResult::static_plan, "one plan serves every round")
      .def_readonly("rounds", &SchemeResult::rounds, "one per pick round")
      .def_readonly("average_robustness", &SchemeResult::average_robustness, "[m]")
      .def_readonly("average_success", &SchemeResult::average_success,
                    "mean over rounds of the stops' mean P")
      .def_readonly("average_plan_success", &SchemeResult::average_plan_success,
                    "mean over rounds of the plan's P")
      .def_readonly("update_stops", &SchemeResult::update_stops, "UpdateStops")
      .def_readonly("stop_budget", &SchemeResult::stop_budget,
                    "STATIC_COUNT: the static plan's stop count")
      .def("to_json", &schemeToJson, py::arg("indent") = 2,
           "Scheme JSON text (see plan_writer.h).");
  m.def("parse_regular_scheme", &parseRegularScheme, py::arg("name"),
        "'all', 'updateR' or 'updateT' (any case) as a Scheme.");
  m.def("parse_update_stops", &parseUpdateStops, py::arg("name"),
        "'fewest' or 'static' (any case) as UpdateStops.");
  m.def("run_regular_scheme", &runRegularScheme, py::arg("scheme"), py::arg("grid"),
        py::arg("trays"), py::arg("start_Map"), py::arg("goal_Map"), py::arg("distance"),
        py::arg("options") = PlanOptions{}, py::arg("update_stops") = UpdateStops::kFewest,
        py::call_guard<py::gil_scoped_release>(),
        "Plans every round of REG_ALL / REG_UPDATE_R / REG_UPDATE_T.");
  m.def("run_random_scheme", &runRandomScheme, py::arg("scheme"), py::arg("grid"), py::arg("trays"),
        py::arg("start_Map"), py::arg("goal_Map"), py::arg("distance"),
        py::arg("options") = PlanOptions{}, py::arg("update_stops") = UpdateStops::kFewest,
        py::call_guard<py::gil_scoped_release>(), "Plans RAND_ALL / RAND_UPDATE_R.");
  m.def(
      "pairing_pick_order",
      [](const std::vector<py::object>& trays) {
        std::vector<std::vector<Eigen::Vector2d>> p;
        for (const auto& t : trays) p.push_back(arrayPoints<2>(t));
        return pairingPickOrder(p);
      },
      py::arg("p_TrayObject"),
      "The paper's pairing pick order; one (N_k, 2) array of object positions per tray [m].");
  m.def("fill_level_for", &fillLevelFor, py::arg("fill_levels"), py::arg("remaining_fraction"),
        "Index of the fill level used when remaining_fraction of the objects remain.");
}

void bindExecution(py::module_& m) {
  py::class_<ExecutionCheckOptions>(
      m, "ExecutionCheckOptions",
      "Monte Carlo check: mean deviation sigma [m], yaw std [rad], trials, seed.")
      .def(py::init<>())
      .def_readwrite("sigma", &ExecutionCheckOptions::sigma, "mean deviation [m]")
      .def_readwrite("yaw_std", &ExecutionCheckOptions::yaw_std, "[rad]")
      .def_readwrite("trials", &ExecutionCheckOptions::trials, "Monte Carlo trials")
      .def_readwrite("seed", &ExecutionCheckOptions::seed, "random seed (same seed, same result)")
      .def("axis_std", &ExecutionCheckOptions::axisStd, "sigma / sqrt(pi/2) [m]");
  py::class_<StopExecution>(m, "StopExecution", "Monte Carlo success fractions of one stop.")
      .def_readonly("success", &StopExecution::success, "fraction of trials OK at the position")
      .def_readonly("success_centre", &StopExecution::success_centre,
                    "fraction of trials OK at the circle centre")
      .def_readonly("success_max", &StopExecution::success_max,
                    "fraction of trials OK at the argmax of P")
      .def_readonly("ok_without_error", &StopExecution::ok_without_error,
                    "predicate holds at the position")
      .def_readonly("max_ok_without_error", &StopExecution::max_ok_without_error,
                    "predicate holds at the argmax")
      .def_readonly("success_naive", &StopExecution::success_naive,
                    "fraction of trials OK at the naive stop")
      .def_readonly("centre_ok_without_error", &StopExecution::centre_ok_without_error,
                    "predicate holds at the planned centre")
      .def_readonly("naive_ok_without_error", &StopExecution::naive_ok_without_error,
                    "predicate holds at the naive stop");
  py::class_<ExecutionCheck>(m, "ExecutionCheck",
                             "Monte Carlo success fractions per stop and for the whole plan.")
      .def_readonly("stops", &ExecutionCheck::stops, "stops in visiting order")
      .def_readonly("plan_success", &ExecutionCheck::plan_success,
                    "fraction of trials where every stop succeeds at its position")
      .def_readonly("plan_success_max", &ExecutionCheck::plan_success_max,
                    "... at every stop's argmax")
      .def_readonly("yaw_std", &ExecutionCheck::yaw_std, "[rad]")
      .def_readonly("plan_success_centre", &ExecutionCheck::plan_success_centre,
                    "fraction of trials where every stop succeeds")
      .def_readonly("plan_success_naive", &ExecutionCheck::plan_success_naive,
                    "fraction of trials where every naive stop succeeds")
      .def_readonly("axis_std", &ExecutionCheck::axis_std, "[m]")
      .def_readonly("trials", &ExecutionCheck::trials, "Monte Carlo trials");
  m.def("check_execution", &checkExecution, py::arg("plan"), py::arg("graspable"),
        py::arg("options") = ExecutionCheckOptions{},
        "Monte Carlo check under base error; graspable(p_MapBase (2,), yaw, tray_id, "
        "object_index) -> bool is called from this thread.");
}

void bindWriters(py::module_& m) {
  m.def("plan_to_json", &planToJson, py::arg("plan"), py::arg("indent") = 2, "plan.json text.");
  m.def("scheme_to_json", &schemeToJson, py::arg("scheme"), py::arg("indent") = 2,
        "Scheme JSON text.");
  m.def("write_plan_json", &writePlanJson, py::arg("path"), py::arg("plan"),
        "Writes plan.json atomically.");
  m.def("write_scheme_json", &writeSchemeJson, py::arg("path"), py::arg("scheme"),
        "Writes the scheme JSON atomically.");
  py::class_<TopViewOptions>(m, "TopViewOptions", "Options of the plan top view PNG.")
      .def(py::init<>())
      .def_readwrite("pixels_per_cell", &TopViewOptions::pixels_per_cell,
                     "image pixels per grid cell");
  m.def(
      "render_top_view_png",
      [](const BaseGrid& g, const std::vector<TrayMask>& t, const Plan& p,
         const TopViewOptions& o) { return py::bytes(renderTopViewPng(g, t, p, o)); },
      py::arg("grid"), py::arg("trays"), py::arg("plan"), py::arg("options") = TopViewOptions{},
      "PNG bytes of the top view (regions, intersections, circles, route).");
  m.def("write_top_view_png", &writeTopViewPng, py::arg("path"), py::arg("grid"), py::arg("trays"),
        py::arg("plan"), py::arg("options") = TopViewOptions{},
        "Writes the top view PNG atomically.");
}

}  // namespace

void bindPlan(py::module_& m) {
  bindCircles(m);
  bindSuccess(m);
  bindIntersections(m);
  bindRoutes(m);
  bindSelection(m);
  bindPlanStage(m);
  bindSchemes(m);
  bindExecution(m);
  bindWriters(m);
}

}  // namespace baseplan::python
