// Every tool, one table: --help exits 0 and states the exit codes; an unknown option or a missing
// required argument exits 2; then the bad-input table: malformed, hostile and out-of-range inputs
// of every loader (scenario, session, database, depth images, camera YAML, URDF, allowed
// collisions, command-line values, --out targets), each run under a time limit, must end with its
// documented exit code (never a crash, never a hang, never 0 for bad input) and a message naming
// the file (or option) and the field; a refused --out leaves the target as it was. The tools'
// paths come from the build (APP_DIR).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "app_runner.h"
#include "baseplan/reach/reachability_db.h"
#include "test_utils/test_paths.h"

namespace baseplan::test {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string loader;  ///< what is exercised (for the summary)
  std::string tool;
  std::string args;                   ///< after the tool's path
  int exit_code;                      ///< expected
  std::vector<std::string> mentions;  ///< all expected in stderr
};

std::string app(const std::string& tool) { return std::string(APP_DIR) + "/" + tool; }

const std::vector<std::string>& tools() {
  static const std::vector<std::string> t = {
      "build_reachability_db", "query_reachability", "compute_regions", "plan_scenario",
      "plan_session",          "record_session",     "tray_design",     "random_schemes",
      "fit_cuboids",           "graspability_overlay", "generate_allowed_collisions"};
  return t;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void write(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t i = s.find(from);
  if (i == std::string::npos) throw std::runtime_error("replaced: no \"" + from + "\"");
  return s.replace(i, from.size(), to);
}

std::string q(const std::string& s) { return shellQuote(s); }

TEST(ExitCodes, HelpExitsZeroAndStatesTheExitCodes) {
  for (const std::string& tool : tools()) {
    const AppRun run = runApp(app(tool) + " --help");
    EXPECT_EQ(run.exit_code, 0) << tool;
    EXPECT_NE(run.out.find("Exit codes: 0 success"), std::string::npos) << tool << ": " << run.out;
    EXPECT_NE(run.out.find("3 bad input"), std::string::npos) << tool;
  }
}

TEST(ExitCodes, UnknownOptionAndMissingArgumentAreUsageErrors) {
  for (const std::string& tool : tools()) {
    EXPECT_EQ(runApp(app(tool) + " --no-such-option 1").exit_code, 2) << tool;
    EXPECT_EQ(runApp(app(tool)).exit_code, 2) << tool << " without its required arguments";
  }
}

// The material of the table: valid inputs in a temporary folder and broken variants of them.
class BadInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = makeTempDir("baseplan_bad_input");
    // No case may reach the default database cache; should one, it builds here, not in ~/.cache.
    ::setenv("BASEPLAN_CACHE_DIR", (dir_ + "/cache").c_str(), 1);
    const fs::path d(dir_);
    urdf_ = sourcePath("data/robots/fetch/fetch.urdf");
    allowed_ = sourcePath("data/robots/fetch/allowed_collisions.yaml");
    // A tiny database of the bundled sessions' robot (torso 0.38 m): 432 configurations.
    db_ = dir_ + "/tiny.bpdb";
    ASSERT_EQ(runApp(app("build_reachability_db") + " --urdf " + q(urdf_) +
                     " --torso 0.38 --step 2.5 --xyz-res 0.6 --rpy-res 2.0 --quiet --out " +
                     q(db_))
                  .exit_code,
              0);
    // A small valid scenario (absolute paths) and the session demo_regular copied, its scenario's
    // robot paths made absolute.
    scenario_text_ = "name: t\nrobot: {urdf: " + urdf_ + ", allowed_collisions: " + allowed_ +
                     ", torso_height: 0.38}\n"
                     "tables: [{id: bench, pose: [0.75, 0, 0.55], size: [0.6, 1.0], leg: 0.05}]\n"
                     "trays:\n"
                     "  - id: tray1\n"
                     "    pose: [0.62, 0, 0.56, 0, 0, -1.5707963267948966]\n"
                     "    objects: [{id: o1, pose: [0, 0, 0.025], size: [0.04, 0.06, 0.05]}]\n";
    scenario_ = dir_ + "/scenario.yaml";
    write(scenario_, scenario_text_);
    session_ = dir_ + "/session";
    fs::copy(sourcePath("data/sessions/demo_regular"), session_, fs::copy_options::recursive);
    const std::string sc = slurp(session_ + "/scenario.yaml");
    write(session_ + "/scenario.yaml",
          replaced(replaced(sc, "../../robots/fetch/fetch.urdf", urdf_),
                   "../../robots/fetch/allowed_collisions.yaml", allowed_));
    session_text_ = slurp(session_ + "/session.yaml");
    // Special files.
    fifo_ = dir_ + "/fifo";
    ASSERT_EQ(::mkfifo(fifo_.c_str(), 0600), 0);
    zero_link_ = dir_ + "/zero.png";
    fs::create_symlink("/dev/zero", zero_link_);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // A file of the table's folder with this content; returns its path.
  static std::string file(const std::string& name, const std::string& content) {
    const std::string p = dir_ + "/" + name;
    write(p, content);
    return p;
  }
  // A scenario variant.
  static std::string scenario(const std::string& name, const std::string& text) {
    return file(name, text);
  }
  // A session YAML variant inside the session folder (plan_session takes the YAML file).
  static std::string session(const std::string& name, const std::string& text) {
    const std::string p = session_ + "/" + name;
    write(p, text);
    return p;
  }
  // The tiny database with bytes changed and the checksum recomputed (a valid checksum).
  static std::string forgedDb(const std::string& name,
                              const std::function<void(std::string&, std::size_t keys,
                                                       std::size_t offsets, std::size_t configs,
                                                       std::uint64_t voxels)>& change) {
    std::string b = slurp(db_);
    std::uint64_t dof = 0, voxels = 0;
    std::memcpy(&voxels, b.data() + 72, 8);
    std::uint32_t d32 = 0;
    std::memcpy(&d32, b.data() + 12, 4);
    dof = d32;
    const std::size_t keys = 96 + 24 * dof, offsets = keys + 8 * voxels,
                      configs = offsets + 8 * (voxels + 1);
    change(b, keys, offsets, configs, voxels);
    const std::uint64_t sum = reach::ReachabilityDb::checksum(b.data(), b.size());
    std::memcpy(b.data() + reach::ReachabilityDb::checksumOffset(), &sum, 8);
    return file(name, b);
  }

  static std::string dir_, urdf_, allowed_, db_, scenario_, scenario_text_, session_,
      session_text_, fifo_, zero_link_;
};
std::string BadInput::dir_, BadInput::urdf_, BadInput::allowed_, BadInput::db_,
    BadInput::scenario_, BadInput::scenario_text_, BadInput::session_, BadInput::session_text_,
    BadInput::fifo_, BadInput::zero_link_;

TEST_F(BadInput, EveryCaseEndsWithItsExitCodeAndNamesFileAndField) {
  const std::string out = dir_ + "/out_never_written";
  const std::string missing = dir_ + "/missing.yaml";
  const std::string S = scenario_text_;
  auto sc = [&](const std::string& name, const std::string& text) { return scenario(name, text); };
  auto scen = [&](const std::string& path) {
    return "--scenario " + q(path) + " --db " + q(db_) + " --out " + q(out);
  };
  // Fetch's URDF with a mesh that is not there, in a folder without robot.yaml: the robot keys in
  // the scenario.
  const std::string mesh_urdf = dir_ + "/mesh_robot.urdf";
  write(mesh_urdf, replaced(slurp(urdf_), "<link name=\"base_link\">",
                            "<link name=\"base_link\"><collision><geometry><mesh "
                            "filename=\"meshes/gone.stl\"/></geometry></collision>"));
  const std::string T = session_text_;
  auto ses = [&](const std::string& name, const std::string& text) {
    return q(session(name, text)) + " --out " + q(out) + " --quiet";
  };
  // Session variants that reach perception use the tiny database.
  const std::string with_db = "database: {path: " + db_ + "}\n";

  // Depth and image files.
  std::string npy_header = "{'descr': '<f4', 'fortran_order': False, 'shape': (65535, 65535), }";
  npy_header.resize(117, ' ');
  npy_header += '\n';
  const std::string npy_17gb = file("huge.npy", std::string("\x93NUMPY\x01\x00", 8) +
                                                    std::string("\x76\x00", 2) + npy_header);
  std::string npy_short_header = replaced(npy_header, "(65535, 65535)", "(480, 640)    ");
  const std::string npy_short = file("short.npy", std::string("\x93NUMPY\x01\x00", 8) +
                                                      std::string("\x76\x00", 2) +
                                                      npy_short_header + std::string(1000, '\0'));
  std::string png = slurp(session_ + "/tray1/tags.png");
  for (int k : {16, 20}) png.replace(k, 4, std::string("\x00\x01\x86\xa0", 4));  // 100000 px
  const std::string png_huge = file("huge.png", png);
  const std::string png_trunc = file("trunc.png", slurp(session_ + "/tray1/depth_0.png").substr(0, 200));
  const std::string garbage = file("garbage.png", "this is not an image\n");
  // PCD clouds whose header made PCL allocate without bound (pcd_depth.h).
  const std::string pcd_head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  const std::string pcd_huge =
      file("huge.pcd", pcd_head + "WIDTH 100000\nHEIGHT 100000\nPOINTS 10000000000\nDATA binary\n");
  std::string pcd_sizes(8, '\0');
  const std::uint32_t pcd_stated[2] = {10, 0xFFFFFFF0u};  // compressed, "uncompressed" (4 GB)
  std::memcpy(&pcd_sizes[0], pcd_stated, 8);
  const std::string pcd_4gb = file("uncompressed_4gb.pcd",
                                   pcd_head + "WIDTH 640\nHEIGHT 480\nPOINTS 307200\n"
                                              "DATA binary_compressed\n" + pcd_sizes +
                                              std::string(10, '\0'));
  const std::string camera_text = slurp(session_ + "/camera.yaml");
  write(session_ + "/camera_cx.yaml", replaced(camera_text, "cx: 319.5", "cx: 1e12"));
  write(session_ + "/camera_dup.yaml", camera_text + "fx: 600\n");
  write(session_ + "/camera_key.yaml", camera_text + "? [a, b]\n: 1\n");
  write(session_ + "/camera_matrix.yaml",
        "image_width: 640\nimage_height: 480\ncamera_matrix: 5\n");
  fs::copy_file(npy_17gb, session_ + "/tray1/huge.npy");
  fs::copy_file(png_huge, session_ + "/tray1/huge.png");
  fs::create_symlink("/dev/zero", session_ + "/tray1/zero.png");
  ASSERT_EQ(::mkfifo((session_ + "/tray1/fifo.png").c_str(), 0600), 0);
  const std::string intr = file("phoxi.intr",
                                "{\"_fx\": 1105.0, \"_fy\": 1105.0, \"_cx\": 258.0, \"_cy\": 193.0, "
                                "\"_width\": 516, \"_height\": 386}");
  const std::string intr_inf = file("inf.intr", replaced(slurp(intr), "1105.0, \"_fy\"", "1e999, \"_fy\""));
  const std::string intr_big = file("big.intr", replaced(slurp(intr), "516", "1e20"));
  const std::string K = " --width 640 --height 480 --fx 525 --fy 525 --cx 319.5 --cy 239.5";
  const std::string depth_ok = session_ + "/tray1/depth_0.png";

  // URDF variants.
  const std::string urdf_text = slurp(urdf_);
  const std::string urdf_nan = file("nan.urdf", [&] {
    std::string u = urdf_text;
    const size_t i = u.find("<origin xyz=\"");
    return u.replace(i, 13, "<origin xyz=\"nan ");
  }());
  const std::string urdf_bad = file("bad.urdf", "<robot name='x'><link name='a'></robot>");
  // 200,000 nested elements: TinyXML's recursive parser died of a stack overflow (xml_nesting.h).
  const std::string urdf_deep = file("deep.urdf", [&] {
    std::string u = urdf_text, nest;
    for (int i = 0; i < 200000; ++i) nest += "<a>";
    for (int i = 0; i < 200000; ++i) nest += "</a>";
    return u.insert(u.find("<link"), nest);
  }());

  // Allowed-collision variants (through a scenario).
  const std::string srdf_bad_link = file(
      "bad_link.srdf", "<robot name=\"fetch\">\n  <disable_collisions link1=\"base_link\" "
                       "link2=\"torso_lift_link\" reason=\"Adjacent\"/>\n  <disable_collisions "
                       "link1=\"base_link\" link2=\"nope_link\"/>\n</robot>\n");
  const std::string srdf_malformed = file("malformed.srdf", "<robot name=\"fetch\">\n  <disable_collisions link1=\"a\"\n");
  const std::string ac_nested = file("ac_nested.yaml", "pairs:\n  - [[base_link], torso_lift_link, adjacent]\n");
  const std::string ac_dup = file("ac_dup.yaml", slurp(allowed_) + "robot: again\n");

  // Output targets: a foreign non-empty folder, a regular file.
  const std::string foreign = dir_ + "/foreign";
  fs::create_directories(foreign);
  write(foreign + "/notes.txt", "mine\n");
  const std::string regular = file("regular.txt", "mine\n");
  const std::string not_ours_yaml = file("other.yaml", "a: 1\n");

  std::string deep = "a: ";
  for (int i = 0; i < 100; ++i) deep += "[";
  for (int i = 0; i < 100; ++i) deep += "]";
  std::string laughs = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'j'; ++c)
    laughs += std::string(1, c) + ": &" + c + " [*" + char(c - 1) + ", *" + char(c - 1) + ", *" +
              char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) +
              ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" +
              char(c - 1) + "]\n";
  std::string many_trays = S;
  for (int i = 2; i <= 10002; ++i)
    many_trays += "  - {id: t" + std::to_string(i) + ", pose: [0, 0, 0.56]}\n";

  const std::string tray1 = "trays[0]";
  const std::vector<Case> cases = {
      // --- scenario loader (compute_regions, plan_scenario, tray_design, record_session) ---
      {"scenario", "compute_regions", scen(missing), 3, {missing, "no such file"}},
      {"scenario", "compute_regions", scen(sc("garbage.yaml", "trays: [unclosed\n")), 3,
       {"garbage.yaml", "malformed YAML"}},
      {"scenario", "compute_regions", scen(sc("complex_key.yaml", S + "? [a, b]\n: 1\n")), 3,
       {"complex_key.yaml:", "(top level)", "a sequence as key"}},
      {"scenario", "record_session",
       "--scenario " + q(sc("complex_key2.yaml", "? {x: 1}\n: 1\n" + S)) + " --out " + q(out), 3,
       {"complex_key2.yaml:1:", "a mapping as key"}},
      {"scenario", "compute_regions", scen(sc("dup.yaml", S + "name: again\n")), 3,
       {"dup.yaml:8:", "\"name\" a second time (first at line 1)"}},
      {"scenario", "compute_regions",
       scen(sc("dup_nested.yaml", replaced(S, "leg: 0.05", "leg: 0.05, leg: 0.06"))), 3,
       {"dup_nested.yaml:3:", "tables[0]", "\"leg\" a second time"}},
      {"scenario", "plan_scenario", scen(sc("two_docs.yaml", S + "---\nname: second\n")), 3,
       {"two_docs.yaml:", "a second document"}},
      {"scenario", "compute_regions",
       scen(sc("tray_1e9.yaml", replaced(S, "    objects", "    size: [1e9, 1e9, 0.1]\n    objects"))),
       3, {"tray_1e9.yaml", tray1 + ".size", "at most 10 m"}},
      {"scenario", "compute_regions",
       scen(sc("tray_far.yaml", replaced(S, "[0.62, 0, 0.56,", "[1e9, 0, 0.56,"))), 3,
       {"tray_far.yaml", tray1 + ".pose", "<= 1000 m"}},
      {"scenario", "compute_regions",
       scen(sc("tray_nan.yaml", replaced(S, "[0.62, 0, 0.56,", "[.nan, 0, 0.56,"))), 3,
       {"tray_nan.yaml", tray1 + ".pose"}},
      {"scenario", "plan_scenario", scen(sc("sigma_inf.yaml", S + "sigma: .inf\n")), 3,
       {"sigma_inf.yaml", "sigma: expected a finite number"}},
      {"scenario", "compute_regions", scen(fifo_), 3, {fifo_, "a FIFO (named pipe)"}},
      {"scenario", "compute_regions", scen("/dev/zero"), 3, {"/dev/zero", "a character device"}},
      {"scenario", "tray_design", "--scenario " + q(zero_link_), 3,
       {zero_link_, "a character device (through a link)"}},
      {"scenario", "compute_regions", scen(dir_), 3, {dir_, "a directory"}},
      {"scenario", "compute_regions", scen(sc("no_urdf.yaml", replaced(S, urdf_, dir_ + "/none.urdf"))),
       3, {"no_urdf.yaml", "robot.urdf", "no such file"}},
      {"scenario", "compute_regions", scen(sc("urdf_fifo.yaml", replaced(S, urdf_, fifo_))), 3,
       {"urdf_fifo.yaml", "robot.urdf", "a FIFO"}},
      {"scenario", "compute_regions",
       scen(sc("yaw.yaml", S + "grasps: {yaw_count: 5}\n")), 3,
       {"yaw.yaml", "grasps.yaw_count", "[1, 2]"}},
      {"scenario", "compute_regions",
       scen(sc("no_grasps.yaml", S + "grasps: {top_down: false, side: false}\n")), 3,
       {"no_grasps.yaml", "grasps.top_down, side"}},
      {"scenario", "compute_regions",
       scen(sc("tag.yaml", replaced(S, "    objects", "    tag: {id: 9999, pose: [0, 0, 0]}\n    objects"))),
       3, {"tag.yaml", tray1 + ".tag.id", "[0, 586]"}},
      {"scenario", "compute_regions", scen(sc("laughs.yaml", laughs)), 3,
       {"laughs.yaml", "at most 1000000 nodes"}},
      {"scenario", "compute_regions", scen(sc("self_alias.yaml", "a: &x [*x]\n")), 3,
       {"self_alias.yaml:1:", "an alias used inside its own anchor"}},
      {"scenario", "compute_regions", scen(sc("deep.yaml", deep)), 3,
       {"deep.yaml:1:", "at most 64 levels of nesting"}},
      {"scenario", "compute_regions", scen(sc("empty.yaml", "")), 3,
       {"empty.yaml", "(top level): expected a mapping"}},
      {"scenario", "compute_regions", scen(sc("typo.yaml", S + "sigmaa: 0.1\n")), 3,
       {"typo.yaml", "sigmaa", "unknown key"}},
      {"scenario", "compute_regions", scen(sc("many.yaml", many_trays)), 3,
       {"many.yaml", "trays: expected at most 10000 items"}},
      {"scenario", "compute_regions",
       scen(sc("far_apart.yaml", S + "  - {id: tray2, pose: [900, 900, 0.56]}\n")), 3,
       {"base grid", "grid_step", "cells"}},
      // --- the robot as configuration (robot: keys over data/robots/fetch/robot.yaml) ---
      {"robot", "compute_regions",
       scen(sc("r_tip.yaml", replaced(S, "torso_height: 0.38}", "torso_height: 0.38, tip_link: nope}"))),
       3, {"r_tip.yaml", "robot.tip_link", "a link of the URDF", "'nope'"}},
      {"robot", "compute_regions",
       scen(sc("r_root.yaml",
               replaced(S, "torso_height: 0.38}", "torso_height: 0.38, root_link: torso_fixed_link}"))),
       3, {"r_root.yaml", "robot.tip_link", "a link below root_link 'torso_fixed_link'"}},
      {"robot", "compute_regions",
       scen(sc("r_root2.yaml",
               replaced(S, "torso_height: 0.38}", "torso_height: 0.38, root_link: head_pan_link}"))),
       3, {"r_root2.yaml", "robot.root_link", "fixed joints only", "head_pan_joint"}},
      {"robot", "compute_regions",
       scen(sc("r_held.yaml", replaced(S, "torso_height: 0.38}",
                                       "torso_height: 0.38, held_joints: {head_pan_joint: 0.1}}"))),
       3, {"r_held.yaml", "robot.held_joints", "movable joints on the path", "'head_pan_joint'"}},
      {"robot", "compute_regions",
       scen(sc("r_short.yaml",
               replaced(S, "torso_height: 0.38}", "torso_height: 0.38, tip_link: forearm_roll_link}"))),
       3, {"r_short.yaml", "robot.arm_joints", "6 or 7 arm joints", "got 5"}},
      {"robot", "compute_regions",
       scen(sc("r_order.yaml",
               replaced(S, "torso_height: 0.38}",
                        "torso_height: 0.38, arm_joints: [shoulder_lift_joint, shoulder_pan_joint]}"))),
       3, {"r_order.yaml", "robot.arm_joints[0]", "'shoulder_lift_joint'"}},
      {"robot", "compute_regions",
       scen(sc("r_torso.yaml", replaced(S, "torso_height: 0.38}", "torso_height: 0.38, torso_joint: ''}"))),
       3, {"r_torso.yaml", "robot.torso_height", "a robot with a torso_joint"}},
      {"robot", "compute_regions", scen(sc("r_mesh.yaml", replaced(replaced(S, urdf_, mesh_urdf), ", torso_height: 0.38}",
                                        ", tip_link: gripper_link, held_joints: "
                                        "{torso_lift_joint: 0.38}}"))),
       3,
       {"mesh_robot.urdf", "link 'base_link' collision mesh", "'meshes/gone.stl', which is not there"}},
      {"robot", "compute_regions",
       scen(sc("r_ignored.yaml", replaced(S, "torso_height: 0.38}",
                                          "torso_height: 0.38, ignored_collision_links: [nope]}"))),
       3, {"r_ignored.yaml", "robot.ignored_collision_links", "links of the URDF", "'nope'"}},
      {"robot", "compute_regions",
       scen(sc("r_package.yaml", replaced(S, urdf_, "package://no_such_package/robot.urdf"))), 3,
       {"r_package.yaml", "robot.urdf", "package://no_such_package/robot.urdf",
        "which is not there"}},
      {"gripper", "compute_regions",
       scen(sc("g_finger.yaml", replaced(S, "torso_height: 0.38}",
                                         "torso_height: 0.38, gripper: {finger_joints: [wrist_roll_joint]}}"))),
       3, {"g_finger.yaml", "robot.gripper.finger_joints[0]", "a prismatic", "'wrist_roll_joint'"}},
      {"gripper", "compute_regions",
       scen(sc("g_range.yaml", replaced(S, "torso_height: 0.38}",
                                        "torso_height: 0.38, gripper: {min_opening: 0.2}}"))),
       3, {"g_range.yaml", "robot.gripper.min_opening", "at most max_opening"}},
      {"gripper", "compute_regions",
       scen(sc("g_axes.yaml", replaced(S, "torso_height: 0.38}",
                                       "torso_height: 0.38, gripper: {closing_axis: x}}"))),
       3, {"g_axes.yaml", "robot.gripper.closing_axis", "orthogonal to approach_axis"}},
      {"gripper", "compute_regions",
       scen(sc("g_grasps.yaml", replaced(S, "tables: [", "grasps: {max_opening: 0.2}\ntables: ["))),
       3, {"g_grasps.yaml", "grasps.max_opening", "at most the gripper's max_opening 0.1 m", "got 0.2"}},
      // --- allowed collisions (through a scenario) ---
      {"allowed_collisions", "compute_regions",
       scen(sc("ac1.yaml", replaced(S, allowed_, ac_nested))), 3,
       {"ac_nested.yaml", "pairs[0][0]", "a non-empty string"}},
      {"allowed_collisions", "compute_regions",
       scen(sc("ac2.yaml", replaced(S, allowed_, ac_dup))), 3,
       {"ac_dup.yaml:", "\"robot\" a second time"}},
      {"allowed_collisions", "compute_regions",
       scen(sc("ac3.yaml", replaced(S, allowed_, fifo_))), 3,
       {"robot.allowed_collisions", "a FIFO"}},
      {"srdf", "compute_regions",
       scen(sc("srdf1.yaml", replaced(S, "allowed_collisions: " + allowed_,
                                      "allowed_collisions: " + allowed_ + ", srdf: " + srdf_bad_link))),
       3, {"bad_link.srdf", "disable_collisions[1].link2", "a link of robot \"fetch\"", "'nope_link'"}},
      {"srdf", "compute_regions",
       scen(sc("srdf2.yaml", replaced(S, "allowed_collisions: " + allowed_,
                                      "allowed_collisions: " + allowed_ + ", srdf: " + srdf_malformed))),
       3, {"malformed.srdf", "malformed SRDF XML", "line"}},
      // --- session loader and perception (plan_session) ---
      {"session", "plan_session", ses("s_dup.yaml", T + "name: again\n"), 3,
       {"s_dup.yaml:", "\"name\" a second time"}},
      {"session", "plan_session", ses("s_key.yaml", "? [a]\n: 1\n" + T), 3,
       {"s_key.yaml:1:", "a sequence as key"}},
      {"session", "plan_session", ses("s_docs.yaml", T + "---\n" + T), 3,
       {"s_docs.yaml:", "a second document"}},
      {"session", "plan_session",
       ses("s_escape.yaml", replaced(T, "tray1/depth_0.png", "../../../../../../etc/passwd")), 3,
       {"s_escape.yaml", "recordings[0].depth_frames[0].image", "a file inside", "/etc/passwd"}},
      {"session", "plan_session",
       ses("s_abs.yaml", replaced(T, "tray1/tags.png", "/etc/passwd")), 3,
       {"s_abs.yaml", "recordings[0].tag_images[0].image", "allow_absolute_paths"}},
      {"session", "plan_session",
       ses("s_abs_allowed.yaml",
           "allow_absolute_paths: true\n" + replaced(T, "tray1/tags.png", "/dev/zero")),
       3, {"s_abs_allowed.yaml", "recordings[0].tag_images[0].image", "a character device"}},
      {"session", "plan_session",
       ses("s_zero.yaml", replaced(T, "tray1/depth_0.png", "tray1/zero.png")), 3,
       {"s_zero.yaml", "depth_frames[0].image", "which resolves to /dev/zero"}},
      {"session", "plan_session",
       ses("s_zero_allowed.yaml", "allow_absolute_paths: true\n" +
                                      replaced(T, "tray1/depth_0.png", "tray1/zero.png")),
       3, {"s_zero_allowed.yaml", "depth_frames[0].image", "a character device (through a link)"}},
      {"session", "plan_session",
       ses("s_fifo.yaml", replaced(T, "tray1/depth_0.png", "tray1/fifo.png")), 3,
       {"s_fifo.yaml", "depth_frames[0].image", "a FIFO"}},
      {"session", "plan_session", q(fifo_) + " --out " + q(out), 3, {fifo_, "a FIFO"}},
      {"session", "plan_session",
       ses("s_step.yaml", "database: {path: " + db_ + ", joint_step: 0.35}\n" + T), 3,
       {db_, "joint step", "0.35 rad (stated by", "s_step.yaml"}},
      {"session", "plan_session",
       ses("s_xyz.yaml", "database: {path: " + db_ + ", xyz_resolution: 0.1}\n" + T), 3,
       {db_, "xyz_resolution", "0.1 m (stated by", "0.6 m in the file"}},
      {"session", "plan_session",
       ses("s_step0.yaml", "database: {joint_step: 0}\n" + T), 3,
       {"s_step0.yaml", "database.joint_step", "[0.01, 3.14159] rad"}},
      {"session", "plan_session", ses("s_scale.yaml", replaced(T, "scale: 0.001", "scale: 0")), 3,
       {"s_scale.yaml", "depth_frames[0].scale"}},
      {"session", "plan_session", ses("s_sigma.yaml", T) + " --sigma -0.5", 3,
       {"--sigma", "[0, 10] m", "-0.5"}},
      {"session", "plan_session", ses("s_grid.yaml", T) + " --grid-step 1e-6", 3,
       {"--grid-step", "[0.001, 1] m"}},
      {"session", "plan_session",
       ses("s_dbfifo.yaml", "database: {path: " + fifo_ + "}\n" + T), 3, {fifo_, "a FIFO"}},
      // --- camera YAML (through a session) ---
      {"camera_yaml", "plan_session",
       ses("c_cx.yaml", with_db + replaced(T, "intrinsics: camera.yaml", "intrinsics: camera_cx.yaml")),
       3, {"camera_cx.yaml", "cx, cy: expected the principal point inside the image"}},
      {"camera_yaml", "plan_session",
       ses("c_dup.yaml", with_db + replaced(T, "intrinsics: camera.yaml", "intrinsics: camera_dup.yaml")),
       3, {"camera_dup.yaml:", "\"fx\" a second time"}},
      {"camera_yaml", "plan_session",
       ses("c_key.yaml", with_db + replaced(T, "intrinsics: camera.yaml", "intrinsics: camera_key.yaml")),
       3, {"camera_key.yaml:", "a sequence as key"}},
      {"camera_yaml", "plan_session",
       ses("c_matrix.yaml",
           with_db + replaced(T, "intrinsics: camera.yaml", "intrinsics: camera_matrix.yaml")),
       3, {"camera_matrix.yaml", "camera_matrix: expected a map"}},
      {"camera_yaml", "fit_cuboids",
       "--depth " + q(depth_ok) + " --intrinsics " + q(session_ + "/camera_cx.yaml"), 3,
       {"camera_cx.yaml", "cx, cy"}},
      {"camera_yaml", "fit_cuboids", "--depth " + q(depth_ok) + " --intrinsics " + q(fifo_), 3,
       {fifo_, "a FIFO"}},
      // --- depth and image readers ---
      {"depth", "plan_session",
       ses("d_npy.yaml", with_db + replaced(T, "tray1/depth_0.png", "tray1/huge.npy")), 3,
       {"huge.npy", "npy shape", "32767"}},
      {"depth", "plan_session",
       ses("d_png.yaml", with_db + replaced(T, "tray1/tags.png", "tray1/huge.png")), 3,
       {"huge.png", "PNG image size", "100000 x 100000"}},
      {"depth", "fit_cuboids", "--depth " + q(npy_17gb) + K, 3, {"huge.npy", "npy shape"}},
      {"depth", "fit_cuboids", "--depth " + q(npy_short) + K, 3,
       {"short.npy", "npy data", "1228800 bytes", "1000 bytes"}},
      {"depth", "fit_cuboids", "--depth " + q(png_huge) + K, 3, {"huge.png", "PNG image size"}},
      {"depth", "fit_cuboids", "--depth " + q(png_trunc) + K, 3, {"trunc.png", "PNG image"}},
      {"depth", "fit_cuboids", "--depth " + q(garbage) + K, 3,
       {"garbage.png", "image format", "a PNG, TIFF or JPEG file"}},
      {"depth", "fit_cuboids", "--depth /dev/zero" + K, 3, {"/dev/zero", "a character device"}},
      {"depth", "fit_cuboids", "--depth " + q(pcd_huge) + K, 3,
       {"huge.pcd", "WIDTH x HEIGHT", "100000 x 100000"}},
      {"depth", "fit_cuboids", "--depth " + q(pcd_4gb) + K, 3,
       {"uncompressed_4gb.pcd", "uncompressed size", "3686400 bytes", "4294967280"}},
      {"depth", "fit_cuboids", "--depth " + q(fifo_) + K, 3, {fifo_, "a FIFO"}},
      {"depth", "graspability_overlay",
       "--depth " + q(zero_link_) + " --intr " + q(intr) + " --out " + q(dir_ + "/o.png"), 3,
       {zero_link_, "a character device"}},
      // --- command-line values ---
      {"options", "fit_cuboids", "--depth " + q(depth_ok) + replaced(K, "319.5", "1e12"), 3,
       {"intrinsics", "cx, cy"}},
      {"options", "fit_cuboids", "--depth " + q(depth_ok) + replaced(K, "--width 640", "--width 0"),
       3, {"--width"}},
      {"options", "fit_cuboids", "--depth " + q(depth_ok) + replaced(K, "--fx 525", "--fx nan"), 3,
       {"--fx", "finite"}},
      {"options", "graspability_overlay",
       "--depth " + q(depth_ok) + " --intr " + q(intr_inf) + " --out " + q(dir_ + "/o.png"), 3,
       {"inf.intr", "_fx", "finite"}},
      {"options", "graspability_overlay",
       "--depth " + q(depth_ok) + " --intr " + q(intr_big) + " --out " + q(dir_ + "/o.png"), 3,
       {"big.intr", "_width"}},
      {"options", "graspability_overlay",
       "--depth " + q(depth_ok) + " --intr " + q(intr) + " --rotations 0 --out " + q(dir_ + "/o.png"),
       3, {"--rotations"}},
      {"options", "query_reachability",
       "--db " + q(db_) + " --urdf " + q(urdf_) + " --torso 0.38 --pose nan 0 0.9 0 0 0", 3,
       {"--pose", "finite"}},
      {"options", "build_reachability_db", "--urdf " + q(urdf_) + " --out " + q(out) + " --step 100",
       3, {"--step", "[0.01, 3.14159] rad", "100"}},
      {"options", "build_reachability_db", "--urdf " + q(urdf_) + " --out " + q(out) + " --step -1",
       3, {"--step"}},
      {"options", "build_reachability_db",
       "--urdf " + q(urdf_) + " --out " + q(out) + " --xyz-res 0", 3, {"--xyz-res"}},
      {"options", "build_reachability_db",
       "--urdf " + q(urdf_) + " --out " + q(out) + " --threads -1", 3, {"--threads"}},
      {"options", "build_reachability_db",
       "--urdf " + q(urdf_) + " --out " + q(out) + " --torso inf", 3, {"--torso", "finite"}},
      {"options", "build_reachability_db",
       "--urdf " + q(urdf_) + " --out " + q(out) + " --step abc", 3, {"--step"}},
      {"options", "compute_regions", scen(scenario_) + " --grid-step 1e-6", 3, {"--grid-step"}},
      {"options", "plan_scenario", scen(scenario_) + " --grid-step 0", 3, {"--grid-step"}},
      {"options", "plan_scenario", scen(scenario_) + " --sigma -0.5", 3, {"--sigma"}},
      {"options", "plan_scenario", scen(scenario_) + " --monte-carlo -1", 3, {"--monte-carlo"}},
      {"options", "plan_scenario", scen(scenario_) + " --repeat 0", 3, {"--repeat"}},
      {"options", "plan_scenario", scen(scenario_) + " --scheme best", 3, {"--scheme"}},
      {"options", "plan_scenario", scen(scenario_) + " --db-step 0.35", 3,
       {db_, "joint step", "stated by the command line"}},
      {"options", "tray_design", "--scenario " + q(scenario_) + " --step 0", 3, {"--step"}},
      {"options", "tray_design", "--scenario " + q(scenario_) + " --from nan", 3, {"--from"}},
      {"options", "tray_design", "--scenario " + q(scenario_) + " --from 1 --to 0.5", 2,
       {"--from <= --to"}},
      {"options", "random_schemes", scen(scenario_) + " --levels 0.5", 3, {"--levels"}},
      {"options", "random_schemes", scen(scenario_) + " --parts 0", 3, {"--parts"}},
      {"options", "record_session", "--scenario " + q(scenario_) + " --out " + q(out) + " --captures 0",
       3, {"--captures"}},
      {"options", "generate_allowed_collisions",
       "--urdf " + q(urdf_) + " --out " + q(dir_ + "/ac.yaml") + " --samples 0", 3, {"--samples"}},
      // --- database loader (query_reachability) ---
      {"database", "query_reachability",
       "--db " + q(fifo_) + " --urdf " + q(urdf_) + " --pose 0.7 0 0.9 0 0 0", 3, {fifo_, "a FIFO"}},
      {"database", "query_reachability",
       "--db /dev/zero --urdf " + q(urdf_) + " --pose 0.7 0 0.9 0 0 0", 3,
       {"/dev/zero", "a character device"}},
      {"database", "query_reachability",
       "--db " + q(dir_) + " --urdf " + q(urdf_) + " --pose 0.7 0 0.9 0 0 0", 3,
       {dir_, "a directory"}},
      {"database", "query_reachability",
       "--db " + q(file("trunc.bpdb", slurp(db_).substr(0, 500))) + " --urdf " + q(urdf_) +
           " --torso 0.38 --pose 0.7 0 0.9 0 0 0",
       3, {"trunc.bpdb", "truncated"}},
      {"database", "query_reachability",
       "--db " + q(forgedDb("reversed.bpdb",
                            [](std::string& b, size_t, size_t offsets, size_t, std::uint64_t v) {
                              auto* o = reinterpret_cast<std::uint64_t*>(b.data() + offsets);
                              std::reverse(o, o + v + 1);
                            })) +
           " --urdf " + q(urdf_) + " --torso 0.38 --pose 0.7 0 0.9 0 0 0",
       3, {"reversed.bpdb", "corrupt layout: offset of voxel 0"}},
      {"database", "query_reachability",
       "--db " + q(forgedDb("unsorted.bpdb",
                            [](std::string& b, size_t keys, size_t, size_t, std::uint64_t) {
                              auto* k = reinterpret_cast<std::uint64_t*>(b.data() + keys);
                              std::swap(k[0], k[1]);
                            })) +
           " --urdf " + q(urdf_) + " --torso 0.38 --pose 0.7 0 0.9 0 0 0",
       3, {"unsorted.bpdb", "keys sorted and unique"}},
      {"database", "query_reachability",
       "--db " + q(forgedDb("index.bpdb",
                            [](std::string& b, size_t, size_t, size_t configs, std::uint64_t) {
                              *reinterpret_cast<std::uint32_t*>(b.data() + configs) = 1u << 30;
                            })) +
           " --urdf " + q(urdf_) + " --torso 0.38 --pose 0.7 0 0.9 0 0 0",
       3, {"index.bpdb", "configuration 0: expected an index of the joint grid"}},
      {"database", "query_reachability",
       "--db " + q(forgedDb("step0.bpdb",
                            [](std::string& b, size_t, size_t, size_t, std::uint64_t) {
                              *reinterpret_cast<double*>(b.data() + 96 + 8) = 0.0;
                            })) +
           " --urdf " + q(urdf_) + " --torso 0.38 --pose 0.7 0 0.9 0 0 0",
       3, {"step0.bpdb", "joint 0 step"}},
      {"database", "query_reachability",
       "--db " + q(forgedDb("voxel_nan.bpdb",
                            [](std::string& b, size_t, size_t, size_t, std::uint64_t) {
                              *reinterpret_cast<double*>(b.data() + 24) = std::nan("");
                            })) +
           " --urdf " + q(urdf_) + " --torso 0.38 --pose 0.7 0 0.9 0 0 0",
       3, {"voxel_nan.bpdb", "voxel grid"}},
      {"database", "query_reachability",
       "--db " + q(db_) + " --urdf " + q(urdf_) + " --torso 0.2 --pose 0.7 0 0.9 0 0 0", 3,
       {db_, "built for another robot"}},
      // --- URDF loader ---
      {"urdf", "build_reachability_db", "--urdf " + q(fifo_) + " --out " + q(out), 3,
       {fifo_, "a FIFO"}},
      {"urdf", "build_reachability_db", "--urdf " + q(urdf_nan) + " --out " + q(out), 3,
       {"nan.urdf"}},
      {"urdf", "generate_allowed_collisions",
       "--urdf " + q(urdf_bad) + " --out " + q(dir_ + "/ac.yaml"), 3, {"bad.urdf", "URDF"}},
      {"urdf", "build_reachability_db", "--urdf " + q(urdf_deep) + " --out " + q(out), 3,
       {"deep.urdf", "XML nesting", "at most 64 levels"}},
      {"urdf", "query_reachability", "--db " + q(db_) + " --urdf /dev/zero --pose 0.7 0 0.9 0 0 0",
       3, {"/dev/zero", "a character device"}},
      // --- output targets (nothing is replaced that the run did not write) ---
      {"output", "plan_scenario",
       "--scenario " + q(scenario_) + " --db " + q(db_) + " --out " + q(foreign), 3,
       {foreign, "not a baseplan result", "notes.txt", "--force"}},
      {"output", "plan_scenario",
       "--scenario " + q(scenario_) + " --db " + q(db_) + " --out " + q(regular), 3,
       {regular, "a regular file", "--force"}},
      {"output", "plan_scenario",
       "--scenario " + q(scenario_) + " --db " + q(db_) + " --out " + q(scenario_) + " --force", 3,
       {scenario_, "an input of this run"}},
      {"output", "compute_regions",
       "--scenario " + q(scenario_) + " --db " + q(db_) + " --out " + q(dir_), 3,
       {dir_, "not a baseplan result", "--force"}},
      {"output", "compute_regions",
       "--scenario " + q(scenario_) + " --db " + q(db_) + " --out " + q(foreign), 3,
       {foreign, "--force"}},
      {"output", "plan_session", q(session_) + " --out " + q(session_), 3,
       {session_, "an input of this run"}},
      {"output", "plan_session", q(session_) + " --out " + q(session_) + " --force", 3,
       {session_, "an input of this run"}},
      {"output", "plan_session", q(session_) + " --out " + q(session_ + "/results"), 3,
       {session_ + "/results", "inside the input folder", "--force"}},
      {"output", "plan_session", q(session_) + " --out " + q(regular), 3,
       {regular, "a regular file"}},
      {"output", "plan_session", q(session_) + " --out " + q(fifo_), 3, {fifo_, "a FIFO"}},
      {"output", "record_session", "--scenario " + q(scenario_) + " --out " + q(foreign), 3,
       {foreign, "--force"}},
      {"output", "random_schemes",
       "--scenario " + q(scenario_) + " --db " + q(db_) + " --out " + q(foreign), 3,
       {foreign, "--force"}},
      {"output", "random_schemes", "--scenario " + q(scenario_) + " --db " + q(db_) + " --out " + q(regular),
       3, {regular, "a regular file"}},
      {"output", "build_reachability_db", "--urdf " + q(urdf_) + " --out " + q(regular), 3,
       {regular, "a file this tool did not write", "--force"}},
      {"output", "build_reachability_db", "--urdf " + q(urdf_) + " --out " + q(urdf_) + " --force",
       3, {urdf_, "an input of this run"}},
      {"output", "build_reachability_db", "--urdf " + q(urdf_) + " --out " + q(dir_), 3,
       {dir_, "a folder"}},
      {"output", "generate_allowed_collisions",
       "--urdf " + q(urdf_) + " --out " + q(not_ours_yaml), 3,
       {not_ours_yaml, "a file this tool did not write"}},
      {"output", "generate_allowed_collisions", "--urdf " + q(urdf_) + " --out " + q(urdf_), 3,
       {urdf_, "an input of this run"}},
      {"output", "graspability_overlay",
       "--depth " + q(depth_ok) + " --intr " + q(intr) + " --out " + q(regular), 3,
       {regular, "a file this tool did not write"}},
      {"output", "graspability_overlay",
       "--depth " + q(depth_ok) + " --intr " + q(intr) + " --out " + q(depth_ok) + " --force", 3,
       {depth_ok, "an input of this run"}},
  };

  // What the refused outputs must keep.
  const std::string foreign_before = slurp(foreign + "/notes.txt"), regular_before = slurp(regular);
  const std::string scenario_before = slurp(scenario_), urdf_before = slurp(urdf_);
  const std::string session_before = slurp(session_ + "/session.yaml");

  std::map<std::string, int> per_loader, failures;
  int crashes = 0, hangs = 0, accepted = 0;
  for (const Case& c : cases) {
    // 60 s per case: a hang is killed (exit 137) and counted.
    const auto t0 = std::chrono::steady_clock::now();
    const AppRun run = runApp("timeout -s KILL 60 " + app(c.tool) + " " + c.args);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (seconds > 2) std::cout << "slow case (" << seconds << " s): " << c.tool << " " << c.args.substr(0, 160) << "\n";
    ++per_loader[c.loader];
    const std::string what = c.loader + ": " + c.tool + " " + c.args;
    if (run.exit_code == 137) ++hangs;
    if (run.exit_code < 0 || run.exit_code == 1 || run.exit_code > 4) ++crashes;
    if (run.exit_code == 0) ++accepted;
    EXPECT_EQ(run.exit_code, c.exit_code) << what << "\n" << run.err;
    for (const std::string& m : c.mentions)
      EXPECT_NE(run.err.find(m), std::string::npos)
          << what << "\nstderr does not name \"" << m << "\":\n"
          << run.err;
    if (run.exit_code != c.exit_code) ++failures[c.loader];
  }
  EXPECT_FALSE(fs::exists(out)) << "a refused run wrote " << out;
  EXPECT_EQ(slurp(foreign + "/notes.txt"), foreign_before);
  EXPECT_EQ(slurp(regular), regular_before);
  EXPECT_EQ(slurp(scenario_), scenario_before);
  EXPECT_EQ(slurp(urdf_), urdf_before);
  EXPECT_EQ(slurp(session_ + "/session.yaml"), session_before);
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".baseplan-tmp-"), std::string::npos) << e.path();

  // The summary the closing note quotes.
  std::cout << "bad-input table: " << cases.size() << " cases\n";
  for (const auto& [loader, n] : per_loader)
    std::cout << "  " << loader << ": " << n << " cases, " << failures[loader]
              << " with another exit code\n";
  std::cout << "  crashes (exit 1, >4 or a signal): " << crashes << ", hangs: " << hangs
            << ", silent acceptances (exit 0): " << accepted << "\n";
  EXPECT_EQ(crashes, 0);
  EXPECT_EQ(hangs, 0);
  EXPECT_EQ(accepted, 0);
}

}  // namespace
}  // namespace baseplan::test
