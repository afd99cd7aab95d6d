// generate_allowed_collisions --urdf FILE (--out FILE | --srdf-out FILE) [--robot FILE] [--torso H]
//                             [--samples N] [--seed S]
// Writes the robot's allowed-collision list (adjacent links, links colliding in the default pose,
// links colliding in every random sample) as YAML (--out) and/or as an SRDF's disable_collisions
// (--srdf-out, scene/srdf.h). The robot (arm chain, held joints) comes from
// --robot, else robot.yaml beside the URDF, else Fetch's names (cli::loadRobotWithTorso). Parsing
// and printing only.
#include <iostream>

#include "baseplan/common/error.h"
#include "baseplan/common/atomic_file.h"
#include "baseplan/robot/robot_model.h"
#include "baseplan/scene/allowed_collisions.h"
#include "baseplan/scene/srdf.h"
#include "cli/cli.h"

int main(int argc, char** argv) {
  CLI::App app{"Generate the allowed-collision list of a robot (MoveIt setup assistant style)",
               "generate_allowed_collisions"};
  std::string urdf, out, srdf_out, robot_description;
  double torso = 0.0;
  baseplan::scene::AllowedCollisionOptions options;
  bool force = false;
  app.add_option("--urdf", urdf, "robot URDF")->required();
  app.add_option("--robot", robot_description,
                 "robot description YAML (default: robot.yaml beside the URDF, else Fetch's names)");
  app.add_option("--torso", torso, "value of the robot's torso_joint [m]")
      ->capture_default_str()
      ->check(baseplan::cli::kFinite);
  app.add_option("--out", out, "output YAML: new, or a list this tool generated (replaced)");
  app.add_option("--srdf-out", srdf_out,
                 "output SRDF (disable_collisions): new, or an SRDF this tool generated (replaced)");
  baseplan::cli::addForceFlag(app, force);
  app.add_option("--samples", options.samples, "random configurations for 'always'")
      ->check(CLI::Range(1, 10000000));
  app.add_option("--seed", options.seed, "random seed");
  bool quiet = false;  // the tool prints nothing on stderr but errors; accepted as everywhere
  baseplan::cli::addQuietFlag(app, quiet);
  baseplan::cli::setExample(app,
                            "generate_allowed_collisions --urdf data/robots/fetch/fetch.urdf "
                            "--out /tmp/allowed_collisions.yaml");
  return baseplan::cli::run(app, argc, argv, [&] {
    baseplan::OutputOptions output;
    output.force = force;
    output.inputs = {urdf};
    if (!robot_description.empty()) output.inputs.push_back(robot_description);
    if (out.empty() && srdf_out.empty())
      throw baseplan::InputError::field("generate_allowed_collisions", "--out/--srdf-out",
                                        "at least one output file", "none");
    if (!out.empty())
      baseplan::checkOutputFile(out, output, baseplan::scene::AllowedCollisions::isGeneratedFile);
    if (!srdf_out.empty())
      baseplan::checkOutputFile(srdf_out, output, baseplan::scene::isGeneratedSrdf);
    const auto model = baseplan::cli::loadRobotWithTorso(urdf, torso, robot_description);
    const auto list = baseplan::scene::generateAllowedCollisions(*model, options);
    if (!out.empty()) list.save(out, model->name());
    if (!srdf_out.empty()) baseplan::scene::saveSrdf(srdf_out, list, model->name());
    int adjacent = 0, def = 0, always = 0;
    for (const auto& p : list.pairs)
      (p.reason == "adjacent" ? adjacent : p.reason == "default" ? def : always)++;
    std::cout << "{\"pairs\": " << list.pairs.size() << ", \"adjacent\": " << adjacent
              << ", \"default\": " << def << ", \"always\": " << always << "}\n";
    return 0;
  });
}
