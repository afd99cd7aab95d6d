#include "baseplan/plan/expected_time.h"

#include <cmath>

namespace baseplan::plan {

std::string ExpectedTimeOptions::validate() const {
  if (!(base_speed > 0) || !std::isfinite(base_speed))
    return "base_speed: expected a positive speed [m/s], got " + std::to_string(base_speed);
  if (!(stop_overhead >= 0) || !std::isfinite(stop_overhead))
    return "stop_overhead: expected a non-negative time [s], got " + std::to_string(stop_overhead);
  if (!(recovery_time >= 0) || !std::isfinite(recovery_time))
    return "recovery_time: expected a non-negative time [s], got " + std::to_string(recovery_time);
  return {};
}

double stopTime(double p, const ExpectedTimeOptions& o) {
  return o.stop_overhead + (1.0 - p) * o.recovery_time;
}

ExpectedTime expectedTime(double route_length, const std::vector<double>& stop_success,
                          const ExpectedTimeOptions& o) {
  ExpectedTime t;
  t.travel_s = route_length / o.base_speed;
  t.stops_s = o.stop_overhead * static_cast<double>(stop_success.size());
  for (double p : stop_success) t.recovery_s += (1.0 - p) * o.recovery_time;
  return t;
}

}  // namespace baseplan::plan
