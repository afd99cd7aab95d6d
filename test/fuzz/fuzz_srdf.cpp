// Fuzz harness: the SRDF reader (scene/srdf.h, TinyXML through tinyXmlInput) on arbitrary text,
// link names checked against Fetch.
#include "baseplan/common/error.h"
#include "baseplan/robot/robot_model.h"
#include "baseplan/scene/srdf.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto model = baseplan::robot::RobotModel::fromUrdfFile(
      baseplan::fuzz::sourcePath("data/robots/fetch/fetch.urdf"));
  try {
    const auto list = baseplan::scene::parseSrdfAllowedCollisions(baseplan::fuzz::text(data, size),
                                                                  *model, "robot.srdf");
    (void)list.allowed("base_link", "torso_lift_link");
  } catch (const baseplan::InputError&) {
  }
  return 0;
}
