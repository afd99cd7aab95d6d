#pragma once
// The "IK solver" baseline: KDL's Levenberg-Marquardt position IK (ChainIkSolverPos_LMA) with
// random restarts, behind the IkSolver interface.
//
// The KDL::Chain is built from our RobotModel's ArmChain (root → tip, fixed and held joints folded
// into the segments), not from kdl_parser. KDL types stay out of this header.
//
// forEachCandidate(X_RootTip) runs up to max_attempts LMA solves: the first from the middle of the
// joint ranges (0 for continuous joints), the others from seeds drawn uniformly within the limits
// by a generator seeded from KdlIkOptions::seed and a hash of the 16 numbers of X_RootTip, so
// results depend only on the inputs (reproducible, independent of threads and call order). A solve
// counts when its result reaches the target within the tolerances and lies within the joint limits
// after wrapping (continuous joints into [-pi, pi), bounded revolute joints shifted by a multiple
// of 2 pi when that brings them inside; other results are rejected since LMA ignores limits).
// Solutions closer than distinct_tolerance (max over joints, angular distance) to an earlier one
// are skipped. Each distinct solution is passed to visit with id kNoConfigId, up to max_solutions.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "baseplan/ik/ik_solver.h"
#include "baseplan/robot/robot_model.h"

namespace baseplan::ik {

struct KdlIkOptions {
  int max_solutions = 1;     ///< distinct solutions to return at most
  int max_attempts = 30;     ///< LMA solves per query at most (first mid-range, then random seeds)
  int max_iterations = 500;  ///< LMA iterations per solve
  /// Task-space weights of LMA: L = (1, 1, 1, w, w, w) [m/rad], as
  /// RefineOptions::orientation_weight.
  double orientation_weight = 0.5;
  double position_tolerance = 1e-6;     ///< [m] a solution reaches the target within this ...
  double orientation_tolerance = 1e-5;  ///< [rad] ... and this
  double distinct_tolerance = 1e-3;     ///< [rad or m] solutions closer than this are the same
  std::uint64_t seed = 1;               ///< mixed with the pose hash for the restart seeds

  /// Empty when valid.
  std::string validate() const;
};

class KdlIkSolver final : public IkSolver {
 public:
  /// Throws InputError when options are invalid.
  explicit KdlIkSolver(std::shared_ptr<const robot::RobotModel> model,
                       const KdlIkOptions& options = {});
  ~KdlIkSolver() override;
  KdlIkSolver(const KdlIkSolver&) = delete;
  KdlIkSolver& operator=(const KdlIkSolver&) = delete;

  bool forEachCandidate(
      const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const override;
  bool candidatesReachTarget() const override { return true; }  // converged solutions only
  const char* name() const override { return "kdl_lma"; }

  /// All distinct solutions found for X_RootTip (up to max_solutions), in the order found.
  std::vector<Eigen::VectorXd> solve(const Eigen::Isometry3d& X_RootTip) const;

  /// Tip pose in the root frame computed by KDL (ChainFkSolverPos_recursive) on this solver's
  /// chain; equals robot::tipPose. q: arm values, size armDof().
  Eigen::Isometry3d kdlTipPose(const Eigen::VectorXd& q) const;
  /// Segments of the KDL chain (one fixed root offset plus one per arm joint).
  int kdlSegmentCount() const;
  /// Joints of the KDL chain (armDof()).
  int kdlJointCount() const;

  const KdlIkOptions& options() const { return options_; }

 private:
  struct Impl;
  std::shared_ptr<const robot::RobotModel> model_;
  KdlIkOptions options_;
  std::unique_ptr<const Impl> impl_;
};

}  // namespace baseplan::ik
