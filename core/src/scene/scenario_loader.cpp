#include "baseplan/scene/scenario_loader.h"
#include "baseplan/scene/object_grid.h"
#include "baseplan/scene/octree_file.h"

#include <octomap/OcTree.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "../common/yaml_reader.h"
#include "baseplan/common/error.h"
#include "baseplan/common/format.h"
#include "baseplan/common/input_file.h"
#include "baseplan/common/pose.h"
#include "baseplan/scene/robot_description.h"
#include "planning_task_yaml.h"
#include "robot_description_yaml.h"

namespace baseplan::scene {
namespace {

namespace fs = std::filesystem;

using detail::showYaml;
using Reader = detail::YamlReader;

constexpr double kMaxTraySize = 10.0;  // [m]: trays, their objects and tags
constexpr int kMaxTagId = 586;         // tag36h11 has 587 codes
constexpr int kMaxGrasps = 10000;
constexpr std::size_t kMaxListItems = 10000;  // trays, objects, obstacles per list

// A list of at most kMaxListItems items.
YAML::Node list(const Reader& r, const YAML::Node& n, const std::string& field) {
  r.sequence(n, field);
  if (n.size() > kMaxListItems)
    r.fail(field, "at most " + std::to_string(kMaxListItems) + " items",
           std::to_string(n.size()));
  return n;
}

// Two trays of a stated scenario may touch but not interpenetrate (a copied entry, a wrong
// coordinate): by more than kTrayOverlapTolerance. Perceived scenarios are not checked here
// (their poses carry the localisation's error).
constexpr double kTrayOverlapTolerance = 0.001;  // [m]
void refuseOverlappingTrays(const Reader& r, const std::vector<Tray>& trays) {
  std::vector<double> reach;  // bounding sphere radius about the tray body's centre
  for (const Tray& t : trays) reach.push_back(0.5 * t.size.norm());
  for (size_t i = 0; i < trays.size(); ++i)
    for (size_t j = i + 1; j < trays.size(); ++j) {
      if ((trays[i].bodyCentreInMap() - trays[j].bodyCentreInMap()).norm() >= reach[i] + reach[j])
        continue;
      const double depth = trayPenetration(trays[i], trays[j]);
      if (depth > kTrayOverlapTolerance)
        r.fail("trays[" + std::to_string(j) + "]",
               "a tray apart from every other (trays may touch)",
               "\"" + trays[j].id + "\" overlapping trays[" + std::to_string(i) + "] \"" +
                   trays[i].id + "\" by " + fixed(depth, 3) + " m");
    }
}

BoxShape readBox(const Reader& r, const YAML::Node& n, const std::string& f) {
  r.checkKeys(n, f, {"id", "pose", "size"});
  BoxShape b;
  b.id = r.string(r.required(n, "id", f), f + ".id");
  b.X_MapBox = r.pose(r.required(n, "pose", f), f + ".pose");
  b.size = r.positiveSize3(r.required(n, "size", f), f + ".size");
  return b;
}

Tray readTray(const Reader& r, const YAML::Node& n, const std::string& f) {
  r.checkKeys(n, f,
              {"id", "pose", "size", "wall_thickness", "floor_thickness", "approach_yaw", "tag",
               "objects", "targets"});
  Tray t;
  t.id = r.string(r.required(n, "id", f), f + ".id");
  t.X_MapTray = r.pose(r.required(n, "pose", f), f + ".pose");
  if (n["size"]) t.size = r.positiveSize3(n["size"], f + ".size", kMaxTraySize);
  if (n["wall_thickness"])
    t.wall_thickness = r.positive(n["wall_thickness"], f + ".wall_thickness");
  if (n["floor_thickness"])
    t.floor_thickness = r.positive(n["floor_thickness"], f + ".floor_thickness");
  if (n["approach_yaw"]) t.approach_yaw = r.number(n["approach_yaw"], f + ".approach_yaw");
  if (n["tag"]) {
    const std::string g = f + ".tag";
    r.checkKeys(n["tag"], g, {"id", "pose", "size"});
    if (n["tag"]["size"]) t.tag_size = r.positive(n["tag"]["size"], g + ".size", kMaxTraySize);
    t.tag_id = r.integerIn(r.required(n["tag"], "id", g), g + ".id", 0, kMaxTagId);
    t.X_TagTray = r.pose(r.required(n["tag"], "pose", g), g + ".pose");
  }
  if (n["objects"]) {
    const YAML::Node objs = list(r, n["objects"], f + ".objects");
    for (size_t i = 0; i < objs.size(); ++i) {
      const std::string g = f + ".objects[" + std::to_string(i) + "]";
      if (objs[i].IsMap() && objs[i]["grid"]) {  // the shorthand (object_grid.h)
        r.checkKeys(objs[i], g, {"grid"});
        const YAML::Node n = objs[i]["grid"];
        const std::string h = g + ".grid";
        r.checkKeys(n, h, {"rows", "columns", "pitch", "first", "size", "id_prefix", "first_number"});
        ObjectGrid grid;
        grid.rows = r.integerIn(r.required(n, "rows", h), h + ".rows", 1, 10000);
        grid.columns = r.integerIn(r.required(n, "columns", h), h + ".columns", 1, 10000);
        const std::vector<double> pitch = r.numbers(
            r.required(n, "pitch", h), h + ".pitch", 2,
            "[between columns along the tray's x, between rows along its y] in m");
        grid.pitch = {pitch[0], pitch[1]};
        grid.X_TrayFirst = r.pose(r.required(n, "first", h), h + ".first");
        grid.size = r.positiveSize3(r.required(n, "size", h), h + ".size", kMaxTraySize);
        if (n["id_prefix"]) grid.id_prefix = r.string(n["id_prefix"], h + ".id_prefix");
        if (n["first_number"])
          grid.first_number = r.integerIn(n["first_number"], h + ".first_number", 0, 1000000);
        if (const std::string why = grid.validate(); !why.empty())
          r.fail(h, "a valid grid", why);
        for (TrayObject& o : expandObjectGrid(grid)) t.objects.push_back(std::move(o));
        if (t.objects.size() > kMaxListItems)
          r.fail(f + ".objects", "at most " + std::to_string(kMaxListItems) + " objects",
                 std::to_string(t.objects.size()));
        continue;
      }
      r.checkKeys(objs[i], g, {"id", "pose", "size"});
      TrayObject o;
      o.id = r.string(r.required(objs[i], "id", g), g + ".id");
      o.X_TrayObject = r.pose(r.required(objs[i], "pose", g), g + ".pose");
      o.size = r.positiveSize3(r.required(objs[i], "size", g), g + ".size", kMaxTraySize);
      t.objects.push_back(o);
    }
  }
  if (n["targets"]) t.target_objects = r.strings(n["targets"], f + ".targets");
  return t;
}

Scenario read(const YAML::Node& root, const Reader& r, const std::string& default_name) {
  if (!root.IsMap()) r.fail("(top level)", "a mapping", showYaml(root));
  r.checkKeys(root, "",
              {"name", "robot", "grasps", "tables", "shelves", "boxes", "cylinders", "octomap",
               "trays", "start", "goal", "target_trays", "sigma", "task"});
  Scenario s;
  s.source = r.source();
  s.name = root["name"] ? r.string(root["name"], "name") : default_name;

  const YAML::Node robot = r.required(root, "robot", "");
  {
    std::set<std::string> keys = robot_yaml::robotDescriptionKeys();
    for (const char* k : {"description", "torso_height", "padding"}) keys.insert(k);
    r.checkKeys(robot, "robot", keys);
  }
  // Defaults from the robot's description file, then the scenario's own keys over them.
  std::string description;
  if (robot["description"]) {
    description = r.file(robot["description"], "robot.description");
  } else if (robot["urdf"]) {
    const fs::path beside =
        fs::path(robot_yaml::urdfFile(r, robot["urdf"], "robot.urdf")).parent_path() /
        kRobotDescriptionFile;
    std::error_code ec;
    if (fs::is_regular_file(beside, ec)) description = beside.string();
  }
  if (!description.empty()) readRobotDescription(description, s.robot);
  robot_yaml::readRobotKeys(r, robot, "robot", s.robot);
  if (s.robot.urdf.empty())
    r.fail("robot.urdf", "a URDF file (here or in robot.description)", "none");
  if (robot["torso_height"]) {
    if (s.robot.torso_joint.empty())
      r.fail("robot.torso_height",
             "a robot with a torso_joint (its " + std::string(kRobotDescriptionFile) +
                 " or robot.torso_joint names the held joint it sets)",
             "none; use robot.held_joints instead");
    s.robot.torso_height = r.nonNegative(robot["torso_height"], "robot.torso_height");
  } else if (!s.robot.torso_joint.empty() && s.robot.held_joints.count(s.robot.torso_joint)) {
    s.robot.torso_height = s.robot.held_joints.at(s.robot.torso_joint);
  }
  if (robot["padding"]) s.robot.padding = r.nonNegative(robot["padding"], "robot.padding");

  s.grasps.max_opening = s.robot.gripper.max_opening;  // grasps.max_opening may lower it
  s.grasps.min_opening = s.robot.gripper.min_opening;
  if (const YAML::Node g = root["grasps"]) {
    r.checkKeys(
        g, "grasps",
        {"max_opening", "clearance", "depth", "top_down", "yaw_count", "side", "max_grasps"});
    auto& o = s.grasps;
    if (g["max_opening"]) {
      // A scenario may ask for less than the gripper opens, never more (grasp/gripper.h).
      o.max_opening = r.positive(g["max_opening"], "grasps.max_opening");
      if (o.max_opening > s.robot.gripper.max_opening)
        r.fail("grasps.max_opening",
               "at most the gripper's max_opening " + significant(s.robot.gripper.max_opening, 15) +
                   " m (robot.gripper" +
                   (s.robot.gripper_source.empty() ? std::string(", the default")
                                                   : std::string(" in ") + s.robot.gripper_source) +
                   ")",
               significant(o.max_opening, 15));
    }
    if (g["clearance"]) o.clearance = r.nonNegative(g["clearance"], "grasps.clearance");
    if (g["depth"]) o.depth = r.positive(g["depth"], "grasps.depth");
    if (g["top_down"]) o.top_down = r.boolean(g["top_down"], "grasps.top_down");
    if (g["yaw_count"]) o.yaw_count = r.integerIn(g["yaw_count"], "grasps.yaw_count", 1, 2);
    if (g["side"]) o.side = r.boolean(g["side"], "grasps.side");
    if (g["max_grasps"])
      o.max_grasps = r.integerIn(g["max_grasps"], "grasps.max_grasps", 0, kMaxGrasps);
    if (const std::string e = o.validate(); !e.empty())
      throw InputError(r.source() + ": grasps." + e);
  }

  if (const YAML::Node n = root["tables"]) {
    list(r, n, "tables");
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string f = "tables[" + std::to_string(i) + "]";
      r.checkKeys(n[i], f, {"id", "pose", "size", "thickness", "leg"});
      Table t;
      t.id = r.string(r.required(n[i], "id", f), f + ".id");
      t.X_MapTable = r.pose(r.required(n[i], "pose", f), f + ".pose");
      const std::string size_form = "two positive numbers [length, width] of at most " +
                                    significant(Reader::kMaxLength, 15) + " m";
      const auto v = r.numbers(r.required(n[i], "size", f), f + ".size", 2, size_form);
      if (!(v[0] > 0 && v[1] > 0 && v[0] <= Reader::kMaxLength && v[1] <= Reader::kMaxLength))
        r.fail(f + ".size", size_form, showYaml(n[i]["size"]));
      t.size = {v[0], v[1]};
      if (n[i]["thickness"]) t.thickness = r.positive(n[i]["thickness"], f + ".thickness");
      if (n[i]["leg"]) t.leg = r.nonNegative(n[i]["leg"], f + ".leg");
      if (!(t.X_MapTable.translation().z() > t.thickness))
        r.fail(f + ".pose", "a top surface higher than the top's thickness",
               "z = " + std::to_string(t.X_MapTable.translation().z()));
      s.tables.push_back(t);
    }
  }
  if (const YAML::Node n = root["shelves"]) {
    list(r, n, "shelves");
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string f = "shelves[" + std::to_string(i) + "]";
      r.checkKeys(n[i], f, {"id", "pose", "size", "thickness", "boards"});
      Shelf sh;
      sh.id = r.string(r.required(n[i], "id", f), f + ".id");
      sh.X_MapShelf = r.pose(r.required(n[i], "pose", f), f + ".pose");
      sh.size = r.positiveSize3(r.required(n[i], "size", f), f + ".size");
      if (n[i]["thickness"]) sh.thickness = r.positive(n[i]["thickness"], f + ".thickness");
      if (const YAML::Node b = n[i]["boards"]) {
        list(r, b, f + ".boards");
        for (size_t j = 0; j < b.size(); ++j)
          sh.board_heights.push_back(r.positive(b[j], f + ".boards[" + std::to_string(j) + "]"));
      }
      s.shelves.push_back(sh);
    }
  }
  if (const YAML::Node n = root["boxes"]) {
    list(r, n, "boxes");
    for (size_t i = 0; i < n.size(); ++i)
      s.boxes.push_back(readBox(r, n[i], "boxes[" + std::to_string(i) + "]"));
  }
  if (const YAML::Node n = root["cylinders"]) {
    list(r, n, "cylinders");
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string f = "cylinders[" + std::to_string(i) + "]";
      r.checkKeys(n[i], f, {"id", "pose", "radius", "length"});
      CylinderShape c;
      c.id = r.string(r.required(n[i], "id", f), f + ".id");
      c.X_MapCylinder = r.pose(r.required(n[i], "pose", f), f + ".pose");
      c.radius = r.positive(r.required(n[i], "radius", f), f + ".radius");
      c.length = r.positive(r.required(n[i], "length", f), f + ".length");
      s.cylinders.push_back(c);
    }
  }
  if (root["octomap"]) {
    s.octomap = r.file(root["octomap"], "octomap");
    try {
      readOcTreeFile(s.octomap);  // checked in full here, so that a bad map fails at load time
    } catch (const InputError& e) {
      r.fail("octomap", "a valid OctoMap binary (.bt) file", e.what());
    }
  }

  const YAML::Node trays = r.required(root, "trays", "");
  list(r, trays, "trays");
  if (trays.size() == 0) r.fail("trays", "at least one tray", "an empty list");
  for (size_t i = 0; i < trays.size(); ++i)
    s.trays.push_back(readTray(r, trays[i], "trays[" + std::to_string(i) + "]"));

  if (root["start"]) s.has_start = true, s.start = r.planar(root["start"], "start");
  if (root["goal"]) s.has_goal = true, s.goal = r.planar(root["goal"], "goal");
  if (root["target_trays"]) s.target_trays = r.strings(root["target_trays"], "target_trays");
  if (root["sigma"]) s.sigma = r.nonNegative(root["sigma"], "sigma");
  if (const YAML::Node t = root["task"]) {
    r.checkKeys(t, "task", baseplan::detail::planningTaskKeys());
    baseplan::detail::readPlanningTask(r, t, "task", s.task);
  }

  // Cross-field consistency (unique ids, targets that exist, objects inside trays, ...).
  if (const std::string e = s.validate(); !e.empty()) throw InputError(r.source() + ": " + e);
  refuseOverlappingTrays(r, s.trays);
  return s;
}

}  // namespace

Scenario loadScenarioFromString(const std::string& yaml, const std::string& base_dir,
                                const std::string& source) {
  const Reader r(source, base_dir);
  const YAML::Node root = detail::parseStrictYaml(yaml, source);
  try {
    return read(root, r, fs::path(source).stem().string());
  } catch (const YAML::Exception& e) {  // a conversion the reader did not guard: still bad input
    throw InputError(source + ": malformed YAML: " + e.what());
  }
}

Scenario loadScenario(const std::string& path) {
  const std::string text = readRegularFile(path, "scenario YAML file", kMaxTextFileBytes);
  const std::string dir = fs::absolute(fs::path(path)).parent_path().string();
  return loadScenarioFromString(text, dir, path);
}

std::vector<std::string> scenarioInputs(const Scenario& scenario) {
  std::vector<std::string> in;
  for (const std::string& p : {scenario.source, scenario.robot.urdf, scenario.robot.description,
                               scenario.robot.allowed_collisions, scenario.robot.srdf, scenario.octomap})
    if (!p.empty()) in.push_back(p);
  return in;
}

}  // namespace baseplan::scene
