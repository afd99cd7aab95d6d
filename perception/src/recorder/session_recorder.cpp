#include "baseplan/perception/session_recorder.h"

#include <yaml-cpp/yaml.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/common/png_encode.h"
#include "baseplan/common/input_file.h"
#include "baseplan/scene/scenario_loader.h"
#include "baseplan/common/pose.h"
#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/depth_renderer.h"
#include "baseplan/perception/tag_renderer.h"

namespace baseplan::perception {
namespace {

namespace fs = std::filesystem;

std::string num(double v) {
  if (std::abs(v) < 5e-13) v = 0.0;  // no "-0" or 1e-17 noise in the files
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string poseText(const Eigen::Isometry3d& X) {
  const Pose6 p = fromIsometry(X);
  return "[" + num(p.x) + ", " + num(p.y) + ", " + num(p.z) + ", " + num(p.roll) + ", " +
         num(p.pitch) + ", " + num(p.yaw) + "]";
}

std::string vecText(const Eigen::Vector3d& v) {
  return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]";
}

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

YAML::Node flowPose(const Eigen::Isometry3d& X) {
  const Pose6 p = fromIsometry(X);
  YAML::Node n;
  for (double v : p.asArray()) n.push_back(num(v));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

/// A 64-bit mix of the seed and two indices (splitmix64 finaliser), for independent streams.
std::uint64_t subSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + a * 0xBF58476D1CE4E5B9ULL +
                    b * 0x94D049BB133111EBULL + 0x2545F4914F6CDD1DULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

TrayGeometry geometryOf(const scene::Tray& t) {
  TrayGeometry g;
  g.outer_size = {t.size.x(), t.size.y(), t.size.z() - t.floor_thickness};
  g.wall_thickness = t.wall_thickness;
  g.bottom_thickness = t.floor_thickness;
  return g;
}

/// The robot's facing direction at the tray (unit, horizontal, Map frame).
Eigen::Vector3d facing(const scene::Tray& t) {
  const double yaw = t.baseYaw();
  return {std::cos(yaw), std::sin(yaw), 0.0};
}

/// X_TrayTag of a tag centred on the outer face of the wall facing the robot.
Eigen::Isometry3d frontWallTag(const scene::Tray& t) {
  const Eigen::Vector3d d_T = t.X_MapTray.linear().transpose() * facing(t);
  // Outward wall normals in the Tray frame; the front wall's normal points against `d`.
  const Eigen::Vector3d normals[4] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                      Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY()};
  int best = 0;
  for (int i = 1; i < 4; ++i)
    if (normals[i].dot(d_T) < normals[best].dot(d_T)) best = i;
  const Eigen::Vector3d z = normals[best];
  const Eigen::Vector3d y = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d x = y.cross(z);
  const double half = best < 2 ? 0.5 * t.size.x() : 0.5 * t.size.y();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  // 0.5 mm proud of the face (printed label); centred on the wall's height.
  X.translation() =
      z * (half + 0.0005) + Eigen::Vector3d(0, 0, 0.5 * t.size.z() - t.floor_thickness);
  return X;
}

void addBox(RenderScene& s, const scene::BoxShape& b, int id) {
  s.boxes.push_back({b.X_MapBox, b.size, id});
}

struct Frame {
  std::string image;  ///< relative to the session folder
  Eigen::Isometry3d X_MapCamera;
};

struct TrayOut {
  std::string id;
  bool random = false;
  Frame tag;
  std::vector<Frame> depth;
  std::vector<std::string> gt_captures;  ///< JSON objects of the piles (random)
};

}  // namespace

std::string SessionRecorderOptions::validate() const {
  if (!(captures >= 1)) return "captures: expected at least 1, got " + std::to_string(captures);
  if (auto e = intrinsics.validate(); !e.empty()) return "intrinsics: " + e;
  if (!(head_camera_height > 0)) return "head_camera_height: expected a positive height";
  if (!(tag_camera_height > 0)) return "tag_camera_height: expected a positive height";
  if (!(tag_camera_distance > 0)) return "tag_camera_distance: expected a positive distance";
  if (!(head_camera_distance > 0)) return "head_camera_distance: expected a positive distance";
  if (!(overhead_height > 0)) return "overhead_height: expected a positive height";
  if (!(depth_noise >= 0)) return "depth_noise: expected a non-negative sigma";
  if (!(default_tag_size > 0)) return "default_tag_size: expected a positive size";
  if (auto e = pile.validate(); !e.empty()) return "pile." + e;
  std::set<std::string> seen;
  for (const std::string& id : random_trays)
    if (!seen.insert(id).second) return "random_trays: tray \"" + id + "\" listed twice";
  return {};
}

SessionRecordResult recordSession(const scene::Scenario& scenario, const std::string& out_dir,
                                  const SessionRecorderOptions& options) {
  const std::string src = "recordSession";
  if (auto e = options.validate(); !e.empty()) throw InputError(src + ": options." + e);
  for (const std::string& id : options.random_trays)
    if (scenario.trayIndex(id) < 0)
      throw InputError::field(src, "random_trays", "tray ids of the scenario", "\"" + id + "\"");
  if (scenario.source.empty())
    throw InputError::field(src, "scenario.source", "the scenario's YAML file", "none");
  if (out_dir.empty()) throw InputError::field(src, "out_dir", "a folder path", "\"\"");

  const fs::path out = fs::absolute(fs::path(out_dir)).lexically_normal();
  const fs::path final_dir = out.filename().empty() ? out.parent_path() : out;
  OutputOptions output;
  output.force = options.overwrite;
  output.inputs = scene::scenarioInputs(scenario);
  output.tool = "record_session";
  StagedFolder staged(final_dir.string(), output);
  const fs::path& tmp = staged.path();

  try {
    const CameraIntrinsics& K = options.intrinsics;
    std::set<std::string> random(options.random_trays.begin(), options.random_trays.end());

    // Tags: the scenario's, or one on the front wall.
    std::vector<scene::Tray> trays = scenario.trays;
    std::vector<bool> tag_added(trays.size(), false);
    for (size_t i = 0; i < trays.size(); ++i) {
      if (trays[i].tag_id >= 0) continue;
      trays[i].tag_id = static_cast<int>(i) + 1;
      trays[i].tag_size = options.default_tag_size;
      trays[i].X_TagTray = frontWallTag(trays[i]).inverse();
      tag_added[i] = true;
    }

    // The static part of the scene: tables, shelves, obstacles, trays, regular trays' objects.
    RenderScene base;
    for (const auto& t : scenario.tables)
      for (const auto& b : t.parts()) addBox(base, b, kTableId);
    for (const auto& s : scenario.shelves)
      for (const auto& b : s.parts()) addBox(base, b, kTableId);
    for (const auto& b : scenario.boxes) addBox(base, b, kTableId);
    for (const auto& c : scenario.cylinders)
      base.cylinders.push_back({c.X_MapCylinder, c.radius, c.length, kTableId});
    int next_id = kFirstPartId;
    for (const auto& t : trays) {
      for (const auto& b : t.partsInTrayFrame())
        base.boxes.push_back({t.X_MapTray * b.X_MapBox, b.size, kTrayId});
      if (random.count(t.id)) continue;
      for (const auto& o : t.objects)
        base.boxes.push_back({t.X_MapTray * o.X_TrayObject, o.size, next_id++});
    }

    // Piles: pile[k] holds every random tray's pile of capture k.
    SessionRecordResult result;
    std::vector<RenderScene> capture_scenes(random.empty() ? 0 : options.captures, base);
    std::map<std::string, std::vector<std::string>> pile_json;
    for (int k = 0; k < static_cast<int>(capture_scenes.size()); ++k) {
      for (size_t i = 0; i < trays.size(); ++i) {
        const auto& t = trays[i];
        if (!random.count(t.id)) continue;
        PileOptions p = options.pile;
        p.seed = subSeed(options.seed, 1000 + i, k);
        p.first_id = next_id;
        RenderScene pile;
        const int n = addRandomPile(pile, t.X_MapTray, geometryOf(t), p);
        next_id += n + 1;
        result.pile_parts += n;
        std::ostringstream j;
        j << "{\"image\": " << quoted(t.id + "/depth_" + std::to_string(k) + ".png")
          << ", \"boxes\": [";
        const Eigen::Isometry3d X_TrayMap = t.X_MapTray.inverse();
        for (size_t b = 0; b < pile.boxes.size(); ++b)
          j << (b ? ", " : "")
            << "{\"X_TrayBox\": " << poseText(X_TrayMap * pile.boxes[b].X_WorldBox)
            << ", \"size\": " << vecText(pile.boxes[b].size) << "}";
        j << "], \"cylinders\": [";
        for (size_t c = 0; c < pile.cylinders.size(); ++c)
          j << (c ? ", " : "")
            << "{\"X_TrayCylinder\": " << poseText(X_TrayMap * pile.cylinders[c].X_WorldCylinder)
            << ", \"radius\": " << num(pile.cylinders[c].radius)
            << ", \"length\": " << num(pile.cylinders[c].length) << "}";
        j << "]}";
        pile_json[t.id].push_back(j.str());
        auto& s = capture_scenes[k];
        s.boxes.insert(s.boxes.end(), pile.boxes.begin(), pile.boxes.end());
        s.cylinders.insert(s.cylinders.end(), pile.cylinders.begin(), pile.cylinders.end());
      }
    }

    std::vector<TrayOut> outs;
    for (size_t i = 0; i < trays.size(); ++i) {
      const auto& t = trays[i];
      TrayOut o;
      o.id = t.id;
      o.random = random.count(t.id) > 0;
      fs::create_directories(tmp / t.id);
      const Eigen::Vector3d centre = t.X_MapTray.translation();
      Eigen::Vector3d eye = centre - options.head_camera_distance * facing(t);
      eye.z() = options.head_camera_height;
      const Eigen::Isometry3d X_MapHead = lookAt(eye, centre);
      Eigen::Vector3d tag_eye = centre - options.tag_camera_distance * facing(t);
      tag_eye.z() = options.tag_camera_height;
      const Eigen::Isometry3d X_MapTagCamera = lookAt(tag_eye, centre);

      // Tag image.
      TagPlacement tag;
      tag.id = t.tag_id;
      tag.size = t.tag_size;
      tag.X_CameraTag = X_MapTagCamera.inverse() * t.X_MapTray * t.X_TagTray.inverse();
      TagRenderOptions tro;
      tro.seed = subSeed(options.seed, 2000 + i, 0);
      const TagRender tr = renderTags({tag}, K, tro);
      o.tag = {t.id + "/tags.png", X_MapTagCamera};
      writeFileAtomic((tmp / o.tag.image).string(), encodeMatPng(tr.image));
      ++result.tag_images;

      DepthRenderOptions dro;
      dro.noise_sigma = options.depth_noise;
      if (!o.random) {
        dro.seed = subSeed(options.seed, 3000 + i, 0);
        const DepthRender d = renderDepth(base, K, X_MapHead, dro);
        o.depth.push_back({t.id + "/depth_0.png", X_MapHead});
        saveDepthPng16((tmp / o.depth.back().image).string(), d.depth, 0.001);
      } else {
        // Overhead, looking straight down; image up = the robot's facing direction.
        const Eigen::Vector3d top = t.X_MapTray * Eigen::Vector3d(0, 0, options.overhead_height);
        const Eigen::Isometry3d X_MapOver = lookAt(top, centre, facing(t));
        for (int k = 0; k < options.captures; ++k) {
          dro.seed = subSeed(options.seed, 3000 + i, 1 + k);
          const DepthRender d = renderDepth(capture_scenes[k], K, X_MapOver, dro);
          o.depth.push_back({t.id + "/depth_" + std::to_string(k) + ".png", X_MapOver});
          saveDepthPng16((tmp / o.depth.back().image).string(), d.depth, 0.001);
        }
        o.gt_captures = pile_json[t.id];
      }
      result.depth_frames += static_cast<int>(o.depth.size());
      outs.push_back(std::move(o));
    }

    // camera.yaml
    {
      std::ostringstream f;
      f << "# Pinhole intrinsics of the synthetic Primesense-like camera (no distortion).\n"
        << "image_width: " << K.width << "\nimage_height: " << K.height << "\n"
        << "fx: " << num(K.fx) << "\nfy: " << num(K.fy) << "\ncx: " << num(K.cx)
        << "\ncy: " << num(K.cy) << "\n";
      writeFileAtomic((tmp / "camera.yaml").string(), f.str());
    }

    // scenario.yaml: the source YAML with paths made relative to the session folder.
    {
      YAML::Node root =
          YAML::Load(readRegularFile(scenario.source, "scenario YAML file", kMaxTextFileBytes));
      auto rel = [&](const std::string& abs) {
        return fs::path(abs).lexically_relative(final_dir).generic_string();
      };
      root["robot"]["urdf"] = rel(scenario.robot.urdf);
      if (!scenario.robot.allowed_collisions.empty())
        root["robot"]["allowed_collisions"] = rel(scenario.robot.allowed_collisions);
      if (root["robot"]["description"] && !scenario.robot.description.empty())
        root["robot"]["description"] = rel(scenario.robot.description);
      if (!scenario.octomap.empty()) root["octomap"] = rel(scenario.octomap);
      YAML::Node yt = root["trays"];
      for (size_t i = 0; i < trays.size(); ++i) {
        YAML::Node n = yt[i];
        if (tag_added[i]) {
          YAML::Node tag;
          tag["id"] = trays[i].tag_id;
          tag["size"] = num(trays[i].tag_size);
          tag["pose"] = flowPose(trays[i].X_TagTray);
          tag.SetStyle(YAML::EmitterStyle::Flow);
          n["tag"] = tag;
        }
        if (random.count(trays[i].id)) {
          n.remove("objects");
          n.remove("targets");
        }
      }
      YAML::Emitter e;
      e << root;
      std::ostringstream f;
      f << "# Scenario of this session, written by record_session from "
        << fs::path(scenario.source).filename().string()
        << ".\n# Regular trays keep their objects (ground truth); random bins list none (their "
           "piles\n"
        << "# are in ground_truth.json).\n"
        << e.c_str() << "\n";
      writeFileAtomic((tmp / "scenario.yaml").string(), f.str());
    }

    // session.yaml
    {
      std::ostringstream f;
      const std::string name = options.name.empty() ? final_dir.filename().string() : options.name;
      f << "# Synthetic session written by record_session (seed " << options.seed << ").\n"
        << "name: " << name << "\nscenario: scenario.yaml\nrecordings:\n";
      for (const TrayOut& o : outs) {
        f << "  - tray: " << o.id << "\n    placement: " << (o.random ? "random" : "regular")
          << "\n    tag_images:\n      - {image: " << o.tag.image
          << ", intrinsics: camera.yaml, camera_pose: " << poseText(o.tag.X_MapCamera)
          << "}\n    depth_frames:\n";
        for (const Frame& d : o.depth)
          f << "      - {image: " << d.image
            << ", intrinsics: camera.yaml, camera_pose: " << poseText(d.X_MapCamera)
            << ", scale: 0.001}\n";
      }
      writeFileAtomic((tmp / "session.yaml").string(), f.str());
    }

    // ground_truth.json
    {
      std::ostringstream f;
      f << "{\n  \"seed\": " << options.seed
        << ",\n  \"pose_format\": \"[x, y, z, roll, pitch, yaw], "
        << "R = Rz(yaw) Ry(pitch) Rx(roll), m, rad\",\n  \"trays\": [\n";
      for (size_t i = 0; i < outs.size(); ++i) {
        const auto& t = trays[i];
        const auto& o = outs[i];
        f << "    {\"id\": " << quoted(t.id) << ", \"placement\": \""
          << (o.random ? "random" : "regular") << "\", \"X_MapTray\": " << poseText(t.X_MapTray)
          << ",\n     \"tag\": {\"id\": " << t.tag_id << ", \"size\": " << num(t.tag_size)
          << ", \"X_TagTray\": " << poseText(t.X_TagTray)
          << ", \"added\": " << (tag_added[i] ? "true" : "false")
          << "},\n     \"X_MapTagCamera\": " << poseText(o.tag.X_MapCamera)
          << ", \"X_MapDepthCamera\": " << poseText(o.depth.front().X_MapCamera) << ",\n";
        if (!o.random) {
          f << "     \"objects\": [";
          for (size_t b = 0; b < t.objects.size(); ++b)
            f << (b ? ",\n                 " : "") << "{\"id\": " << quoted(t.objects[b].id)
              << ", \"X_TrayObject\": " << poseText(t.objects[b].X_TrayObject)
              << ", \"X_MapObject\": " << poseText(t.X_MapTray * t.objects[b].X_TrayObject)
              << ", \"size\": " << vecText(t.objects[b].size) << "}";
          f << "]}";
        } else {
          f << "     \"captures\": [";
          for (size_t k = 0; k < o.gt_captures.size(); ++k)
            f << (k ? ",\n                  " : "") << o.gt_captures[k];
          f << "]}";
        }
        f << (i + 1 < outs.size() ? ",\n" : "\n");
      }
      f << "  ]\n}\n";
      writeFileAtomic((tmp / "ground_truth.json").string(), f.str());
    }

    for (const auto& entry : fs::recursive_directory_iterator(tmp))
      if (entry.is_regular_file()) result.bytes += entry.file_size();

    staged.commit();
    result.folder = final_dir.string();
    result.trays = static_cast<int>(trays.size());
    return result;
  } catch (const fs::filesystem_error& e) {
    throw InputError(src + ": " + out_dir + ": " + e.what());
  }
}

}  // namespace baseplan::perception
