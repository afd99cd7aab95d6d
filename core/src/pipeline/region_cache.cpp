#include "baseplan/pipeline/region_cache.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"

namespace baseplan::pipeline {
namespace fs = std::filesystem;
namespace {

std::string envOr(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

// Two FNV-1a streams with different offsets: a 128-bit key.
struct Hasher {
  std::uint64_t a = 14695981039346656037ULL, b = 0x6c62272e07bb0142ULL;
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      a = (a ^ p[i]) * 1099511628211ULL;
      b = (b ^ p[i]) * 0x100000001b3ULL;
      b ^= b >> 29;
    }
  }
  void add(double v) {
    if (v == 0.0) v = 0.0;  // -0 as +0
    bytes(&v, sizeof v);
  }
  void add(std::uint64_t v) { bytes(&v, sizeof v); }
  void add(int v) { add(static_cast<std::uint64_t>(static_cast<std::int64_t>(v))); }
  void add(const std::string& s) {
    add(static_cast<std::uint64_t>(s.size()));
    bytes(s.data(), s.size());
  }
  void add(const Eigen::Isometry3d& X) {
    for (int i = 0; i < 16; ++i) add(X.matrix().data()[i]);
  }
  void add(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) add(v[i]);
  }
  std::string hex() const {
    char out[33];
    std::snprintf(out, sizeof out, "%016llx%016llx", static_cast<unsigned long long>(a),
                  static_cast<unsigned long long>(b));
    return out;
  }
};

std::string fileText(const std::string& path) {
  if (path.empty()) return {};
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A scene primitive for the key: kind, pose, size; `own` the index of the tray's own object
// (-1: other geometry), so that renumbering other trays' objects changes nothing.
struct Primitive {
  int kind;  // 0 box, 1 cylinder
  Eigen::Isometry3d X;
  Eigen::Vector3d size;
  int own_tray = -1, own_object = -1;
};

std::vector<Primitive> scenePrimitives(const scene::Scenario& s) {
  std::vector<Primitive> out;
  for (int t = 0; t < static_cast<int>(s.trays.size()); ++t) {
    const scene::Tray& tray = s.trays[t];
    for (const scene::BoxShape& b : tray.partsInTrayFrame())
      out.push_back({0, tray.X_MapTray * b.X_MapBox, b.size});
    for (int o = 0; o < static_cast<int>(tray.objects.size()); ++o)
      if (tray.objects[o].solid)
        out.push_back({0, tray.X_MapTray * tray.objects[o].X_TrayObject, tray.objects[o].size, t, o});
  }
  for (const scene::Table& t : s.tables)
    for (const scene::BoxShape& b : t.parts()) out.push_back({0, b.X_MapBox, b.size});
  for (const scene::Shelf& sh : s.shelves)
    for (const scene::BoxShape& b : sh.parts()) out.push_back({0, b.X_MapBox, b.size});
  for (const scene::BoxShape& b : s.boxes) out.push_back({0, b.X_MapBox, b.size});
  for (const scene::CylinderShape& c : s.cylinders)
    out.push_back({1, c.X_MapCylinder, Eigen::Vector3d(c.radius, c.radius, c.length)});
  return out;
}

// Half extents of a primitive's Map-axis-aligned bounding box in x and y.
Eigen::Vector2d halfExtentXY(const Primitive& p) {
  const Eigen::Matrix3d R = p.X.linear();
  Eigen::Vector3d h;
  if (p.kind == 0) {
    h = R.cwiseAbs() * (0.5 * p.size);
  } else {
    const Eigen::Vector3d a = R.col(2);
    const double r = p.size.x(), half = 0.5 * p.size.z();
    for (int i = 0; i < 3; ++i) h[i] = std::abs(a[i]) * half + r * std::sqrt(std::max(0.0, 1 - a[i] * a[i]));
  }
  return h.head<2>();
}

double resolvedReach(const ScenarioRegionContext& c, const region::RegionOptions& o) {
  return o.reach_radius > 0 ? o.reach_radius : c.reachRadius();
}

// Lattice coordinates of a cell centre.
std::pair<std::int32_t, std::int32_t> lattice(const grid::BaseGrid& g, int cell) {
  const Eigen::Vector2d p = g.cellCentre(cell);
  return {static_cast<std::int32_t>(std::lround(p.x() / g.step)),
          static_cast<std::int32_t>(std::lround(p.y() / g.step))};
}

void writeMask(std::ostream& out, const grid::BaseGrid& g, const grid::RegionMask& m) {
  const std::uint32_t n = static_cast<std::uint32_t>(m.count());
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  for (int c = 0; c < m.size(); ++c)
    if (m.test(c)) {
      const auto [x, y] = lattice(g, c);
      out.write(reinterpret_cast<const char*>(&x), sizeof x);
      out.write(reinterpret_cast<const char*>(&y), sizeof y);
    }
}

bool readMask(std::istream& in, const grid::BaseGrid& g, grid::RegionMask& m) {
  std::uint32_t n = 0;
  if (!in.read(reinterpret_cast<char*>(&n), sizeof n)) return false;
  m = grid::RegionMask(g.size());
  const long ox = std::lround(g.origin_x / g.step), oy = std::lround(g.origin_y / g.step);
  for (std::uint32_t i = 0; i < n; ++i) {
    std::int32_t x, y;
    if (!in.read(reinterpret_cast<char*>(&x), sizeof x) ||
        !in.read(reinterpret_cast<char*>(&y), sizeof y))
      return false;
    const long ix = x - ox, iy = y - oy;
    if (ix < 0 || iy < 0 || ix >= g.nx || iy >= g.ny) return false;  // not this grid's cell
    m.set(g.index(static_cast<int>(ix), static_cast<int>(iy)));
  }
  return true;
}

constexpr char kMagic[8] = {'B', 'P', 'R', 'E', 'G', '1', '\n', '\0'};

}  // namespace

std::string defaultCacheDir() {
  if (const std::string d = envOr("BASEPLAN_CACHE_DIR"); !d.empty()) return d;
  if (const std::string x = envOr("XDG_CACHE_HOME"); !x.empty())
    return (fs::path(x) / "baseplan").string();
  if (const std::string home = envOr("HOME"); !home.empty())
    return (fs::path(home) / ".cache" / "baseplan").string();
  return (fs::temp_directory_path() / "baseplan").string();
}

std::string trayRegionKey(const ScenarioRegionContext& context, region::RegionOptions options,
                          int tray) {
  const scene::Scenario& s = context.scenario();
  const region::RegionProblem& p = context.problem();
  if (tray < 0 || tray >= static_cast<int>(p.trays.size()))
    throw InputError::field("trayRegionKey", "tray", "an index into the scenario's trays",
                            std::to_string(tray));
  Hasher h;
  h.add(std::string("baseplan region cache 1"));
  // Robot.
  h.add(context.resources().model->hash());
  h.add(fileText(s.robot.allowed_collisions));
  h.add(context.checker().options().padding);
  h.add(context.checker().options().closed_finger_gap);
  h.add(context.checker().options().check_self_collision ? 1 : 0);
  h.add(p.base_height);
  // IK.
  const RegionIkOptions& ik = context.ikOptions();
  h.add(std::string(toString(ik.method)));
  h.add(ik.kdl_attempts);
  h.add(ik.free_joint_step);
  if (ik.method != RegionIk::kAnalytic) {
    const reach::ReachabilityDb& db = *context.resources().db;
    h.add(db.model().hash());
    h.add(static_cast<std::uint64_t>(db.jointGrid().size()));
    h.add(db.poseCount());
    h.add(db.voxelCount());
    h.add(db.voxelGrid().xyz_resolution);
    h.add(db.voxelGrid().rpy_resolution);
  }
  // Region options.
  const double reach = resolvedReach(context, options);
  h.add(options.grid_step);
  h.add(reach);
  h.add(options.grow ? 1 : 0);
  // The tray.
  const region::TrayTask& t = p.trays[tray];
  h.add(t.id);
  h.add(t.X_MapTray);
  h.add(t.footprint.x());
  h.add(t.footprint.y());
  h.add(t.base_yaw);
  for (int o : t.target_objects) h.add(o);
  h.add(-1);
  std::vector<Eigen::Vector2d> grasp_points;
  for (const region::ObjectTask& o : t.objects) {
    h.add(o.id);
    h.add(o.X_TrayObject);
    h.add(static_cast<std::uint64_t>(o.grasps.grasps.size()));
    for (const grasp::Grasp& g : o.grasps.grasps) {
      h.add(g.X_ObjectGrasp);
      h.add(g.opening_width);
      grasp_points.push_back((t.X_MapTray * o.X_TrayObject * g.X_ObjectGrasp).translation().head<2>());
    }
  }
  if (grasp_points.empty()) grasp_points.push_back(t.X_MapTray.translation().head<2>());
  // Scene geometry within reach.
  const double influence = 2 * reach + kRobotMargin;
  for (const Primitive& q : scenePrimitives(s)) {
    const Eigen::Vector2d c = q.X.translation().head<2>(), e = halfExtentXY(q);
    bool near = false;
    for (const Eigen::Vector2d& g : grasp_points) {
      const Eigen::Vector2d d = ((g - c).cwiseAbs() - e).cwiseMax(0.0);
      if (d.norm() <= influence) {
        near = true;
        break;
      }
    }
    if (!near) continue;
    h.add(q.kind);
    h.add(q.X);
    h.add(q.size);
    h.add(q.own_tray == tray ? q.own_object : -1);
  }
  h.add(fileText(s.octomap));
  return h.hex();
}

region::RegionSet computeRegionsCached(const ScenarioRegionContext& context,
                                       region::RegionOptions options,
                                       const RegionCacheOptions& cache,
                                       RegionCacheReport* report) {
  const auto t0 = std::chrono::steady_clock::now();
  if (options.reach_radius <= 0) options.reach_radius = context.reachRadius();
  RegionCacheReport local;
  RegionCacheReport& rep = report != nullptr ? *report : local;
  rep = {};
  std::vector<int> trays = options.trays;
  if (trays.empty())
    for (int t = 0; t < static_cast<int>(context.problem().trays.size()); ++t) trays.push_back(t);
  if (!cache.enabled || options.keep_witnesses) {
    region::RegionSet r = context.compute(options);
    rep.trays_computed = static_cast<int>(trays.size());
    rep.seconds = r.seconds;
    return r;
  }
  rep.dir = cache.dir.empty() ? defaultCacheDir() : cache.dir;
  const fs::path folder = fs::path(rep.dir) / "regions";
  const grid::BaseGrid grid = region::makeBaseGrid(context.problem().trays, options);

  region::RegionSet out;
  out.grid = grid;
  std::vector<int> missing;
  std::vector<std::string> keys;
  std::map<int, std::pair<region::TrayRegion, std::vector<region::ObjectRegion>>> loaded;
  for (int t : trays) {
    const std::string key = trayRegionKey(context, options, t);
    keys.push_back(key);
    std::ifstream in(folder / (key + ".bpreg"), std::ios::binary);
    bool ok = false;
    if (in) {
      char magic[8];
      const region::TrayTask& task = context.problem().trays[t];
      region::TrayRegion tr;
      tr.tray = t;
      tr.tray_id = task.id;
      tr.yaw = task.base_yaw;
      tr.target_objects = task.target_objects;
      std::vector<region::ObjectRegion> objects;
      std::uint32_t n = 0;
      ok = in.read(magic, 8) && std::memcmp(magic, kMagic, 8) == 0 &&
           readMask(in, grid, tr.domain) && readMask(in, grid, tr.mask) &&
           in.read(reinterpret_cast<char*>(&n), sizeof n) && n == task.objects.size();
      for (std::uint32_t o = 0; ok && o < n; ++o) {
        region::ObjectRegion orr;
        orr.tray = t;
        orr.object = static_cast<int>(o);
        orr.global_object = task.objects[o].global_index;
        orr.grasp_count = static_cast<int>(task.objects[o].grasps.grasps.size());
        orr.tray_id = task.id;
        orr.object_id = task.objects[o].id;
        ok = readMask(in, grid, orr.mask);
        objects.push_back(std::move(orr));
      }
      if (ok) loaded[t] = {std::move(tr), std::move(objects)};
    }
    if (!ok) missing.push_back(t);
  }
  region::RegionSet computed;
  if (!missing.empty()) {
    region::RegionOptions o = options;
    o.trays = missing;
    computed = context.compute(o);
    out.counts = computed.counts;
    out.threads = computed.threads;
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
      throw InputError(folder.string() + ": cannot create the region cache folder: " +
                       ec.message());
    for (size_t i = 0; i < computed.trays.size(); ++i) {
      const region::TrayRegion& tr = computed.trays[i];
      const auto k = std::find(trays.begin(), trays.end(), tr.tray) - trays.begin();
      writeFileAtomic((folder / (keys[k] + ".bpreg")).string(), [&](std::ostream& f) {
        f.write(kMagic, 8);
        writeMask(f, computed.grid, tr.domain);
        writeMask(f, computed.grid, tr.mask);
        std::vector<const region::ObjectRegion*> objects;
        for (const region::ObjectRegion& orr : computed.objects)
          if (orr.tray == tr.tray) objects.push_back(&orr);
        std::sort(objects.begin(), objects.end(),
                  [](auto* a, auto* b) { return a->object < b->object; });
        const std::uint32_t n = static_cast<std::uint32_t>(objects.size());
        f.write(reinterpret_cast<const char*>(&n), sizeof n);
        for (const region::ObjectRegion* orr : objects) writeMask(f, computed.grid, orr->mask);
      });
    }
  }
  // Assemble in the requested order, re-gridding the computed trays onto the full grid.
  const auto regrid = [&](const grid::RegionMask& m) {
    grid::RegionMask r(grid.size());
    const long ox = std::lround(grid.origin_x / grid.step), oy = std::lround(grid.origin_y / grid.step);
    for (int c = 0; c < m.size(); ++c)
      if (m.test(c)) {
        const auto [x, y] = lattice(computed.grid, c);
        r.set(grid.index(static_cast<int>(x - ox), static_cast<int>(y - oy)));
      }
    return r;
  };
  for (int t : trays) {
    if (const auto it = loaded.find(t); it != loaded.end()) {
      out.trays.push_back(it->second.first);
      for (region::ObjectRegion& o : it->second.second) out.objects.push_back(std::move(o));
      ++rep.trays_from_cache;
      continue;
    }
    for (const region::TrayRegion& tr : computed.trays)
      if (tr.tray == t) {
        region::TrayRegion copy = tr;
        copy.domain = regrid(tr.domain);
        copy.mask = regrid(tr.mask);
        out.trays.push_back(std::move(copy));
      }
    for (const region::ObjectRegion& o : computed.objects)
      if (o.tray == t) {
        region::ObjectRegion copy = o;
        copy.mask = regrid(o.mask);
        out.objects.push_back(std::move(copy));
      }
    ++rep.trays_computed;
  }
  region::updateTrayRegions(out);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rep.seconds = out.seconds;
  return out;
}

}  // namespace baseplan::pipeline
