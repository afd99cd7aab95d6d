#pragma once
// Exact IK refinement of an approximate configuration (e.g. one from the reachability database
// voxel of the target) with Ceres, as the paper's footnote suggests.
//
// Problem: minimise over arm values q (size RobotModel::armDof())
//     1/2 |p(q) - p_target|^2 + 1/2 w^2 |log(R_target^T R(q))|^2
// where (R(q), p(q)) = X_RootTip(q), the tip pose in the model's root frame (base_link), log the
// rotation vector [rad] and w = RefineOptions::orientation_weight [m/rad]. Levenberg-Marquardt with
// the analytic Jacobian (geometric tip Jacobian mapped through the inverse left Jacobian of SO(3)).
// Bounded joints are kept inside [lower, upper] by Ceres parameter bounds; continuous joints are
// free during the solve and wrapped into [-pi, pi) afterwards. When the seed's nearest solution
// lies beyond a limit the bounded solve stalls; RefineOptions::limit_retry then walks the redundant
// arm back inside the limits (see there).

#include <Eigen/Geometry>
#include <string>

#include "baseplan/robot/arm_chain.h"
#include "baseplan/robot/robot_model.h"

namespace baseplan::ik {

struct RefineOptions {
  /// w above [m/rad]: how much 1 rad of orientation error weighs against 1 m of position error.
  double orientation_weight = 0.5;
  /// Converged when |p(q) - p_target| <= position_tolerance [m] ...
  double position_tolerance = 1e-6;
  /// ... and the rotation angle of R_target^T R(q) <= orientation_tolerance [rad].
  double orientation_tolerance = 1e-5;
  /// Maximum Levenberg-Marquardt iterations.
  int max_iterations = 50;
  /// When the bounded solve fails (typically: the seed's nearest solution lies beyond a joint
  /// limit), retry from the seed without bounds but with the limit violations as residuals weighted
  /// by limit_penalty_weight [m/rad] (the redundant arm slides along its self-motion back inside
  /// the limits), then polish within the bounds. The better of the two results is returned.
  bool limit_retry = true;
  double limit_penalty_weight = 1.0;

  /// Empty when valid (positive weights and tolerances, max_iterations >= 1).
  std::string validate() const;
};

enum class RefineStatus {
  /// Both errors within tolerance; q within limits.
  kConverged,
  /// The solver stopped above tolerance (local minimum, joint limit, iteration cap).
  kNotConverged,
  /// Seed of the wrong size or not finite, or target not finite; q = seed, errors infinite.
  kInvalidInput,
};

const char* toString(RefineStatus status);

struct RefineResult {
  RefineStatus status = RefineStatus::kInvalidInput;
  Eigen::VectorXd q;            ///< final arm values, within limits, continuous joints in [-pi, pi)
  double position_error = 0.0;  ///< |p(q) - p_target| [m]
  double orientation_error = 0.0;  ///< angle of R_target^T R(q) [rad], in [0, pi]
  int iterations = 0;              ///< Levenberg-Marquardt iterations run (all solves)
  int solves = 0;                  ///< Ceres solves run: 1, or 3 with the limit retry
  std::string message;             ///< why it stopped (Ceres' message, or what input was wrong)
  bool converged() const { return status == RefineStatus::kConverged; }
};

/// Refines q_seed (arm values, size model.armDof(); bounded joints outside their limits are clamped
/// in first) so that the tip reaches X_RootTarget (tip pose in the root frame). Invalid options
/// throw InputError; invalid per-query data (seed size, non-finite numbers) give status
/// kInvalidInput, so that callers looping over many candidates need no try/catch. Thread-safe;
/// builds the chain each call — prefer the ArmChain overload in loops.
RefineResult refineIk(const robot::RobotModel& model, const Eigen::Isometry3d& X_RootTarget,
                      const Eigen::VectorXd& q_seed, const RefineOptions& options = {});

/// Same with a prebuilt chain (ArmChain(model)).
RefineResult refineIk(const robot::ArmChain& chain, const Eigen::Isometry3d& X_RootTarget,
                      const Eigen::VectorXd& q_seed, const RefineOptions& options = {});

/// The residual the refinement minimises, exposed for tests and diagnostics: r (6) = [p(q) -
/// p_target; w log(R_target^T R(q))], and when J is non-null its 6 x dof Jacobian dr/dq (analytic).
void refineResidual(const robot::ArmChain& chain, const Eigen::Isometry3d& X_RootTarget,
                    double orientation_weight, const Eigen::Ref<const Eigen::VectorXd>& q,
                    Eigen::Matrix<double, 6, 1>& r,
                    Eigen::Matrix<double, 6, Eigen::Dynamic>* J = nullptr);

/// The checks every tip-pose solver shares: orientation_weight positive and finite, both
/// tolerances positive. Empty when valid, else what is wrong (field, expected, got).
std::string validateTipPoseWeights(double orientation_weight, double position_tolerance,
                                   double orientation_tolerance);

/// The input checks every refinement from a seed shares. Returns false and fills `result` as
/// kInvalidInput (q = seed, errors infinite, message says why) when the seed has the wrong size or
/// the seed or target is not finite; true when the input is usable.
bool checkSeedAndTarget(const robot::ArmChain& chain, const Eigen::Isometry3d& X_RootTarget,
                        const Eigen::VectorXd& q_seed, RefineResult& result);

/// Rotation vector of R (axis * angle, angle in [0, pi]) [rad]; accurate near the identity.
Eigen::Vector3d rotationLog(const Eigen::Matrix3d& R);

/// Inverse of the left Jacobian of SO(3) at rotation vector phi: d log(exp([w] dt) exp(phi)) / dw.
Eigen::Matrix3d so3LeftJacobianInverse(const Eigen::Vector3d& phi);

}  // namespace baseplan::ik
