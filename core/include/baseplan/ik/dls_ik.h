#pragma once
// Fast exact IK from a nearby seed: damped least squares (Levenberg-Marquardt on the 6D tip
// residual) with joint limits, written out with Eigen and no solver library.
//
// The same problem as ik::refineIk (ik_refine.h):
//     minimise  1/2 |p(q) - p_target|^2 + 1/2 w^2 |log(R_target^T R(q))|^2
// over the arm values q, with the same residual and analytic Jacobian (ik::refineResidual). Each
// step is the minimum-norm damped step dq = -J^T (J J^T + lambda I)^-1 r, so the solution stays
// close to the seed — the right behaviour for continuation, where the seed is the solution found
// for a neighbouring base cell 2 cm away and two or three steps suffice. Bounded joints are
// projected into [lower, upper]; a joint resting on a bound whose step points outwards is frozen
// for that step (an active set), so the remaining joints keep moving. Continuous joints are
// wrapped into [-pi, pi).
//
// Why beside refineIk: region computation refines hundreds of thousands of candidates; a Ceres
// problem per candidate costs far more than the few Jacobians the answer needs. refineIk stays the
// independent reference (tests and the region agreement check compare the two).
//
// Frames: root frame of the chain (base_link). Units m, rad. Thread-safe (no state).

#include <Eigen/Geometry>
#include <string>

#include "baseplan/robot/arm_chain.h"
#include "baseplan/ik/ceres_refine.h"

namespace baseplan::ik {

struct DlsOptions {
  double orientation_weight = 0.5;      ///< w above [m/rad]
  double position_tolerance = 5e-4;     ///< converged when |p(q) - p_target| <= this [m] ...
  double orientation_tolerance = 5e-3;  ///< ... and the rotation error angle <= this [rad]
  int max_iterations = 30;              ///< Jacobian evaluations at most
  double initial_damping = 1e-4;        ///< lambda at the start [m^2]
  double max_step = 0.5;                ///< largest change of one joint per step [rad or m]

  /// Empty when valid (positive weights, tolerances and step, max_iterations >= 1).
  std::string validate() const;
};

/// Solves from q_seed (size chain.dof(); bounded joints outside their limits are clamped in
/// first). Result as refineIk's: status kConverged when both tolerances hold at the returned q
/// (within limits, continuous joints in [-pi, pi)); solves = 1. Invalid options throw InputError;
/// a seed of the wrong size or non-finite input gives kInvalidInput.
RefineResult solveDls(const robot::ArmChain& chain, const Eigen::Isometry3d& X_RootTarget,
                      const Eigen::VectorXd& q_seed, const DlsOptions& options = {});

}  // namespace baseplan::ik
