// generate_allowed_collisions --urdf FILE --out FILE [--samples N] [--seed S]
// Writes the robot's allowed-collision list (adjacent links, links colliding in the default pose,
// links colliding in every random sample) as YAML. Parsing and printing only.
#include <iostream>

#include "baseplan/common/error.h"
#include "baseplan/common/atomic_file.h"
#include "baseplan/robot/robot_model.h"
#include "baseplan/scene/allowed_collisions.h"
#include "cli/cli.h"

int main(int argc, char** argv) {
  CLI::App app{"Generate the allowed-collision list of a robot (MoveIt setup assistant style)",
               "generate_allowed_collisions"};
  std::string urdf, out;
  baseplan::scene::AllowedCollisionOptions options;
  bool force = false;
  app.add_option("--urdf", urdf, "robot URDF")->required();
  app.add_option("--out", out, "output YAML: new, or a list this tool generated (replaced)")
      ->required();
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
    baseplan::checkOutputFile(out, output, baseplan::scene::AllowedCollisions::isGeneratedFile);
    auto model = baseplan::robot::RobotModel::fromUrdfFile(urdf);
    const auto list = baseplan::scene::generateAllowedCollisions(*model, options);
    list.save(out, model->name());
    int adjacent = 0, def = 0, always = 0;
    for (const auto& p : list.pairs)
      (p.reason == "adjacent" ? adjacent : p.reason == "default" ? def : always)++;
    std::cout << "{\"pairs\": " << list.pairs.size() << ", \"adjacent\": " << adjacent
              << ", \"default\": " << def << ", \"always\": " << always << "}\n";
    return 0;
  });
}
