#include "baseplan/pipeline/region_cache.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/scene/collision_primitives.h"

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

// A primitive's descriptor for tray `tray`: kind, pose, size, and its object index when it is one
// of the tray's own objects (a grasp's target is left out of the checks), -1 otherwise — so that
// renumbering other trays' objects changes nothing.
using Descriptor = std::pair<std::uint64_t, std::uint64_t>;
Descriptor descriptorOf(const scene::CollisionPrimitive& p, int tray) {
  Hasher h;
  h.add(p.kind == scene::CollisionPrimitive::Kind::kBox ? 0 : 1);
  h.add(p.X_MapPrimitive);
  h.add(p.size);
  h.add(p.tray == tray ? p.object : -1);
  return {h.a, h.b};
}

// What an entry's masks depended on (region_cache.h): the examined volume, the descriptors (and
// ids, for the log) of the primitives meeting it and of those hit.
struct Dependencies {
  validity::QueryRecord volume;
  std::vector<std::pair<Descriptor, std::string>> met, hit;  // sorted by descriptor
};

Dependencies dependenciesOf(const validity::QueryRecord& record,
                            const std::vector<scene::CollisionPrimitive>& prims, int tray) {
  Dependencies d;
  d.volume = record;
  std::vector<char> is_hit(prims.size(), 0);
  for (int k : record.hits())
    if (k >= 0 && k < static_cast<int>(prims.size())) is_hit[k] = 1;  // else: the OctoMap (keyed)
  for (size_t k = 0; k < prims.size(); ++k) {
    Eigen::Vector3d lo, hi;
    prims[k].bounds(lo, hi);
    const Descriptor desc = descriptorOf(prims[k], tray);
    if (record.meets(lo, hi)) d.met.push_back({desc, prims[k].id});
    if (is_hit[k]) d.hit.push_back({desc, prims[k].id});
  }
  std::sort(d.met.begin(), d.met.end());
  std::sort(d.hit.begin(), d.hit.end());
  return d;
}

// Empty when `stored` still holds for the scene's primitives; otherwise the ids of the primitives
// that changed (left or entered the examined volume, or hit and no longer there).
std::vector<std::string> changedDependencies(const Dependencies& stored,
                                             const std::vector<scene::CollisionPrimitive>& prims,
                                             int tray) {
  std::vector<std::pair<Descriptor, std::string>> met_now;
  std::vector<Descriptor> all;
  for (const scene::CollisionPrimitive& p : prims) {
    Eigen::Vector3d lo, hi;
    p.bounds(lo, hi);
    const Descriptor desc = descriptorOf(p, tray);
    all.push_back(desc);
    if (stored.volume.meets(lo, hi)) met_now.push_back({desc, p.id});
  }
  std::sort(met_now.begin(), met_now.end());
  std::sort(all.begin(), all.end());
  std::vector<std::string> changed;
  std::vector<std::pair<Descriptor, std::string>> diff;
  std::set_symmetric_difference(stored.met.begin(), stored.met.end(), met_now.begin(),
                                met_now.end(), std::back_inserter(diff),
                                [](const auto& x, const auto& y) { return x.first < y.first; });
  for (const auto& [desc, id] : diff) changed.push_back(id);
  for (const auto& [desc, id] : stored.hit)
    if (!std::binary_search(all.begin(), all.end(), desc)) changed.push_back(id);
  std::sort(changed.begin(), changed.end());
  changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
  return changed;
}

template <typename T>
void put(std::ostream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <typename T>
bool get(std::istream& in, T& v) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(&v), sizeof v));
}

void writeDependencies(std::ostream& out, const Dependencies& d) {
  put(out, d.volume.bin());
  const std::vector<validity::QueryRecord::Column> columns = d.volume.columns();
  put(out, static_cast<std::uint32_t>(columns.size()));
  for (const auto& c : columns) {
    put(out, static_cast<std::int32_t>(c.ix));
    put(out, static_cast<std::int32_t>(c.iy));
    put(out, c.zlo);
    put(out, c.zhi);
  }
  for (const auto* list : {&d.met, &d.hit}) {
    put(out, static_cast<std::uint32_t>(list->size()));
    for (const auto& [desc, id] : *list) {
      put(out, desc.first);
      put(out, desc.second);
      put(out, static_cast<std::uint32_t>(id.size()));
      out.write(id.data(), static_cast<std::streamsize>(id.size()));
    }
  }
}

bool readDependencies(std::istream& in, Dependencies& d) {
  double bin = 0;
  std::uint32_t n = 0;
  if (!get(in, bin) || !(bin > 0) || !get(in, n) || n > (1u << 26)) return false;
  std::vector<validity::QueryRecord::Column> columns(n);
  for (auto& c : columns) {
    std::int32_t ix, iy;
    if (!get(in, ix) || !get(in, iy) || !get(in, c.zlo) || !get(in, c.zhi)) return false;
    c.ix = ix;
    c.iy = iy;
  }
  d.volume = validity::QueryRecord::fromColumns(bin, columns, {});
  for (auto* list : {&d.met, &d.hit}) {
    if (!get(in, n) || n > (1u << 24)) return false;
    list->resize(n);
    for (auto& [desc, id] : *list) {
      std::uint32_t len = 0;
      if (!get(in, desc.first) || !get(in, desc.second) || !get(in, len) || len > 4096)
        return false;
      id.resize(len);
      if (!in.read(id.data(), len)) return false;
    }
    if (!std::is_sorted(list->begin(), list->end())) return false;
  }
  return true;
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

constexpr char kMagic[8] = {'B', 'P', 'R', 'E', 'G', '2', '\n', '\0'};

}  // namespace

std::vector<std::string> regionCacheLog(const RegionCacheReport& report) {
  std::vector<std::string> lines{std::to_string(report.trays_from_cache) +
                                 " trays from the region cache" +
                                 (report.dir.empty() ? std::string(" (not used)")
                                                     : " (" + report.dir + ")") +
                                 ", " + std::to_string(report.trays_computed) + " computed"};
  for (const std::string& why : report.recomputed) lines.push_back("  computed " + why);
  return lines;
}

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
  // The region test's version: raised when the same inputs may give other regions. 6: the links
  // rigid with the tip found by their nearest arm joint (robot::RobotModel::armJointAbove); a URDF
  // whose first arm joint was its (armDof - 1)-th joint had its arm links skipped before.
  h.add(std::string("baseplan region cache 6"));
  // Robot.
  h.add(context.resources().model->hash());
  h.add(fileText(s.robot.allowed_collisions));
  if (!s.robot.srdf.empty()) h.add("srdf " + fileText(s.robot.srdf));
  for (const std::string& link : context.resources().model->options().ignored_collision_links)
    h.add("ignored collision link " + link);
  h.add(context.checker().options().padding);
  h.add(context.checker().options().closed_finger_gap);
  // The gripper: which joints the opening moves, and the tool frame's axes (the IK's targets). Its
  // opening range acts through the grasps, hashed with the tray below.
  if (const auto& fingers = context.checker().options().finger_joints) {
    h.add(static_cast<std::uint64_t>(fingers->size()));
    for (const std::string& j : *fingers) h.add("finger joint " + j);
  } else {
    h.add(std::string("finger joints: the tip's prismatic joints"));
  }
  h.add(p.X_GraspTip);
  h.add(context.checker().options().check_self_collision ? 1 : 0);
  h.add(p.base_height);
  // IK.
  const RegionIkOptions& ik = context.ikOptions();
  h.add(std::string(toString(ik.method)));
  h.add(ik.kdl_attempts);
  h.add(ik.free_joint_step);
  h.add(ik.border_free_joint_step);
  h.add(std::string(region::toString(ik.border_scope)));
  h.add(ik.reach_position_tolerance);
  h.add(ik.reach_orientation_tolerance);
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
  for (const region::ObjectTask& o : t.objects) {
    h.add(o.id);
    h.add(o.X_TrayObject);
    h.add(static_cast<std::uint64_t>(o.grasps.grasps.size()));
    for (const grasp::Grasp& g : o.grasps.grasps) {
      h.add(g.X_ObjectGrasp);
      h.add(g.opening_width);
    }
  }
  // Whether the tray's objects are solid (they are primitives of the scene and the targets of
  // its grasps; the geometry around the tray is checked per entry, see region_cache.h).
  for (const scene::TrayObject& o : s.trays[tray].objects) h.add(o.solid ? 1 : 0);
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
  if (!cache.enabled || options.keep_witnesses || !context.problem().checker->canRecord()) {
    region::RegionSet r = context.compute(options);
    rep.trays_computed = static_cast<int>(trays.size());
    rep.seconds = r.seconds;
    return r;
  }
  rep.dir = cache.dir.empty() ? defaultCacheDir() : cache.dir;
  const fs::path folder = fs::path(rep.dir) / "regions";
  // Every run clears what killed runs left (a run that finds every tray cached writes nothing, so
  // the writer's own clean-up would never reach them).
  removeStaleStaging(folder);
  const grid::BaseGrid grid = region::makeBaseGrid(context.problem().trays, options);
  const std::vector<scene::CollisionPrimitive> prims =
      scene::collisionPrimitives(context.scenario());

  region::RegionSet out;
  out.grid = grid;
  std::vector<int> missing;
  std::vector<std::string> keys, why;
  std::map<int, std::pair<region::TrayRegion, std::vector<region::ObjectRegion>>> loaded;
  for (int t : trays) {
    const std::string key = trayRegionKey(context, options, t);
    keys.push_back(key);
    const region::TrayTask& task = context.problem().trays[t];
    const fs::path entry = folder / (key + ".bpreg");
    std::error_code status_error;
    const fs::file_type type = fs::status(entry, status_error).type();
    if (type != fs::file_type::regular) {  // nor is a FIFO opened (it would block)
      missing.push_back(t);
      why.push_back(task.id + (type == fs::file_type::not_found || status_error
                                   ? ": no entry"
                                   : ": unreadable entry (not a regular file)"));
      continue;
    }
    std::ifstream in(entry, std::ios::binary);
    if (!in) {
      missing.push_back(t);
      why.push_back(task.id + ": unreadable entry");
      continue;
    }
    char magic[8];
    region::TrayRegion tr;
    tr.tray = t;
    tr.tray_id = task.id;
    tr.yaw = task.base_yaw;
    tr.target_objects = task.target_objects;
    std::vector<region::ObjectRegion> objects;
    std::uint32_t n = 0;
    Dependencies deps;
    bool ok = in.read(magic, 8) && std::memcmp(magic, kMagic, 8) == 0 &&
              readDependencies(in, deps) && readMask(in, grid, tr.domain) &&
              readMask(in, grid, tr.mask) && get(in, n) && n == task.objects.size();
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
    if (!ok) {
      missing.push_back(t);
      why.push_back(task.id + ": unreadable entry");
      continue;
    }
    const std::vector<std::string> changed = changedDependencies(deps, prims, t);
    if (!changed.empty()) {
      std::string list;
      for (const std::string& id : changed) list += (list.empty() ? "" : ", ") + id;
      missing.push_back(t);
      why.push_back(task.id + ": the scene changed within what its regions depended on (" + list +
                    ")");
      continue;
    }
    loaded[t] = {std::move(tr), std::move(objects)};
  }
  region::RegionSet computed;
  if (!missing.empty()) {
    region::RegionOptions o = options;
    o.trays = missing;
    o.record_queries = true;
    computed = context.compute(o);
    out.counts = computed.counts;
    out.threads = computed.threads;
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
      rep.store_failures.push_back(folder.string() + ": cannot create the region cache folder (" +
                                   ec.message() + "): " + std::to_string(computed.trays.size()) +
                                   " computed tray(s) not stored");
    for (size_t i = 0; i < computed.trays.size() && !ec; ++i) {
      const region::TrayRegion& tr = computed.trays[i];
      const auto k = std::find(trays.begin(), trays.end(), tr.tray) - trays.begin();
      const Dependencies deps = dependenciesOf(
          i < computed.records.size() ? computed.records[i] : validity::QueryRecord(), prims,
          tr.tray);
      const std::string entry = (folder / (keys[k] + ".bpreg")).string();
      try {
        writeFileAtomic(entry, [&](std::ostream& f) {
          f.write(kMagic, 8);
          writeDependencies(f, deps);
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
      } catch (const std::exception& e) {  // the regions stand; only this entry is not stored
        rep.store_failures.push_back("tray " + tr.tray_id + " not stored: " + e.what());
      }
    }
    computed.records.clear();
  }
  rep.recomputed = why;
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
