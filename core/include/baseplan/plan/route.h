#pragma once
// Visiting order of the stops: the shortest open path start -> every stop once -> goal (paper V-E).
//
// Exact by Held-Karp dynamic programming over subsets (O(2^n n^2) time, 2^n n doubles + bytes of
// memory) up to `exact_max_stops` stops; beyond, a seeded heuristic: nearest-neighbour start, then
// local search with 2-opt (segment reversal) and Or-opt (moving a block of 1-3 stops), iterated
// from random double-bridge perturbations of the best tour (iterated local search) for
// `restarts` rounds. Distances come as a matrix (see distance.h); they need not be metric or
// symmetric. Up to 3 stops are always solved exactly, whatever the method.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace baseplan::plan {

struct RouteOptions {
  enum class Method { kAuto, kExact, kHeuristic };
  Method method = Method::kAuto;  ///< kAuto: exact when stops <= exact_max_stops
  int exact_max_stops = 16;  ///< Held-Karp limit for kAuto (16: 1M states, 8 MB); kExact allows up
                             ///< to 20 (2^20 x 20 states, 190 MB)
  int restarts = 200;        ///< perturbation rounds of the heuristic
  std::uint64_t seed = 1;    ///< heuristic's random perturbations

  std::string validate() const;
};

struct Route {
  enum class Status { kOk, kUnreachable };  ///< kUnreachable: every order has an infinite leg
  Status status = Status::kOk;
  std::string message;
  std::vector<int> order;  ///< stop indices 0..n-1 in visiting order
  double length = 0.0;     ///< [m], start -> stops -> goal
  bool exact = false;      ///< true when Held-Karp produced it (then it is optimal)
};
/// The status as a snake_case word (for JSON and logs).
const char* toString(Route::Status status);

/// `d` is (n+2) x (n+2): row/column 0 = start, 1..n = stops 0..n-1, n+1 = goal. Throws
/// InputError on a non-square matrix, NaN or negative entries, or kExact beyond 20 stops.
Route orderStops(const Eigen::MatrixXd& d, const RouteOptions& options = {});

/// Length of start -> order -> goal in `d` (same layout).
double routeLength(const Eigen::MatrixXd& d, const std::vector<int>& order);

}  // namespace baseplan::plan
