// Fuzz harness: the allowed-collision YAML reader (scene/allowed_collisions.h) on arbitrary text,
// link names checked against Fetch.
#include "baseplan/common/error.h"
#include "baseplan/robot/robot_model.h"
#include "baseplan/scene/allowed_collisions.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto model = baseplan::robot::RobotModel::fromUrdfFile(
      baseplan::fuzz::sourcePath("data/robots/fetch/fetch.urdf"));
  try {
    const auto list = baseplan::scene::AllowedCollisions::parse(baseplan::fuzz::text(data, size),
                                                                *model, "allowed_collisions.yaml");
    (void)list.allowed("a", "b");
  } catch (const baseplan::InputError&) {
  }
  return 0;
}
