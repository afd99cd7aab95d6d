#include "baseplan/ik/ceres_refine.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"

namespace baseplan::ik {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// The 6 residuals over one parameter block of size dof, analytic Jacobian.
class TipPoseCost final : public ceres::CostFunction {
 public:
  TipPoseCost(const robot::ArmChain& chain, const Eigen::Isometry3d& X_RootTarget, double weight)
      : chain_(chain), target_(X_RootTarget), weight_(weight) {
    set_num_residuals(6);
    mutable_parameter_block_sizes()->push_back(chain.dof());
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::VectorXd> q(parameters[0], chain_.dof());
    Eigen::Matrix<double, 6, 1> r;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Matrix<double, 6, Eigen::Dynamic> J;
      refineResidual(chain_, target_, weight_, q, r, &J);
      Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>>(jacobians[0], 6,
                                                                            chain_.dof()) = J;
    } else {
      refineResidual(chain_, target_, weight_, q, r, nullptr);
    }
    Eigen::Map<Eigen::Matrix<double, 6, 1>> out(residuals);
    out = r;
    return true;
  }

 private:
  const robot::ArmChain& chain_;
  const Eigen::Isometry3d target_;
  const double weight_;
};

// Stops as soon as the cost guarantees both tolerances: 2 cost = |e_p|^2 + w^2 |e_R|^2.
class ToleranceCallback final : public ceres::IterationCallback {
 public:
  explicit ToleranceCallback(double two_cost_threshold) : threshold_(two_cost_threshold) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    return 2.0 * summary.cost <= threshold_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                            : ceres::SOLVER_CONTINUE;
  }

 private:
  double threshold_;
};

// Residual i = weight * (amount joint i lies outside [lower, upper]), 0 inside; continuous joints
// 0.
class LimitPenaltyCost final : public ceres::CostFunction {
 public:
  LimitPenaltyCost(const robot::ArmChain& chain, double weight) : chain_(chain), weight_(weight) {
    set_num_residuals(chain.dof());
    mutable_parameter_block_sizes()->push_back(chain.dof());
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int n = chain_.dof();
    double* J = jacobians != nullptr ? jacobians[0] : nullptr;
    if (J != nullptr) std::fill(J, J + n * n, 0.0);
    for (int i = 0; i < n; ++i) {
      const auto& j = chain_.joints()[i];
      const double v = parameters[0][i];
      double r = 0.0, d = 0.0;
      if (!j.continuous && v > j.upper) {
        r = v - j.upper;
        d = 1.0;
      } else if (!j.continuous && v < j.lower) {
        r = v - j.lower;
        d = 1.0;
      }
      residuals[i] = weight_ * r;
      if (J != nullptr) J[i * n + i] = weight_ * d;
    }
    return true;
  }

 private:
  const robot::ArmChain& chain_;
  const double weight_;
};

void wrapContinuous(const robot::ArmChain& chain, Eigen::VectorXd& q) {
  for (int i = 0; i < chain.dof(); ++i)
    if (chain.joints()[i].continuous) q[i] = wrapAngle(q[i]);
}

}  // namespace

std::string validateTipPoseWeights(double orientation_weight, double position_tolerance,
                                   double orientation_tolerance) {
  if (!(orientation_weight > 0.0) || !std::isfinite(orientation_weight))
    return "orientation_weight must be positive and finite, got " +
           std::to_string(orientation_weight);
  if (!(position_tolerance > 0.0))
    return "position_tolerance must be positive, got " + std::to_string(position_tolerance);
  if (!(orientation_tolerance > 0.0))
    return "orientation_tolerance must be positive, got " + std::to_string(orientation_tolerance);
  return {};
}

bool checkSeedAndTarget(const robot::ArmChain& chain, const Eigen::Isometry3d& X_RootTarget,
                        const Eigen::VectorXd& q_seed, RefineResult& result) {
  result = RefineResult{};
  result.q = q_seed;
  result.position_error = std::numeric_limits<double>::infinity();
  result.orientation_error = std::numeric_limits<double>::infinity();
  if (q_seed.size() != chain.dof()) {
    result.message = "seed has " + std::to_string(q_seed.size()) + " values, the arm has " +
                     std::to_string(chain.dof()) + " joints";
    return false;
  }
  if (!q_seed.allFinite()) {
    result.message = "seed has non-finite values";
    return false;
  }
  if (!X_RootTarget.matrix().allFinite()) {
    result.message = "target pose has non-finite values";
    return false;
  }
  return true;
}

std::string RefineOptions::validate() const {
  if (std::string e =
          validateTipPoseWeights(orientation_weight, position_tolerance, orientation_tolerance);
      !e.empty())
    return e;
  if (!(limit_penalty_weight > 0.0) || !std::isfinite(limit_penalty_weight))
    return "limit_penalty_weight must be positive and finite, got " +
           std::to_string(limit_penalty_weight);
  if (max_iterations < 1)
    return "max_iterations must be >= 1, got " + std::to_string(max_iterations);
  return {};
}

const char* toString(RefineStatus status) {
  switch (status) {
    case RefineStatus::kConverged:
      return "converged";
    case RefineStatus::kNotConverged:
      return "not_converged";
    case RefineStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

Eigen::Vector3d rotationLog(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond quat(R);
  quat.normalize();
  if (quat.w() < 0.0) quat.coeffs() = -quat.coeffs();
  const Eigen::Vector3d v = quat.vec();
  const double n = v.norm();
  if (n < 1e-12) return 2.0 * v / quat.w();  // angle ~ 2 n, first order
  return v * (2.0 * std::atan2(n, quat.w()) / n);
}

Eigen::Matrix3d so3LeftJacobianInverse(const Eigen::Vector3d& phi) {
  const double theta = phi.norm();
  const Eigen::Matrix3d K = skew(phi);
  // Jl^-1 = I - K/2 + c K^2, c = 1/theta^2 - (1 + cos theta) / (2 theta sin theta).
  double c;
  if (theta < 1e-4)
    c = 1.0 / 12.0 + theta * theta / 720.0;
  else
    c = 1.0 / (theta * theta) - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  return Eigen::Matrix3d::Identity() - 0.5 * K + c * K * K;
}

void refineResidual(const robot::ArmChain& chain, const Eigen::Isometry3d& X_RootTarget,
                    double orientation_weight, const Eigen::Ref<const Eigen::VectorXd>& q,
                    Eigen::Matrix<double, 6, 1>& r, Eigen::Matrix<double, 6, Eigen::Dynamic>* J) {
  Eigen::Isometry3d X;
  if (J != nullptr)
    chain.tipPoseAndJacobian(q, X, *J);
  else
    X = chain.tipPose(q);
  const Eigen::Matrix3d Rt_T = X_RootTarget.linear().transpose();
  const Eigen::Vector3d phi = rotationLog(Rt_T * X.linear());
  r.head<3>() = X.translation() - X_RootTarget.translation();
  r.tail<3>() = orientation_weight * phi;
  if (J != nullptr) {
    // d phi = Jl^-1(phi) R_target^T omega, omega the spatial angular velocity of the tip.
    const Eigen::Matrix3d A = orientation_weight * so3LeftJacobianInverse(phi) * Rt_T;
    J->bottomRows<3>() = (A * J->bottomRows<3>()).eval();
  }
}

namespace {

void clampBounded(const robot::ArmChain& chain, Eigen::VectorXd& q) {
  for (int i = 0; i < chain.dof(); ++i) {
    const auto& j = chain.joints()[i];
    if (!j.continuous) q[i] = std::clamp(q[i], j.lower, j.upper);
  }
}

// One Levenberg-Marquardt solve from q (updated in place). penalty = false: bounded joints kept
// inside their limits by Ceres bounds. penalty = true: no bounds, the limit violations weighted by
// limit_penalty_weight as extra residuals. Returns the iterations run; message = Ceres' reason.
int solve(const robot::ArmChain& chain, const Eigen::Isometry3d& X_RootTarget,
          const RefineOptions& options, bool penalty, Eigen::VectorXd& q, std::string& message) {
  TipPoseCost cost(chain, X_RootTarget, options.orientation_weight);
  LimitPenaltyCost limit_cost(chain, options.limit_penalty_weight);
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  problem.AddResidualBlock(&cost, nullptr, q.data());
  if (penalty) {
    problem.AddResidualBlock(&limit_cost, nullptr, q.data());
  } else {
    for (int i = 0; i < chain.dof(); ++i) {
      const auto& j = chain.joints()[i];
      if (j.continuous) continue;
      problem.SetParameterLowerBound(q.data(), i, j.lower);
      problem.SetParameterUpperBound(q.data(), i, j.upper);
    }
  }
  const double tp = options.position_tolerance;
  const double to = options.orientation_weight * options.orientation_tolerance;
  ToleranceCallback callback(0.25 * std::min(tp * tp, to * to));
  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::TRUST_REGION;
  solver_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = 1e-16;
  solver_options.gradient_tolerance = 1e-16;
  solver_options.parameter_tolerance = 1e-14;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  solver_options.callbacks.push_back(&callback);
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  wrapContinuous(chain, q);
  if (!penalty) clampBounded(chain, q);  // guard against round-off at the bounds
  message = summary.termination_type == ceres::USER_SUCCESS ? std::string("tolerances reached")
                                                            : summary.message;
  return std::max(0, static_cast<int>(summary.iterations.size()) - 1);
}

void setErrors(const robot::ArmChain& chain, const Eigen::Isometry3d& X_RootTarget,
               const RefineOptions& options, const Eigen::VectorXd& q, RefineResult& result) {
  const Eigen::Isometry3d X = chain.tipPose(q);
  result.q = q;
  result.position_error = (X.translation() - X_RootTarget.translation()).norm();
  result.orientation_error = rotationLog(X_RootTarget.linear().transpose() * X.linear()).norm();
  const bool ok = result.position_error <= options.position_tolerance &&
                  result.orientation_error <= options.orientation_tolerance;
  result.status = ok ? RefineStatus::kConverged : RefineStatus::kNotConverged;
}

}  // namespace

RefineResult refineIk(const robot::RobotModel& model, const Eigen::Isometry3d& X_RootTarget,
                      const Eigen::VectorXd& q_seed, const RefineOptions& options) {
  return refineIk(robot::ArmChain(model), X_RootTarget, q_seed, options);
}

RefineResult refineIk(const robot::ArmChain& chain, const Eigen::Isometry3d& X_RootTarget,
                      const Eigen::VectorXd& q_seed, const RefineOptions& options) {
  if (const std::string e = options.validate(); !e.empty())
    throw InputError::field("refineIk", "options", "valid RefineOptions", e);

  RefineResult result;
  if (!checkSeedAndTarget(chain, X_RootTarget, q_seed, result)) return result;

  Eigen::VectorXd q = q_seed;
  wrapContinuous(chain, q);
  clampBounded(chain, q);
  const Eigen::VectorXd q_start = q;

  std::string message;
  result.iterations = solve(chain, X_RootTarget, options, /*penalty=*/false, q, message);
  result.solves = 1;
  setErrors(chain, X_RootTarget, options, q, result);
  result.message = message;
  if (!result.converged() && options.limit_retry) {
    // The seed's nearest solution may lie beyond a joint limit, where the bounded solve stalls.
    // Walk along the arm's self-motion instead: solve without bounds but with the limit violations
    // as extra residuals, then polish within the bounds from there.
    Eigen::VectorXd q2 = q_start;
    int iterations = solve(chain, X_RootTarget, options, /*penalty=*/true, q2, message);
    clampBounded(chain, q2);
    iterations += solve(chain, X_RootTarget, options, /*penalty=*/false, q2, message);
    RefineResult second = result;
    setErrors(chain, X_RootTarget, options, q2, second);
    result.iterations += iterations;
    result.solves = 3;
    if (second.converged() ||
        second.position_error + options.orientation_weight * second.orientation_error <
            result.position_error + options.orientation_weight * result.orientation_error) {
      result.q = second.q;
      result.position_error = second.position_error;
      result.orientation_error = second.orientation_error;
      result.status = second.status;
      result.message = message + " (after the limit-penalty retry)";
    }
  }
  return result;
}

}  // namespace baseplan::ik
