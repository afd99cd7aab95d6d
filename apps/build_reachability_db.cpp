// build_reachability_db: samples the arm's joint grid and writes the reachability database.
// Prints progress on stderr and, last on stdout, one JSON line with poses, voxels, bytes, seconds
// and peak_rss_mb.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "baseplan/common/error.h"
#include "baseplan/common/atomic_file.h"
#include "cli/cli.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/robot/robot_model.h"

namespace {

double peakRssMb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return -1.0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Builds the reachability database: uniform samples of the arm joints, each configuration "
      "binned by the 6D voxel (x y z roll pitch yaw, base_link frame) of its gripper pose.",
      "build_reachability_db"};
  std::string urdf, out, robot_description;
  double step = 0.35, xyz = 0.1, rpy = 0.26, torso = 0.0;
  int threads = 0;
  bool quiet = false, force = false;
  app.add_option("--urdf", urdf,
                 "robot URDF (default: the urdf: key of --robot; given, it overrides that key)");
  app.add_option("--robot", robot_description,
                 "robot description YAML (root/tip links, arm and held joints; default: robot.yaml "
                 "beside the URDF, else Fetch's names)");
  app.add_option("--out", out,
                 "database file to write (atomically): new, or a previous database (replaced)")
      ->required();
  baseplan::cli::addForceFlag(app, force);
  // The same names as the other tools' in-memory database options (cli::addDatabaseOptions); the
  // older --step/--xyz-res/--rpy-res still work.
  app.add_option("--db-step,--step", step, "joint sampling step [rad] (alias: --step)")
      ->capture_default_str()
      ->check(baseplan::cli::finiteIn(0.01, M_PI, " rad", " (--step is an alias of --db-step)"));
  app.add_option("--db-xyz,--xyz-res", xyz, "voxel size along x, y, z [m] (alias: --xyz-res)")
      ->capture_default_str()
      ->check(baseplan::cli::finiteIn(0.005, 1.0, " m", " (--xyz-res is an alias of --db-xyz)"));
  app.add_option("--db-rpy,--rpy-res", rpy,
                 "voxel size in roll, pitch, yaw [rad] (alias: --rpy-res)")
      ->capture_default_str()
      ->check(baseplan::cli::finiteIn(0.01, M_PI, " rad", " (--rpy-res is an alias of --db-rpy)"));
  app.add_option("--torso", torso, "fixed torso_lift_joint height [m]")
      ->capture_default_str()
      ->check(baseplan::cli::kFinite);
  app.add_option("--threads", threads, "worker threads (0: all cores)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1024));
  baseplan::cli::addQuietFlag(app, quiet);
  baseplan::cli::setExample(app,
                            "build_reachability_db --urdf data/robots/fetch/fetch.urdf --db-step "
                            "0.6 --db-xyz 0.2 --db-rpy 0.5 --out /tmp/fetch.bpdb");
  return baseplan::cli::run(app, argc, argv, [&] {
    baseplan::OutputOptions output;  // checked before the build (which takes minutes)
    output.force = force;
    const auto [urdf_file, urdf_from] = baseplan::cli::robotUrdf(urdf, robot_description);
    output.inputs = {urdf_file};
    if (!robot_description.empty()) output.inputs.push_back(robot_description);
    baseplan::checkOutputFile(out, output, baseplan::reach::ReachabilityDb::isDatabaseFile);
    const auto model = baseplan::cli::loadRobotWithTorso(urdf_file, torso, robot_description);
    if (!quiet) std::cerr << "URDF: " << urdf_file << " (from " << urdf_from << ")\n";

    baseplan::reach::DbBuildOptions options;
    options.joint_step = step;
    options.voxels.xyz_resolution = xyz;
    options.voxels.rpy_resolution = rpy;
    options.threads = threads;
    const auto grid = baseplan::reach::JointGrid::forModel(*model, step);
    int last_percent = -1;  // outlives the progress callback that captures it
    if (!quiet) {
      std::cerr << "sampling " << grid.size() << " configurations (samples per joint:";
      for (int c : grid.count) std::cerr << ' ' << c;
      std::cerr << ")\n";
      options.progress = [&last_percent](double fraction, const char* stage) {
        const int percent = static_cast<int>(fraction * 100);
        if (percent / 5 != last_percent / 5) {
          std::cerr << "\r  " << percent << "% " << stage << "          " << std::flush;
          last_percent = percent;
        }
      };
    }
    baseplan::reach::DbBuildSummary summary;
    const auto db = baseplan::reach::ReachabilityDb::build(model, options, &summary);
    if (!quiet) std::cerr << "\nwriting " << out << "\n";
    baseplan::checkOutputFile(out, output, baseplan::reach::ReachabilityDb::isDatabaseFile);
    db->save(out);
    nlohmann::json line = {{"poses", summary.poses},     {"voxels", summary.voxels},
                           {"bytes", db->fileBytes()},   {"seconds", summary.seconds},
                           {"peak_rss_mb", peakRssMb()}, {"out", out}};
    std::cout << line.dump() << std::endl;
    return 0;
  });
}
