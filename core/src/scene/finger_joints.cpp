#include "baseplan/scene/finger_joints.h"

#include <algorithm>

#include "baseplan/common/error.h"

namespace baseplan::scene {
int rigidAnchor(const robot::RobotModel& model, int link) {
  for (;;) {
    const int j = model.links()[link].parent_joint;
    if (j < 0 || model.joints()[j].type != robot::JointType::kFixed) return link;
    link = model.joints()[j].parent_link;
  }
}

std::vector<int> resolveFingerJoints(const robot::RobotModel& model,
                                     const std::optional<std::vector<std::string>>& names) {
  std::vector<int> out;
  const auto& joints = model.joints();
  if (!names) {
    for (int j = 0; j < static_cast<int>(joints.size()); ++j)
      if (joints[j].type == robot::JointType::kPrismatic &&
          joints[j].parent_link == model.tipLink())
        out.push_back(j);
    return out;
  }
  const auto& path = model.chainPath();
  for (size_t i = 0; i < names->size(); ++i) {
    const std::string& name = (*names)[i];
    const std::string field = "finger_joints[" + std::to_string(i) + "]";
    const int j = model.jointIndex(name);
    if (j < 0) throw InputError(field + ": expected a joint of the URDF, got '" + name + "'");
    const robot::Joint& J = joints[j];
    if (J.type != robot::JointType::kPrismatic)
      throw InputError(field + ": expected a prismatic (movable, sliding) joint, got '" + name +
                       "', a " +
                       (J.type == robot::JointType::kFixed ? "fixed" : "revolute or continuous") +
                       " joint");
    if (std::find(path.begin(), path.end(), j) != path.end())
      throw InputError(field +
                       ": expected a joint off the root->tip chain (not an arm or held joint), "
                       "got '" + name + "'");
    if (rigidAnchor(model, J.parent_link) != rigidAnchor(model, model.tipLink()))
      throw InputError(field + ": expected a joint that moves with the tool (below the arm's last "
                               "joint), got '" + name + "'");
    out.push_back(j);
  }
  return out;
}

}  // namespace baseplan::scene
