#include "baseplan/pipeline/scenario_floor.h"

#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/scene/octree_file.h"

namespace baseplan::pipeline {

using plan::FloorFootprint;
using plan::FloorMap;
using plan::FloorRect;
using plan::RectDistance;
using plan::circleDistance;

namespace {

double yawOf(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d R = X.rotation();
  return std::atan2(R(1, 0), R(0, 0));
}

// Footprint (Map xy) of a box posed by X with full size: the bounding rectangle of its eight
// corners' projections when the box is tilted, its own rectangle when upright.
FloorRect boxFootprint(const Eigen::Isometry3d& X, const Eigen::Vector3d& size) {
  const Eigen::Matrix3d R = X.rotation();
  FloorRect r;
  r.centre = X.translation().head<2>();
  if (std::abs(R(2, 2)) > 1.0 - 1e-9) {
    r.yaw = yawOf(X);
    r.half_extents = 0.5 * size.head<2>();
    return r;
  }
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p(((c & 1) ? 0.5 : -0.5) * size.x(), ((c & 2) ? 0.5 : -0.5) * size.y(),
                            ((c & 4) ? 0.5 : -0.5) * size.z());
    const Eigen::Vector2d q = (X * p).head<2>();
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  r.centre = 0.5 * (lo + hi);
  r.half_extents = 0.5 * (hi - lo);
  r.yaw = 0.0;
  return r;
}

// z range [lo, hi] of a posed box.
Eigen::Vector2d boxHeightRange(const Eigen::Isometry3d& X, const Eigen::Vector3d& size) {
  const Eigen::Matrix3d R = X.rotation();
  const double half = 0.5 * (std::abs(R(2, 0)) * size.x() + std::abs(R(2, 1)) * size.y() +
                             std::abs(R(2, 2)) * size.z());
  return {X.translation().z() - half, X.translation().z() + half};
}

}  // namespace

std::string ScenarioFloorOptions::validate() const {
  const std::string m = map.validate();
  if (!m.empty()) return m;
  const auto given = [](double v) { return !std::isnan(v); };
  if (!std::isfinite(octomap_min_z)) return "octomap_min_z must be a finite number";
  if (given(robot_height) && !(robot_height > octomap_min_z && std::isfinite(robot_height)))
    return "robot_height must exceed octomap_min_z";
  if (!(margin >= 0) || !std::isfinite(margin)) return "margin must be >= 0";
  for (const auto& [name, v] : {std::pair{"base_radius", base_radius},
                                {"base_height", base_height},
                                {"upper_body_radius", upper_body_radius}})
    if (given(v) && !(v >= 0 && std::isfinite(v))) return std::string(name) + " must be >= 0";
  return "";
}

ScenarioFloorOptions resolveFloorOptions(const scene::Scenario& scenario,
                                         const ScenarioFloorOptions& options) {
  const scene::BaseFootprint& robot = scenario.robot.footprint;
  if (const std::string e = robot.validate(); !e.empty())
    throw InputError(scenario.sourceName() + ": robot.footprint." + e);
  ScenarioFloorOptions o = options;
  const auto fill = [](double& v, double from_robot) {
    if (std::isnan(v)) v = from_robot;
  };
  fill(o.base_radius, robot.radius);
  fill(o.robot_height, robot.height);
  fill(o.base_height, robot.base_top);
  fill(o.upper_body_radius, robot.upper_body_radius);
  o.map.inflation_radius = o.base_radius;
  if (const std::string e = o.validate(); !e.empty())
    throw InputError("ScenarioFloorOptions: " + e);
  return o;
}

namespace {

// The scenario element a footprint shape comes from, as its field and id: tables[2] "bench".
std::string elementName(const char* list, std::size_t index, const std::string& id) {
  return std::string(list) + "[" + std::to_string(index) + "] \"" + id + "\"";
}

// scenarioFootprint with options already resolved (resolveFloorOptions). `owners`, when given,
// receives the element of every rect, then of every circle, in the footprint's order.
FloorFootprint footprintWithResolved(const scene::Scenario& scenario,
                                     const ScenarioFloorOptions& options,
                                     std::vector<std::string>* rect_owners = nullptr,
                                     std::vector<std::string>* circle_owners = nullptr) {
  FloorFootprint fp;
  // Every shape pushed since the last call belongs to `name`.
  const auto owned = [&](const std::string& name) {
    if (rect_owners) rect_owners->resize(fp.rects.size(), name);
    if (circle_owners) circle_owners->resize(fp.circles.size(), name);
  };
  const auto spansBody = [&](const Eigen::Vector2d& z) {
    return z.y() >= options.octomap_min_z && z.x() <= options.robot_height;
  };
  for (std::size_t i = 0; i < scenario.tables.size(); ++i) {
    const scene::Table& t = scenario.tables[i];
    FloorRect r;
    r.centre = t.X_MapTable.translation().head<2>();
    r.half_extents = 0.5 * t.size;
    r.yaw = yawOf(t.X_MapTable);
    const double underside = t.X_MapTable.translation().z() - t.thickness;
    if (t.leg <= 0 || underside <= options.base_height) {
      fp.rects.push_back(r);
      owned(elementName("tables", i, t.id));
      continue;
    }
    // Kick space: legs, and the top for the upper body only.
    r.inflation = options.upper_body_radius;
    fp.rects.push_back(r);
    for (const scene::BoxShape& part : t.parts())
      if (part.id == t.id + "/leg") fp.rects.push_back(boxFootprint(part.X_MapBox, part.size));
    owned(elementName("tables", i, t.id));
  }
  for (std::size_t i = 0; i < scenario.shelves.size(); ++i) {
    const scene::Shelf& s = scenario.shelves[i];
    // X_MapShelf is at the centre of its footprint on the floor; the box's centre is above it.
    fp.rects.push_back(
        boxFootprint(s.X_MapShelf * Eigen::Translation3d(0, 0, 0.5 * s.size.z()), s.size));
    owned(elementName("shelves", i, s.id));
  }
  for (std::size_t i = 0; i < scenario.boxes.size(); ++i) {
    const scene::BoxShape& b = scenario.boxes[i];
    if (spansBody(boxHeightRange(b.X_MapBox, b.size)))
      fp.rects.push_back(boxFootprint(b.X_MapBox, b.size));
    owned(elementName("boxes", i, b.id));
  }
  for (std::size_t i = 0; i < scenario.cylinders.size(); ++i) {
    const scene::CylinderShape& c = scenario.cylinders[i];
    const Eigen::Matrix3d R = c.X_MapCylinder.rotation();
    const Eigen::Vector3d size(2 * c.radius, 2 * c.radius, c.length);
    if (!spansBody(boxHeightRange(c.X_MapCylinder, size))) continue;
    if (std::abs(R(2, 2)) > 1.0 - 1e-9)
      fp.circles.push_back({c.X_MapCylinder.translation().head<2>(), c.radius});
    else
      fp.rects.push_back(boxFootprint(c.X_MapCylinder, size));
    owned(elementName("cylinders", i, c.id));
  }
  if (options.include_trays)
    for (std::size_t i = 0; i < scenario.trays.size(); ++i) {
      const scene::Tray& t = scenario.trays[i];
      FloorRect r = boxFootprint(t.X_MapTray, t.size);
      // A tray above the base (on a table with kick space) blocks the upper body only, as the top.
      if (t.X_MapTray.translation().z() - t.floor_thickness > options.base_height)
        r.inflation = options.upper_body_radius;
      fp.rects.push_back(r);
      owned(elementName("trays", i, t.id));
    }
  return fp;
}

}  // namespace

FloorFootprint scenarioFootprint(const scene::Scenario& scenario,
                                 const ScenarioFloorOptions& options) {
  return footprintWithResolved(scenario, resolveFloorOptions(scenario, options));
}

std::vector<std::string> floorObstaclesAt(const scene::Scenario& scenario, const Eigen::Vector2d& p,
                                          const ScenarioFloorOptions& given) {
  const ScenarioFloorOptions options = resolveFloorOptions(scenario, given);
  std::vector<std::string> rect_owners, circle_owners, out;
  const FloorFootprint fp = footprintWithResolved(scenario, options, &rect_owners, &circle_owners);
  const auto add = [&out](const std::string& name) {
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  };
  // The floor map's own test: a shape blocks the points within its inflation of it.
  const double base = options.map.inflation_radius;
  for (std::size_t i = 0; i < fp.rects.size(); ++i) {
    const FloorRect& r = fp.rects[i];
    if (RectDistance(r)(p) <= (r.inflation < 0 ? base : r.inflation)) add(rect_owners.at(i));
  }
  for (std::size_t i = 0; i < fp.circles.size(); ++i)
    if (circleDistance(fp.circles[i], p) <= base) add(circle_owners.at(i));
  return out;
}

std::vector<Eigen::Vector2d> octomapFloorPoints(const std::string& path, double min_z,
                                                double max_z) {
  const std::unique_ptr<octomap::OcTree> tree_ptr = scene::readOcTreeFile(path);
  const octomap::OcTree& tree = *tree_ptr;
  const double res = tree.getResolution();
  std::set<std::pair<long, long>> columns;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double size = it.getSize();
    const octomap::point3d c = it.getCoordinate();
    // A pruned leaf covers n = size/res voxels per axis: it counts when one of its voxel layers
    // has its centre in [min_z, max_z], and it projects to every column it covers.
    const int n = std::max(1, static_cast<int>(std::lround(size / res)));
    bool in_range = false;
    for (int k = 0; k < n && !in_range; ++k) {
      const double z = c.z() - 0.5 * size + (k + 0.5) * res;
      in_range = z >= min_z && z <= max_z;
    }
    if (!in_range) continue;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double x = c.x() - 0.5 * size + (i + 0.5) * res;
        const double y = c.y() - 0.5 * size + (j + 0.5) * res;
        columns.insert({std::lround(std::floor(x / res)), std::lround(std::floor(y / res))});
      }
  }
  std::vector<Eigen::Vector2d> points;
  points.reserve(columns.size());
  for (const auto& [ix, iy] : columns) points.emplace_back((ix + 0.5) * res, (iy + 0.5) * res);
  return points;
}

Eigen::Vector2d scenarioStart(const scene::Scenario& scenario, const grid::BaseGrid& grid) {
  if (scenario.has_start) return scenario.start.head<2>();
  return grid.cellCentre(0, 0);
}

Eigen::Vector2d scenarioGoal(const scene::Scenario& scenario, const grid::BaseGrid& grid) {
  if (scenario.has_goal) return scenario.goal.head<2>();
  return grid.cellCentre(0, std::max(0, grid.ny - 1));
}

std::shared_ptr<FloorMap> scenarioFloorMap(const scene::Scenario& scenario,
                                           const grid::BaseGrid& grid,
                                           const ScenarioFloorOptions& given) {
  const ScenarioFloorOptions options = resolveFloorOptions(scenario, given);
  std::vector<std::string> rect_owners, circle_owners;
  const FloorFootprint fp = footprintWithResolved(scenario, options, &rect_owners, &circle_owners);
  // The map's bounds: the base grid, start, goal and every shape, each named for the message below.
  struct Extent {
    Eigen::Vector2d lo, hi;
    std::string name;
  };
  std::vector<Extent> extents;
  const Eigen::Vector2d grid_lo(grid.origin_x - 0.5 * grid.step, grid.origin_y - 0.5 * grid.step);
  const Eigen::Vector2d grid_hi = grid_lo + grid.step * Eigen::Vector2d(grid.nx, grid.ny);
  const Eigen::Vector2d start = scenarioStart(scenario, grid), goal = scenarioGoal(scenario, grid);
  extents.push_back({start, start, "start"});
  extents.push_back({goal, goal, "goal"});
  for (std::size_t i = 0; i < fp.rects.size(); ++i) {
    const Eigen::Vector2d e = Eigen::Vector2d::Constant(fp.rects[i].half_extents.norm());
    extents.push_back({fp.rects[i].centre - e, fp.rects[i].centre + e, rect_owners.at(i)});
  }
  for (std::size_t i = 0; i < fp.circles.size(); ++i) {
    const Eigen::Vector2d e = Eigen::Vector2d::Constant(fp.circles[i].radius);
    extents.push_back({fp.circles[i].centre - e, fp.circles[i].centre + e, circle_owners.at(i)});
  }
  Eigen::Vector2d lo = grid_lo, hi = grid_hi;
  for (const Extent& x : extents) {
    lo = lo.cwiseMin(x.lo);
    hi = hi.cwiseMax(x.hi);
  }
  const Eigen::Vector2d m = Eigen::Vector2d::Constant(options.margin);
  // Refused here, before the OctoMap is read or the map allocated, naming the element that widens
  // the map most (FloorMap itself would only give the bounds).
  const double step = options.map.step;
  const Eigen::Vector2d cells = FloorMap::cellCounts(lo - m, hi + m, step);
  if (!(cells.x() * cells.y() <= plan::kMaxFloorMapCells)) {
    const Extent* farthest = nullptr;
    double beyond = 0;
    for (const Extent& x : extents) {
      const double d = std::max((grid_lo - x.lo).maxCoeff(), (x.hi - grid_hi).maxCoeff());
      if (d > beyond) beyond = d, farthest = &x;
    }
    std::ostringstream s;
    s.precision(4);
    s << "at most " << static_cast<long>(plan::kMaxFloorMapCells)
      << " cells in the floor map of the routes (it covers the base grid, the start, the goal and "
         "every obstacle, "
      << options.margin << " m around)";
    std::ostringstream g;
    g.precision(6);
    g << cells.x() << " x " << cells.y() << " cells at " << step << " m: x "
      << lo.x() - options.margin << " .. " << hi.x() + options.margin << " m, y "
      << lo.y() - options.margin << " .. " << hi.y() + options.margin << " m, the base grid x "
      << grid_lo.x() << " .. " << grid_hi.x() << " m, y " << grid_lo.y() << " .. " << grid_hi.y()
      << " m";
    if (farthest)
      g << "; " << farthest->name << " reaches farthest beyond the base grid (" << beyond << " m)";
    throw InputError::field(scenario.sourceName(), "floor map", s.str(), g.str());
  }
  std::vector<Eigen::Vector2d> points;
  if (!scenario.octomap.empty())
    points = octomapFloorPoints(scenario.octomap, options.octomap_min_z, options.robot_height);
  // OctoMap points only widen the map when they are near the planning area (a large OctoMap of a
  // whole hall must not blow up the routing grid): keep those within the current bounds + margin.
  std::vector<Eigen::Vector2d> near;
  for (const auto& p : points)
    if ((p.array() >= (lo - m).array()).all() && (p.array() <= (hi + m).array()).all())
      near.push_back(p);
  auto map = std::make_shared<FloorMap>(lo - m, hi + m, options.map);
  map->addFootprint(fp);
  map->addOccupiedPoints(near);
  return map;
}

}  // namespace baseplan::pipeline
