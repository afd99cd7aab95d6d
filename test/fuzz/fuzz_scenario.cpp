// Fuzz harness: the scenario loader (scene/scenario_loader.h) on arbitrary YAML text, relative paths
// resolved against data/scenarios (so the seeds' URDF and allowed-collision files are found).
#include "baseplan/common/error.h"
#include "baseplan/scene/scenario_loader.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string dir = baseplan::fuzz::sourcePath("data/scenarios");
  try {
    const baseplan::scene::Scenario s =
        baseplan::scene::loadScenarioFromString(baseplan::fuzz::text(data, size), dir, "fuzz.yaml");
    (void)s.targetTrayIndices();
  } catch (const baseplan::InputError&) {
  }
  return 0;
}
