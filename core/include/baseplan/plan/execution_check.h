#pragma once
// Monte Carlo check of a plan under base positioning error (a check the paper did not make).
//
// Error model: the arrived base position is the planned one plus an isotropic 2D Gaussian error
// with per-axis standard deviation s, so the deviation |e| is Rayleigh distributed with mean
// s * sqrt(pi/2). The paper's σ̄ is the average deviation, hence s = sigma / sqrt(pi/2)
// (sigma = 0.10 m -> s = 0.0798 m). P(|e| <= R) = 1 - exp(-R^2 / (2 s^2)). Optional yaw error:
// Gaussian with std yaw_std [rad] added to every tray's yaw at the stop (default 0).
//
// For every trial and every stop one error is drawn; the stop succeeds when the predicate holds at
// the arrived position for every (tray, object) assigned to the stop; a trial succeeds when every
// stop does. The same errors are applied at the stop's planned position (PlanStop::position), its
// inscribed-circle centre, its naive stop (the intersection's centroid, snapped into the region)
// and its argmax of the modelled success probability (PlanStop::max_position), so the comparison is
// paired; positions that coincide are tested once. The model's P (success_probability.h, without
// yaw error) is what these fractions estimate when the stop's region is the AND of exactly the
// objects assigned to it (ALL, updateT). Under updateR a round's region holds every object still in
// the tray while the stop picks the round's object only, so there P is a lower bound of these
// fractions (paper_row9, updateR, 1000 trials: a round-0 stop with P 0.896 succeeded 0.983).

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "baseplan/plan/plan.h"

namespace baseplan::plan {

/// True when the robot, with its base at p_MapBase and yaw [rad], can grasp object object_index of
/// tray tray_id (the region code provides the real off-grid test).
using GraspablePredicate = std::function<bool(const Eigen::Vector2d& p_MapBase, double yaw,
                                              int tray_id, int object_index)>;

struct ExecutionCheckOptions {
  double sigma = 0.10;   ///< mean positioning deviation [m]
  double yaw_std = 0.0;  ///< [rad]
  int trials = 1000;
  std::uint64_t seed = 1;

  std::string validate() const;
  /// Per-axis standard deviation s = sigma / sqrt(pi/2) [m].
  double axisStd() const;
};

struct StopExecution {
  double success = 0.0;         ///< fraction of trials in which the stop at position succeeds
  double success_centre = 0.0;  ///< same at the inscribed centre
  double success_naive = 0.0;   ///< same at the naive stop (centroid)
  double success_max = 0.0;     ///< same at the argmax of the modelled P
  bool ok_without_error = false;         ///< the predicate holds at the planned position itself
  bool centre_ok_without_error = false;  ///< ... at the inscribed centre
  bool naive_ok_without_error = false;   ///< ... at the naive stop
  bool max_ok_without_error = false;     ///< ... at the argmax
};

struct ExecutionCheck {
  std::vector<StopExecution> stops;  ///< as Plan::stops
  double plan_success = 0.0;         ///< fraction of trials where every stop succeeds (positions)
  double plan_success_centre = 0.0;  ///< same with every stop at its inscribed centre
  double plan_success_naive = 0.0;   ///< ... at its naive stop
  double plan_success_max = 0.0;     ///< ... at its argmax
  double axis_std = 0.0;  ///< [m]
  double yaw_std = 0.0;   ///< [rad]
  int trials = 0;
};

/// Runs the check. A stop with no objects listed for a tray is checked with object_index -1 for
/// that tray (meaning "the tray's targets as a whole"). Throws InputError on bad options or an
/// empty predicate.
ExecutionCheck checkExecution(const Plan& plan, const GraspablePredicate& graspable,
                              const ExecutionCheckOptions& options = {});

}  // namespace baseplan::plan
