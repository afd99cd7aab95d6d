#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "../common/yaml_reader.h"
#include "../scene/planning_task_yaml.h"
#include "baseplan/common/error.h"
#include "baseplan/common/input_file.h"
#include "baseplan/io/session.h"
#include "baseplan/robot/robot_model.h"
#include "baseplan/scene/collision_scene.h"
#include "baseplan/scene/scenario_loader.h"

namespace baseplan::io {
namespace {

namespace fs = std::filesystem;
using detail::showYaml;
using detail::YamlReader;

constexpr std::size_t kMaxRecordings = 1000;  // trays of one session
constexpr std::size_t kMaxFrames = 1000;      // images of one tray
constexpr double kMaxDepthScale = 1.0;        // [m per unit]

CameraFrame readFrame(const YamlReader& r, const YAML::Node& n, const std::string& f, bool depth,
                      const std::string& confine) {
  if (depth)
    r.checkKeys(n, f, {"image", "intrinsics", "camera_pose", "scale"});
  else
    r.checkKeys(n, f, {"image", "intrinsics", "camera_pose"});
  CameraFrame c;
  c.image = r.file(r.required(n, "image", f), f + ".image", confine);
  c.intrinsics = r.file(r.required(n, "intrinsics", f), f + ".intrinsics", confine);
  c.X_MapCamera = r.pose(r.required(n, "camera_pose", f), f + ".camera_pose");
  if (depth && n["scale"]) c.depth_scale = r.positive(n["scale"], f + ".scale", kMaxDepthScale);
  return c;
}

std::vector<CameraFrame> readFrames(const YamlReader& r, const YAML::Node& rec,
                                    const std::string& key, const std::string& f, bool depth,
                                    const std::string& confine) {
  const std::string g = f + "." + key;
  const YAML::Node n = r.required(rec, key, f);
  r.sequence(n, g);
  if (n.size() == 0) r.fail(g, "at least one frame", "an empty list");
  if (n.size() > kMaxFrames)
    r.fail(g, "at most " + std::to_string(kMaxFrames) + " frames", std::to_string(n.size()));
  std::vector<CameraFrame> out;
  for (size_t i = 0; i < n.size(); ++i)
    out.push_back(readFrame(r, n[i], g + "[" + std::to_string(i) + "]", depth, confine));
  return out;
}

Session read(const YAML::Node& root, const YamlReader& r, const std::string& folder) {
  if (!root.IsMap()) r.fail("(top level)", "a mapping", showYaml(root));
  r.checkKeys(root, "",
              {"name", "allow_absolute_paths", "scenario", "database", "task", "graspability",
               "recordings"});
  Session s;
  s.folder = folder;
  s.source = r.source();
  s.name = root["name"] ? r.string(root["name"], "name") : fs::path(folder).filename().string();
  const bool anywhere =
      root["allow_absolute_paths"] && r.boolean(root["allow_absolute_paths"], "allow_absolute_paths");
  const std::string confine = anywhere ? std::string() : folder;

  const std::string scenario_file =
      r.file(r.required(root, "scenario", ""), "scenario", confine);
  s.scenario = scene::loadScenario(scenario_file);

  double sigma_override = -1.0;
  if (const YAML::Node t = root["task"]) {
    std::set<std::string> keys{"scheme", "update_stops", "objects_per_round", "sigma"};
    keys.insert(detail::planningTaskKeys().begin(), detail::planningTaskKeys().end());
    r.checkKeys(t, "task", keys);
    scene::PlanningTask planning;
    detail::readPlanningTask(r, t, "task", planning);
    s.scenario.task.overrideWith(planning);
    if (t["scheme"])
      s.task.scheme = r.choice(t["scheme"], "task.scheme", {"all", "updateR", "updateT"});
    if (t["update_stops"])
      s.task.update_stops = r.choice(t["update_stops"], "task.update_stops", {"fewest", "static"});
    if (t["objects_per_round"]) {
      s.task.objects_per_round = r.integer(t["objects_per_round"], "task.objects_per_round");
      if (s.task.objects_per_round != 1)
        r.fail("task.objects_per_round",
               "1 (the update schemes pick one object per tray per round)",
               showYaml(t["objects_per_round"]));
    }
    if (t["sigma"]) sigma_override = r.nonNegative(t["sigma"], "task.sigma");
  }
  if (sigma_override >= 0) s.scenario.sigma = sigma_override;

  std::string db_path;
  if (const YAML::Node d = root["database"]) {
    r.checkKeys(d, "database", {"path", "joint_step", "xyz_resolution", "rpy_resolution"});
    if (d["path"]) {
      fs::path p(r.string(d["path"], "database.path"));
      if (p.is_relative()) p = fs::path(folder) / p;
      db_path = p.lexically_normal().string();
      s.database.path_stated = true;
    }
    // The bounds of reach::DbBuildOptions (a finer database cannot be built, a coarser one holds
    // no information).
    auto& db = s.database;
    if (d["joint_step"]) {
      db.joint_step = r.numberIn(d["joint_step"], "database.joint_step", 0.01, M_PI, " rad");
      db.joint_step_stated = true;
    }
    if (d["xyz_resolution"]) {
      db.xyz_resolution =
          r.numberIn(d["xyz_resolution"], "database.xyz_resolution", 0.005, 1.0, " m");
      db.xyz_resolution_stated = true;
    }
    if (d["rpy_resolution"]) {
      db.rpy_resolution =
          r.numberIn(d["rpy_resolution"], "database.rpy_resolution", 0.01, M_PI, " rad");
      db.rpy_resolution_stated = true;
    }
  }

  if (const YAML::Node g = root["graspability"]) {
    r.checkKeys(g, "graspability", {"levels", "level_step", "pile_above_rim"});
    if (g["levels"])
      s.graspability.levels = r.integerIn(g["levels"], "graspability.levels", 1, 100);
    if (g["level_step"])
      s.graspability.level_step =
          r.numberIn(g["level_step"], "graspability.level_step", 1e-4, 0.2, " m");
    if (g["pile_above_rim"])
      s.graspability.pile_above_rim =
          r.numberIn(g["pile_above_rim"], "graspability.pile_above_rim", 0.0, 1.0, " m");
  }

  const YAML::Node recs = r.required(root, "recordings", "");
  r.sequence(recs, "recordings");
  if (recs.size() == 0) r.fail("recordings", "at least one tray recording", "an empty list");
  if (recs.size() > kMaxRecordings)
    r.fail("recordings", "at most " + std::to_string(kMaxRecordings) + " tray recordings",
           std::to_string(recs.size()));
  std::set<std::string> seen;
  for (size_t i = 0; i < recs.size(); ++i) {
    const std::string f = "recordings[" + std::to_string(i) + "]";
    const YAML::Node n = recs[i];
    r.checkKeys(n, f, {"tray", "placement", "tag_images", "pose", "depth_frames"});
    TrayRecording t;
    t.tray_id = r.string(r.required(n, "tray", f), f + ".tray");
    if (s.scenario.trayIndex(t.tray_id) < 0) {
      std::string ids;
      for (const auto& tray : s.scenario.trays) ids += (ids.empty() ? "" : ", ") + tray.id;
      r.fail(f + ".tray", "a tray id of the scenario {" + ids + "}", "\"" + t.tray_id + "\"");
    }
    if (!seen.insert(t.tray_id).second)
      r.fail(f + ".tray", "one recording per tray", "a second recording of \"" + t.tray_id + "\"");
    const std::string placement =
        r.choice(r.required(n, "placement", f), f + ".placement", {"regular", "random"});
    t.placement = placement == "regular" ? Placement::kRegular : Placement::kRandom;
    // The tray is localised from its tag images, or its pose is stated: one of the two.
    if (n["pose"] && n["tag_images"])
      r.fail(f, "either tag_images or pose (the tray's pose is stated only where no tag is seen)",
             "both");
    if (n["pose"]) {
      t.X_MapTray = r.pose(n["pose"], f + ".pose");
      t.pose_stated = true;
    } else if (!n["tag_images"]) {
      r.fail(f + ".tag_images",
             "tag images to localise the tray, or the tray's pose: [x, y, z, roll, pitch, yaw]",
             "neither");
    } else {
      t.tag_images = readFrames(r, n, "tag_images", f, false, confine);
    }
    t.depth_frames = readFrames(r, n, "depth_frames", f, true, confine);
    s.recordings.push_back(std::move(t));
  }

  if (db_path.empty()) {
    const auto model = scene::loadScenarioRobot(s.scenario);
    db_path = defaultDatabasePath(s.database, model->name(), model->hash());
  }
  s.database.path = db_path;
  return s;
}

std::uint64_t fnv1a(std::uint64_t h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
  return h;
}

std::string envOr(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : std::string();
}

}  // namespace

const char* toString(Placement placement) {
  return placement == Placement::kRegular ? "regular" : "random";
}

const TrayRecording* Session::recording(const std::string& tray_id) const {
  for (const TrayRecording& r : recordings)
    if (r.tray_id == tray_id) return &r;
  return nullptr;
}

Session loadSession(const std::string& path) {
  std::error_code ec;
  fs::path file(path);
  if (fs::is_directory(file, ec)) file /= "session.yaml";
  file = fs::absolute(file, ec).lexically_normal();
  const std::string text = readRegularFile(file.string(), "session YAML file", kMaxTextFileBytes);
  return loadSessionFromString(text, file.parent_path().string(), file.string());
}

Session loadSessionFromString(const std::string& yaml, const std::string& folder,
                              const std::string& source) {
  const std::string dir = fs::absolute(fs::path(folder)).lexically_normal().string();
  const YamlReader r(source, dir);
  const YAML::Node root = detail::parseStrictYaml(yaml, source);
  try {
    return read(root, r, dir);
  } catch (const YAML::Exception& e) {  // a conversion the reader did not guard: still bad input
    throw InputError(source + ": malformed YAML: " + e.what());
  }
}

std::vector<std::string> sessionInputs(const Session& session) {
  std::vector<std::string> in = {session.folder, session.source};
  const scene::Scenario& sc = session.scenario;
  for (const std::string& p :
       {sc.source, sc.robot.urdf, sc.robot.description, sc.robot.allowed_collisions, sc.robot.srdf, sc.octomap})
    if (!p.empty()) in.push_back(p);
  for (const TrayRecording& t : session.recordings)
    for (const auto* frames : {&t.tag_images, &t.depth_frames})
      for (const CameraFrame& c : *frames) {
        in.push_back(c.image);
        in.push_back(c.intrinsics);
      }
  if (!session.database.path.empty()) in.push_back(session.database.path);
  return in;
}

std::string defaultDatabasePath(const DatabaseSettings& settings, const std::string& robot_name,
                                std::uint64_t robot_hash) {
  std::uint64_t h = 14695981039346656037ULL;
  h = fnv1a(h, &robot_hash, sizeof robot_hash);
  for (double v : {settings.joint_step, settings.xyz_resolution, settings.rpy_resolution})
    h = fnv1a(h, &v, sizeof v);
  fs::path dir;
  if (const std::string d = envOr("BASEPLAN_CACHE_DIR"); !d.empty())
    dir = d;
  else if (const std::string x = envOr("XDG_CACHE_HOME"); !x.empty())
    dir = fs::path(x) / "baseplan";
  else if (const std::string home = envOr("HOME"); !home.empty())
    dir = fs::path(home) / ".cache" / "baseplan";
  else
    dir = fs::temp_directory_path() / "baseplan";
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  std::string stem;
  for (const unsigned char c : robot_name.substr(0, 40))
    stem += (c < 128 && std::isalnum(c)) || c == '-' || c == '_'
                ? static_cast<char>(std::tolower(c))
                : '_';
  if (stem.empty()) stem = "robot";
  return (dir / (stem + "_" + std::string(hex) + ".bpdb")).string();
}

}  // namespace baseplan::io
