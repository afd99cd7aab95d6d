#pragma once
// The robot model a solver is built on (private to core/src/ik).

#include <memory>

#include "baseplan/common/error.h"
#include "baseplan/robot/robot_model.h"

namespace baseplan::ik {

/// *model; throws InputError::field(solver, "model", "a robot model", "null") for a null pointer.
inline const robot::RobotModel& requiredModel(
    const std::shared_ptr<const robot::RobotModel>& model, const char* solver) {
  if (!model) throw InputError::field(solver, "model", "a robot model", "null");
  return *model;
}

}  // namespace baseplan::ik
