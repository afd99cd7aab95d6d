#include "baseplan/plan/scenario_planning.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <unordered_map>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/ik/kdl_ik_solver.h"
#include "baseplan/plan/distance.h"
#include "baseplan/plan/inscribed_circle.h"
#include "baseplan/reach/db_ik_query.h"
#include "baseplan/region/filtered_ik.h"
#include "baseplan/region/refined_ik.h"

namespace baseplan::plan {

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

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

const char* toString(RegionIk ik) {
  switch (ik) {
    case RegionIk::kQuery:
      return "query";
    case RegionIk::kQueryNeighbourhood:
      return "query_neighbourhood";
    case RegionIk::kQueryFiltered:
      return "query_filtered";
    case RegionIk::kQueryRefined:
      return "query_refined";
    case RegionIk::kKdl:
      return "kdl";
  }
  return "?";
}

namespace {
constexpr RegionIk kAllRegionIks[] = {RegionIk::kQuery, RegionIk::kQueryNeighbourhood,
                                      RegionIk::kQueryFiltered, RegionIk::kQueryRefined,
                                      RegionIk::kKdl};
}  // namespace

std::vector<std::string> regionIkNames() {
  std::vector<std::string> names;
  for (RegionIk ik : kAllRegionIks) names.push_back(toString(ik));
  return names;
}

RegionIk regionIkFromString(const std::string& name) {
  for (RegionIk ik : kAllRegionIks)
    if (name == toString(ik)) return ik;
  throw InputError::field("regionIkFromString", "ik",
                          "query, query_neighbourhood, query_filtered, query_refined or kdl", name);
}

std::string DatabaseOptions::validate() const {
  if (!(joint_step > 0)) return "joint_step must be > 0";
  if (!(xyz_resolution > 0)) return "xyz_resolution must be > 0";
  if (!(rpy_resolution > 0)) return "rpy_resolution must be > 0";
  if (kdl_attempts < 1) return "kdl_attempts must be >= 1";
  return "";
}

PlanningResources loadPlanningResources(const scene::Scenario& scenario,
                                        const DatabaseOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("DatabaseOptions: " + err);
  PlanningResources r;
  r.model = scene::loadScenarioRobot(scenario);
  if (!options.path.empty()) {
    r.db = reach::ReachabilityDb::load(options.path, r.model);
  } else {
    reach::DbBuildOptions o;
    o.joint_step = options.joint_step;
    o.voxels.xyz_resolution = options.xyz_resolution;
    o.voxels.rpy_resolution = options.rpy_resolution;
    r.db = reach::ReachabilityDb::build(r.model, o);
  }
  return r;
}

ScenarioRegionContext::ScenarioRegionContext(const scene::Scenario& scenario,
                                             const PlanningResources& resources, RegionIk ik,
                                             int kdl_attempts)
    : scenario_(scenario), resources_(resources) {
  if (!resources_.model || !resources_.db)
    throw InputError("ScenarioRegionContext: resources without a model or database");
  checker_ =
      scene::makeCollisionScene(resources_.model, scenario_, resources_.db->jointGrid().size());
  switch (ik) {
    case RegionIk::kQuery:
      solvers_.push_back(std::make_unique<reach::DbIkQuery>(resources_.db, false));
      break;
    case RegionIk::kQueryNeighbourhood:
      solvers_.push_back(std::make_unique<reach::DbIkQuery>(resources_.db, true));
      break;
    case RegionIk::kQueryRefined:
      solvers_.push_back(std::make_unique<reach::DbIkQuery>(resources_.db, false));
      solvers_.push_back(std::make_unique<reach::DbIkQuery>(
          resources_.db, reach::DbIkQuery::Voxels::kNearNeighbours));
      solvers_.push_back(std::make_unique<region::RefinedIk>(
          *solvers_[0], resources_.model, region::RefinedIkOptions{}, solvers_[1].get()));
      break;
    case RegionIk::kQueryFiltered: {
      solvers_.push_back(std::make_unique<reach::DbIkQuery>(resources_.db, true));
      const auto& vg = resources_.db->voxelGrid();
      solvers_.push_back(std::make_unique<region::FilteredIk>(
          *solvers_[0], resources_.model, vg.xyz_resolution, vg.rpy_resolution));
      break;
    }
    case RegionIk::kKdl: {
      // KDL solves only where the database's voxel neighbourhood is non-empty.
      ik::KdlIkOptions ko;
      ko.max_attempts = kdl_attempts;
      solvers_.push_back(std::make_unique<reach::DbIkQuery>(resources_.db, true));
      solvers_.push_back(std::make_unique<ik::KdlIkSolver>(resources_.model, ko));
      solvers_.push_back(std::make_unique<region::PrefilteredIk>(*solvers_[1], *solvers_[0]));
      break;
    }
  }
  ik_ = solvers_.back().get();
  problem_.scenario = &scenario_;
  problem_.grasps = region::modelBasedGrasps(scenario_);
  problem_.ik = ik_;
  problem_.checker = checker_.get();
}

ScenarioRegionContext::~ScenarioRegionContext() = default;

void ScenarioRegionContext::setGrasps(std::vector<grasp::GraspSet> grasps) {
  if (static_cast<int>(grasps.size()) != scenario_.objectCount())
    throw InputError("ScenarioRegionContext::setGrasps: expected " +
                     std::to_string(scenario_.objectCount()) +
                     " grasp sets (one per object), got " + std::to_string(grasps.size()));
  problem_.grasps = std::move(grasps);
}

region::RegionSet ScenarioRegionContext::compute(region::RegionOptions options) const {
  if (options.reach_radius <= 0) options.reach_radius = resources_.db->maxHorizontalReach();
  return region::computeRegions(problem_, options);
}

GraspablePredicate ScenarioRegionContext::graspablePredicate(const region::RegionSet* seeds) const {
  struct Scratches {
    std::mutex mutex;
    std::unordered_map<std::thread::id, std::unique_ptr<region::CheckerScratch>> by_thread;
  };
  auto scratches = std::make_shared<Scratches>();
  const ScenarioRegionContext* self = this;
  // Seeds: the witness of the nearest cell of the object's region within this distance.
  constexpr double kSeedRadius = 0.5;  // [m]
  const auto seedFor = [seeds](const Eigen::Vector2d& p, int tray,
                               int object) -> const region::GraspWitness* {
    if (seeds == nullptr) return nullptr;
    for (const region::ObjectRegion& o : seeds->objects)
      if (o.tray == tray && o.object == object)
        return region::nearestWitness(*seeds, o, p, kSeedRadius);
    return nullptr;
  };
  return [self, scratches, seedFor](const Eigen::Vector2d& p, double yaw, int tray, int object) {
    region::CheckerScratch* scratch = nullptr;
    {
      std::lock_guard<std::mutex> lock(scratches->mutex);
      auto& s = scratches->by_thread[std::this_thread::get_id()];
      if (!s) s = self->checker_->makeScratch();
      scratch = s.get();
    }
    const auto& sc = self->scenario_;
    if (tray < 0 || tray >= static_cast<int>(sc.trays.size()))
      throw InputError::field("graspablePredicate", "tray", "an index into Scenario::trays",
                              std::to_string(tray));
    const Eigen::Isometry3d X_MapBase = planarPose(p.x(), p.y(), yaw);
    if (object >= 0)
      return region::objectGraspableAt(self->problem_, X_MapBase, tray, object, *scratch, nullptr,
                                       seedFor(p, tray, object));
    for (int j : sc.trays[tray].targetIndices())
      if (!region::objectGraspableAt(self->problem_, X_MapBase, tray, j, *scratch, nullptr,
                                     seedFor(p, tray, j)))
        return false;
    return true;
  };
}

std::string ScenarioFloorOptions::validate() const {
  const std::string m = map.validate();
  if (!m.empty()) return m;
  if (!(robot_height > octomap_min_z)) return "robot_height must exceed octomap_min_z";
  if (!(margin >= 0)) return "margin must be >= 0";
  if (!(base_height >= 0)) return "base_height must be >= 0";
  if (!(upper_body_radius >= 0)) return "upper_body_radius must be >= 0";
  return "";
}

FloorFootprint scenarioFootprint(const scene::Scenario& scenario,
                                 const ScenarioFloorOptions& options) {
  FloorFootprint fp;
  const auto spansBody = [&](const Eigen::Vector2d& z) {
    return z.y() >= options.octomap_min_z && z.x() <= options.robot_height;
  };
  for (const auto& t : scenario.tables) {
    FloorRect r;
    r.centre = t.X_MapTable.translation().head<2>();
    r.half_extents = 0.5 * t.size;
    r.yaw = yawOf(t.X_MapTable);
    const double underside = t.X_MapTable.translation().z() - t.thickness;
    if (t.leg <= 0 || underside <= options.base_height) {
      fp.rects.push_back(r);
      continue;
    }
    // Kick space: legs, and the top for the upper body only.
    r.inflation = options.upper_body_radius;
    fp.rects.push_back(r);
    for (const scene::BoxShape& part : t.parts()) {
      if (part.id != t.id + "/leg") continue;
      FloorRect leg;
      leg.centre = part.X_MapBox.translation().head<2>();
      leg.half_extents = 0.5 * part.size.head<2>();
      leg.yaw = yawOf(part.X_MapBox);
      fp.rects.push_back(leg);
    }
  }
  for (const auto& s : scenario.shelves) {
    FloorRect r;
    r.centre = s.X_MapShelf.translation().head<2>();
    r.half_extents = 0.5 * s.size.head<2>();
    r.yaw = yawOf(s.X_MapShelf);
    fp.rects.push_back(r);
  }
  for (const auto& b : scenario.boxes)
    if (spansBody(boxHeightRange(b.X_MapBox, b.size)))
      fp.rects.push_back(boxFootprint(b.X_MapBox, b.size));
  for (const auto& c : scenario.cylinders) {
    const Eigen::Matrix3d R = c.X_MapCylinder.rotation();
    const Eigen::Vector3d size(2 * c.radius, 2 * c.radius, c.length);
    if (!spansBody(boxHeightRange(c.X_MapCylinder, size))) continue;
    if (std::abs(R(2, 2)) > 1.0 - 1e-9)
      fp.circles.push_back({c.X_MapCylinder.translation().head<2>(), c.radius});
    else
      fp.rects.push_back(boxFootprint(c.X_MapCylinder, size));
  }
  if (options.include_trays)
    for (const auto& t : scenario.trays) {
      FloorRect r = boxFootprint(t.X_MapTray, t.size);
      // A tray above the base (on a table with kick space) blocks the upper body only, as the top.
      if (t.X_MapTray.translation().z() - t.floor_thickness > options.base_height)
        r.inflation = options.upper_body_radius;
      fp.rects.push_back(r);
    }
  return fp;
}

std::vector<Eigen::Vector2d> octomapFloorPoints(const std::string& path, double min_z,
                                                double max_z) {
  octomap::OcTree tree(0.1);
  if (!tree.readBinary(path))
    throw InputError::field("octomapFloorPoints", "path", "a readable OctoMap .bt file", path);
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

Eigen::Vector2d scenarioStart(const scene::Scenario& scenario, const region::BaseGrid& grid) {
  if (scenario.has_start) return scenario.start.head<2>();
  return grid.cellCentre(0, 0);
}

Eigen::Vector2d scenarioGoal(const scene::Scenario& scenario, const region::BaseGrid& grid) {
  if (scenario.has_goal) return scenario.goal.head<2>();
  return grid.cellCentre(0, std::max(0, grid.ny - 1));
}

std::shared_ptr<FloorMap> scenarioFloorMap(const scene::Scenario& scenario,
                                           const region::BaseGrid& grid,
                                           const ScenarioFloorOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("ScenarioFloorOptions: " + err);
  const FloorFootprint fp = scenarioFootprint(scenario, options);
  std::vector<Eigen::Vector2d> points;
  if (!scenario.octomap.empty())
    points = octomapFloorPoints(scenario.octomap, options.octomap_min_z, options.robot_height);
  Eigen::Vector2d lo(grid.origin_x - 0.5 * grid.step, grid.origin_y - 0.5 * grid.step);
  Eigen::Vector2d hi = lo + grid.step * Eigen::Vector2d(grid.nx, grid.ny);
  const auto grow = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  grow(scenarioStart(scenario, grid));
  grow(scenarioGoal(scenario, grid));
  for (const auto& r : fp.rects) {
    const double e = r.half_extents.norm();
    grow(r.centre - Eigen::Vector2d::Constant(e));
    grow(r.centre + Eigen::Vector2d::Constant(e));
  }
  for (const auto& c : fp.circles) {
    grow(c.centre - Eigen::Vector2d::Constant(c.radius));
    grow(c.centre + Eigen::Vector2d::Constant(c.radius));
  }
  // OctoMap points only widen the map when they are near the planning area (a large OctoMap of a
  // whole hall must not blow up the routing grid): keep those within the current bounds + margin.
  std::vector<Eigen::Vector2d> near;
  const Eigen::Vector2d m = Eigen::Vector2d::Constant(options.margin);
  for (const auto& p : points)
    if ((p.array() >= (lo - m).array()).all() && (p.array() <= (hi + m).array()).all())
      near.push_back(p);
  auto map = std::make_shared<FloorMap>(lo - m, hi + m, options.map);
  map->addFootprint(fp);
  map->addOccupiedPoints(near);
  return map;
}

std::vector<RegularTray> regularTrays(const scene::Scenario& scenario,
                                      const region::RegionSet& regions,
                                      std::vector<std::vector<int>>* object_index) {
  const std::vector<int> targets = scenario.targetTrayIndices();
  std::vector<RegularTray> out;
  if (object_index) object_index->clear();
  for (const auto& tr : regions.trays) {
    if (std::find(targets.begin(), targets.end(), tr.tray) == targets.end()) continue;
    if (tr.target_objects.empty()) continue;
    RegularTray rt;
    rt.tray_id = tr.tray;
    rt.yaw = tr.yaw;
    std::vector<int> idx;
    for (int j : tr.target_objects) {
      const region::ObjectRegion* o = nullptr;
      for (const auto& cand : regions.objects)
        if (cand.tray == tr.tray && cand.object == j) o = &cand;
      if (!o)
        throw InputError::field("regularTrays", "regions.objects",
                                "a region for every target object", "none for " + tr.tray_id);
      rt.object_masks.push_back(o->mask);
      idx.push_back(j);
    }
    out.push_back(std::move(rt));
    if (object_index) object_index->push_back(std::move(idx));
  }
  return out;
}

std::vector<std::vector<int>> scenarioPairingOrder(
    const scene::Scenario& scenario, const std::vector<RegularTray>& trays,
    const std::vector<std::vector<int>>& object_index) {
  if (object_index.size() != trays.size())
    throw InputError::field("scenarioPairingOrder", "object_index", "one list per tray",
                            std::to_string(object_index.size()));
  std::vector<std::vector<Eigen::Vector2d>> p;
  for (std::size_t t = 0; t < trays.size(); ++t) {
    const auto& tray = scenario.trays.at(trays[t].tray_id);
    std::vector<Eigen::Vector2d> pts;
    for (int j : object_index[t])
      pts.push_back(tray.objects.at(j).X_TrayObject.translation().head<2>());
    p.push_back(std::move(pts));
  }
  return pairingPickOrder(p);
}

Scheme regularSchemeFromString(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  if (n == "all") return Scheme::kRegAll;
  if (n == "updater") return Scheme::kRegUpdateR;
  if (n == "updatet") return Scheme::kRegUpdateT;
  throw InputError::field("regularSchemeFromString", "scheme", "all, updateR or updateT", name);
}

std::string ScenarioPlanOptions::validate() const {
  if (scheme != Scheme::kRegAll && scheme != Scheme::kRegUpdateR && scheme != Scheme::kRegUpdateT)
    return "scheme must be a regular scheme (all, updateR, updateT)";
  if (std::isnan(sigma)) return "sigma must be a number";
  if (!straight_line) {
    const std::string f = floor.validate();
    if (!f.empty()) return f;
  }
  return "";
}

ScenarioPlan planScenario(const scene::Scenario& scenario, const region::RegionSet& regions,
                          const ScenarioPlanOptions& options) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("ScenarioPlanOptions: " + err);
  ScenarioPlan sp;
  sp.sigma = options.sigma >= 0 ? options.sigma : scenario.sigma;
  sp.trays = regularTrays(scenario, regions, &sp.object_index);
  if (sp.trays.empty())
    throw InputError::field("planScenario", "regions", "at least one target tray", "none");
  if (options.scheme == Scheme::kRegUpdateT) {
    const auto order = scenarioPairingOrder(scenario, sp.trays, sp.object_index);
    for (std::size_t t = 0; t < sp.trays.size(); ++t) sp.trays[t].pick_order = order[t];
  }
  sp.start = scenarioStart(scenario, regions.grid);
  sp.goal = scenarioGoal(scenario, regions.grid);
  std::unique_ptr<DistanceModel> distance;
  if (options.straight_line) {
    distance = std::make_unique<StraightLineDistance>();
  } else {
    const auto t0 = std::chrono::steady_clock::now();
    sp.floor = scenarioFloorMap(scenario, regions.grid, options.floor);
    sp.floor_s = seconds(t0);
    distance = std::make_unique<FloorMapDistance>(sp.floor);
  }
  PlanOptions po = options.plan;
  po.intersections.sigma = sp.sigma;
  sp.scheme = runRegularScheme(options.scheme, regions.grid, sp.trays, sp.start, sp.goal, *distance,
                               po, options.update_stops);
  return sp;
}

Plan withScenarioObjectIndices(const Plan& plan, const std::vector<RegularTray>& trays,
                               const std::vector<std::vector<int>>& object_index) {
  Plan out = plan;
  for (auto& stop : out.stops)
    for (std::size_t k = 0; k < stop.trays.size(); ++k) {
      std::size_t t = 0;
      while (t < trays.size() && trays[t].tray_id != stop.trays[k]) ++t;
      if (t == trays.size() || k >= stop.objects.size()) continue;
      for (int& j : stop.objects[k]) j = object_index.at(t).at(j);
    }
  return out;
}

std::vector<TrayRegion> roundTrayMasks(const ScenarioPlan& plan, int round) {
  if (round < 0) throw InputError::field("roundTrayMasks", "round", ">= 0", std::to_string(round));
  std::vector<TrayRegion> out;
  for (const auto& t : plan.trays) {
    std::vector<int> order = t.pick_order;
    if (order.empty())
      for (int j = 0; j < static_cast<int>(t.object_masks.size()); ++j) order.push_back(j);
    std::vector<int> objs;
    switch (plan.scheme.scheme) {
      case Scheme::kRegUpdateR:
        objs.assign(order.begin() + std::min<std::size_t>(round, order.size()), order.end());
        break;
      case Scheme::kRegUpdateT:
        if (round < static_cast<int>(order.size())) objs = {order[round]};
        break;
      default:
        objs = order;
    }
    if (objs.empty()) continue;
    region::RegionMask m = t.object_masks.at(objs[0]);
    for (int j : objs) m &= t.object_masks.at(j);
    out.push_back({t.tray_id, m});
  }
  return out;
}

double partitionRobustness(const region::BaseGrid& grid, const std::vector<TrayRegion>& masks,
                           const std::vector<std::vector<int>>& partition) {
  double sum = 0;
  int groups = 0;
  for (const auto& group : partition) {
    region::RegionMask m(grid.size(), true);
    bool any = false;
    for (int id : group)
      for (const auto& t : masks)
        if (t.tray_id == id) {
          m &= t.mask;
          any = true;
        }
    if (!any) continue;
    const InscribedCircle c = inscribedCircle(grid, m);
    sum += c.found ? c.radius : 0.0;
    ++groups;
  }
  return groups ? sum / groups : 0.0;
}

std::vector<TrayRegion> planTrayRegions(const region::RegionSet& regions) {
  std::vector<TrayRegion> out;
  for (const auto& t : regions.trays) out.push_back({t.tray, t.mask});
  return out;
}

std::string TraySpacingOptions::validate() const {
  if (!(sigma > 0)) return "sigma must be > 0";
  for (double s : spacings)
    if (!(s > 0)) return "spacings must be > 0";
  if (!row_direction.allFinite()) return "row_direction must be finite";
  if (!(regions.grid_step > 0)) return "regions.grid_step must be > 0";
  return "";
}

TraySpacingResult sweepTraySpacingWithRegions(
    const scene::Scenario& base, int tray, const PlanningResources& resources,
    const TraySpacingOptions& options, RegionIk ik,
    const std::function<void(const TraySpacingRow&)>& progress) {
  const std::string err = options.validate();
  if (!err.empty()) throw InputError("TraySpacingOptions: " + err);
  if (tray < 0 || tray >= static_cast<int>(base.trays.size()))
    throw InputError::field("sweepTraySpacingWithRegions", "tray", "an index into base.trays",
                            std::to_string(tray));
  std::vector<double> spacings = options.spacings;
  if (spacings.empty())
    for (int i = 0; i <= 16; ++i) spacings.push_back(0.40 + 0.05 * i);
  std::sort(spacings.begin(), spacings.end());
  const scene::Tray& a = base.trays[tray];
  Eigen::Vector2d dir = options.row_direction;
  if (dir.norm() < 1e-12) dir = -a.X_MapTray.rotation().col(0).head<2>();
  if (dir.norm() < 1e-12)
    throw InputError::field("sweepTraySpacingWithRegions", "row_direction",
                            "a horizontal direction", "a vertical tray x axis");
  dir.normalize();

  TraySpacingResult result;
  bool ok_so_far = true;
  for (double s : spacings) {
    scene::Scenario sc = base;
    scene::Tray ta = a, tb = a;
    tb.id = a.id + "_neighbour";
    tb.X_MapTray.translation().head<2>() += s * dir;
    sc.trays = {ta, tb};
    sc.target_trays = {ta.id, tb.id};
    const std::string verr = sc.validate();
    if (!verr.empty())
      throw InputError("sweepTraySpacingWithRegions: spacing " + std::to_string(s) + ": " + verr);
    ScenarioRegionContext ctx(sc, resources, ik);
    region::RegionOptions ro = options.regions;
    ro.trays = {0, 1};
    const region::RegionSet rs = ctx.compute(ro);
    TraySpacingRow row;
    row.spacing = s;
    row.status = rs.status;
    row.region_s = rs.seconds;
    row.cells_a = rs.trays[0].mask.count();
    row.cells_b = rs.trays[1].mask.count();
    const region::RegionMask both = rs.trays[0].mask & rs.trays[1].mask;
    row.cells_both = both.count();
    const InscribedCircle c = inscribedCircle(rs.grid, both);
    row.radius = c.found ? c.radius : 0.0;
    row.centre = c.found ? c.centre : Eigen::Vector2d(NAN, NAN);
    ok_so_far = ok_so_far && row.radius >= options.sigma;
    if (ok_so_far) result.largest_spacing = s;
    result.rows.push_back(row);
    if (progress) progress(row);
  }
  return result;
}

}  // namespace baseplan::plan
