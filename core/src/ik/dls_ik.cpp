#include "baseplan/ik/dls_ik.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"

namespace baseplan::ik {
namespace {

using Residual = Eigen::Matrix<double, 6, 1>;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

void project(const robot::ArmChain& chain, Eigen::VectorXd& q) {
  for (int i = 0; i < chain.dof(); ++i) {
    const auto& j = chain.joints()[i];
    q[i] = j.continuous ? wrapAngle(q[i]) : std::clamp(q[i], j.lower, j.upper);
  }
}

bool withinTolerance(const Residual& r, const DlsOptions& o) {
  return r.head<3>().norm() <= o.position_tolerance &&
         r.tail<3>().norm() <= o.orientation_weight * o.orientation_tolerance;
}

// The damped minimum-norm step with the joints in `frozen` held.
Eigen::VectorXd dampedStep(Jacobian J, const Residual& r, double lambda,
                           const std::vector<char>& frozen) {
  for (int i = 0; i < J.cols(); ++i)
    if (frozen[i]) J.col(i).setZero();
  const Eigen::Matrix<double, 6, 6> A =
      J * J.transpose() + lambda * Eigen::Matrix<double, 6, 6>::Identity();
  return -J.transpose() * A.ldlt().solve(r);
}

}  // namespace

std::string DlsOptions::validate() const {
  if (std::string e =
          validateTipPoseWeights(orientation_weight, position_tolerance, orientation_tolerance);
      !e.empty())
    return e;
  if (max_iterations < 1)
    return "max_iterations must be >= 1, got " + std::to_string(max_iterations);
  if (!(initial_damping > 0.0))
    return "initial_damping must be positive, got " + std::to_string(initial_damping);
  if (!(max_step > 0.0)) return "max_step must be positive, got " + std::to_string(max_step);
  return {};
}

RefineResult solveDls(const robot::ArmChain& chain, const Eigen::Isometry3d& X_RootTarget,
                      const Eigen::VectorXd& q_seed, const DlsOptions& options) {
  if (const std::string e = options.validate(); !e.empty())
    throw InputError::field("solveDls", "options", "valid DlsOptions", e);
  RefineResult result;
  if (!checkSeedAndTarget(chain, X_RootTarget, q_seed, result)) return result;
  const int n = chain.dof();
  const double w = options.orientation_weight;
  Eigen::VectorXd q = q_seed;
  project(chain, q);
  Residual r;
  Jacobian J(6, n);
  refineResidual(chain, X_RootTarget, w, q, r, &J);
  double cost = r.squaredNorm();
  double lambda = options.initial_damping;
  int evaluations = 1;
  result.message = "iteration limit";
  while (!withinTolerance(r, options)) {
    if (evaluations >= options.max_iterations) break;
    // Active set: a joint on a bound whose step points out of the range is held for this step.
    std::vector<char> frozen(n, 0);
    Eigen::VectorXd dq = dampedStep(J, r, lambda, frozen);
    for (int pass = 0; pass < n; ++pass) {
      bool changed = false;
      for (int i = 0; i < n; ++i) {
        const auto& j = chain.joints()[i];
        if (frozen[i] || j.continuous) continue;
        if ((q[i] <= j.lower && dq[i] < 0) || (q[i] >= j.upper && dq[i] > 0)) {
          frozen[i] = 1;
          changed = true;
        }
      }
      if (!changed) break;
      dq = dampedStep(J, r, lambda, frozen);
    }
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > options.max_step) dq *= options.max_step / largest;
    Eigen::VectorXd q_new = q + dq;
    project(chain, q_new);
    Residual r_new;
    Jacobian J_new(6, n);
    refineResidual(chain, X_RootTarget, w, q_new, r_new, &J_new);
    ++evaluations;
    const double cost_new = r_new.squaredNorm();
    if (cost_new < cost) {
      q = q_new;
      r = r_new;
      J = J_new;
      cost = cost_new;
      lambda = std::max(lambda * 0.1, 1e-12);
    } else {
      lambda *= 10.0;
      if (lambda > 1e3) {
        result.message = "no descent (local minimum or joint limit)";
        break;
      }
    }
  }
  result.q = q;
  result.iterations = evaluations;
  result.solves = 1;
  result.position_error = r.head<3>().norm();
  result.orientation_error = r.tail<3>().norm() / w;
  if (withinTolerance(r, options)) {
    result.status = RefineStatus::kConverged;
    result.message = "tolerances reached";
  } else {
    result.status = RefineStatus::kNotConverged;
  }
  return result;
}

}  // namespace baseplan::ik
