// Fuzz harness: the URDF loader (robot/robot_model.h, urdfdom underneath) on arbitrary text, with the
// options the tools use (root base_link, tip gripper_link, the torso held at 0.38 m).
#include "baseplan/common/error.h"
#include "baseplan/robot/robot_model.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const baseplan::robot::RobotModelOptions options = [] {
    baseplan::robot::RobotModelOptions o;
    o.fixed_joint_values["torso_lift_joint"] = 0.38;
    return o;
  }();
  try {
    const auto model =
        baseplan::robot::RobotModel::fromUrdfString(baseplan::fuzz::text(data, size), options,
                                                    "fuzz.urdf");
    (void)model->armLower();
  } catch (const baseplan::InputError&) {
  }
  return 0;
}
