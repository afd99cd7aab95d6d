#pragma once
// Expected execution time of a plan (StopObjective::kExpectedTime, stop_selection.h):
//
//     T = route_length / base_speed  +  sum over stops k of ( stop_overhead + (1 - P_k) recovery_time )
//
// route_length [m] start -> stops -> goal; P_k the stop's success probability under base
// positioning error (success_probability.h); stop_overhead the fixed cost of one base stop (the
// paper measured 17 s saved per base movement removed: localising, approaching, settling);
// recovery_time what a failed arrival costs (re-localise and re-approach), counted once per
// failure, i.e. the recovery is assumed to succeed. Units: s, m, m/s.

#include <string>
#include <vector>

namespace baseplan::plan {

struct ExpectedTimeOptions {
  double base_speed = 0.5;  ///< mean travel speed of the base [m/s] (own choice: Fetch's top
                            ///< speed is 1.0 m/s; 0.5 m/s allows for acceleration and turns)
  double stop_overhead = 17.0;  ///< fixed time per stop [s] (the paper's 17 s per base movement)
  double recovery_time = 30.0;  ///< time lost by a failed arrival [s] (own choice: one
                                ///< re-localisation and a second approach)

  std::string validate() const;
};

struct ExpectedTime {
  double travel_s = 0.0;    ///< route_length / base_speed
  double stops_s = 0.0;     ///< number of stops * stop_overhead
  double recovery_s = 0.0;  ///< sum of (1 - P_k) * recovery_time
  double total() const { return travel_s + stops_s + recovery_s; }
};

/// T of a plan with this route length [m] and these stop success probabilities (each in [0, 1]).
ExpectedTime expectedTime(double route_length, const std::vector<double>& stop_success,
                          const ExpectedTimeOptions& options);

/// One stop's share of T without travel: stop_overhead + (1 - p) recovery_time [s].
double stopTime(double p, const ExpectedTimeOptions& options);

}  // namespace baseplan::plan
