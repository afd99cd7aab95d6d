// record_session: makes a session folder (io/session.h format) from a scenario with the synthetic
// renderer: tag images, depth frames, intrinsics, camera poses and ground truth. Parsing and
// printing only; the work is perception::recordSession.
//
// A summary on stderr; on stdout one JSON line (folder, counts, bytes). Exit codes: cli/cli.h.

#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "baseplan/common/error.h"
#include "baseplan/perception/session_recorder.h"
#include "baseplan/scene/scenario_loader.h"
#include "cli/cli.h"

int main(int argc, char** argv) {
  CLI::App app{"Renders a synthetic session (tag images, depth frames) from a scenario.",
               "record_session"};
  std::string scenario_path, out, random_list;
  baseplan::perception::SessionRecorderOptions opt;
  app.add_option("--scenario", scenario_path, "scenario YAML")->required();
  app.add_option("--out", out,
                 "session folder to write: new, empty or a previous session written by "
                 "record_session (replaced atomically when done)")
      ->required();
  app.add_option("--random", random_list, "comma-separated tray ids recorded as random bins");
  app.add_option("--captures", opt.captures, "depth captures per random bin (each a new pile)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  app.add_option("--seed", opt.seed, "seed of piles and noise")->capture_default_str();
  app.add_option("--parts", opt.pile.part_count, "parts per random pile")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--name", opt.name, "session name (default: the folder name)");
  baseplan::cli::addForceFlag(app, opt.overwrite);
  bool quiet = false;
  baseplan::cli::addQuietFlag(app, quiet);
  baseplan::cli::setExample(app,
                            "record_session --scenario data/sessions/demo_random/scenario.yaml "
                            "--random bin1,bin2,bin3 --out /tmp/my_session");
  return baseplan::cli::run(app, argc, argv, [&] {
    std::stringstream ss(random_list);
    for (std::string id; std::getline(ss, id, ',');)
      if (!id.empty()) opt.random_trays.push_back(id);
    const baseplan::scene::Scenario scenario = baseplan::scene::loadScenario(scenario_path);
    const auto r = baseplan::perception::recordSession(scenario, out, opt);
    if (!quiet)
      std::cerr << "record_session: " << r.folder << "\n  trays: " << r.trays
                << "\n  tag images: " << r.tag_images << "\n  depth frames: " << r.depth_frames
                << "\n  pile parts: " << r.pile_parts << "\n  size: " << r.bytes / 1024
                << " KiB\n";
    const nlohmann::json line = {{"folder", r.folder},         {"trays", r.trays},
                                 {"tag_images", r.tag_images}, {"depth_frames", r.depth_frames},
                                 {"pile_parts", r.pile_parts}, {"bytes", r.bytes}};
    std::cout << line.dump() << std::endl;
    return 0;
  });
}
