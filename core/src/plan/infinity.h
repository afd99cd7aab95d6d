#pragma once
// +infinity as the plan module's sources write it: an unreachable cost or distance (private to
// core/src/plan).

#include <limits>

namespace baseplan::plan {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace baseplan::plan
