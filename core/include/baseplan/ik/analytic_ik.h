#pragma once
// Closed-form IK for arms built like Fetch's: a revolute chain whose last six joints form a
// "shoulder - elbow - spherical wrist" core, with at most one joint before them taken as the free
// parameter (the redundancy of a 7-joint arm, sampled).
//
// Structure (detected from the flattened chain, robot::ArmChain, never from joint names; all
// joints revolute). Write the chain in product-of-exponentials form at q = 0,
//     X_RootTip(q) = exp(xi_0 q_0) ... exp(xi_{n-1} q_{n-1}) M,
// with xi_i the unit twist of joint i (axis w_i through the point r_i, root frame). With n = 7 the
// first joint is the free joint f; with n = 6 there is none. The six core joints c1..c6 must have
//   - the axes of c1 and c2 meeting at one point S (the shoulder), not parallel;
//   - c3 (the elbow) not passing through S, so that it changes the distance |W - S|;
//   - the axes of c4, c5 and c6 meeting at one point W (the spherical wrist), c4 not parallel to
//     c5, c5 not parallel to c6.
// For Fetch: free shoulder_pan; S where shoulder_lift meets upperarm_roll; elbow elbow_flex;
// W where forearm_roll, wrist_flex and wrist_roll meet.
//
// Solution for a tip pose T and a value of the free joint (Paden-Kahan subproblems, as in Murray,
// Li & Sastry, "A Mathematical Introduction to Robotic Manipulation", ch. 3):
//   g = exp(xi_f q_f)^-1 T M^-1 = exp(xi_c1 q_c1) ... exp(xi_c6 q_c6);
//   the wrist joints leave W fixed and the shoulder joints leave S fixed, so
//   |g W - S| = |exp(xi_c3 q_c3) W - S|              -> elbow, subproblem 3 (0-2 values);
//   exp(xi_c1 q_c1) exp(xi_c2 q_c2) (exp(xi_c3 q_c3) W) = g W   -> shoulder, subproblem 2 (0-2);
//   exp(xi_c4 q_c4) exp(xi_c5 q_c5) exp(xi_c6 q_c6) = (exp(xi_c1)..exp(xi_c3))^-1 g
//                                                    -> wrist, subproblems 2 and 1 (0-2).
// Up to 8 branches per free-joint value. Angles are mapped into the joint limits (continuous joints
// into [-pi, pi); bounded joints: every value + 2 k pi within [lower, upper]); each solution is
// verified by FK (AnalyticIkOptions tolerances) before it is returned.
// Singular cases (a point on an axis) give one representative value for the free angle.
//
// Grasp tolerance (AnalyticIkOptions::reach_position_tolerance, reach_orientation_tolerance). A
// target whose wrist point lies just beyond the elbow's reach (|g W - S| above the largest or below
// the smallest distance the elbow spans, at that free-joint value) has no exact solution. Within
// the tolerances it is moved into reach, and the solutions of the moved target are returned:
//   - first translated towards (or away from) the shoulder, by at most the position tolerance;
//   - when that is not enough, also turned about the tip point, by the smallest angle (at most the
//     orientation tolerance) that brings the wrist point within reach, then translated.
// Such a solution's tip is within (position tolerance, orientation tolerance) of the target; a
// target within reach is solved exactly. These are the tolerances within which query_refined
// (RefinedIk, DLS) accepts a grasp, so both methods accept the same grasps at the reach limit;
// 0 and 0 solve exact targets only.
//
// As an ik::IkSolver: forEachCandidate sweeps the free joint over its limits (free_joint_step
// apart within the windows where the elbow can span |W - S|, plus each window's midpoint and ends,
// starting at the value that turns the arm's plane towards the target and moving away from it on
// both sides) and visits every solution; solveNear solves at the seed's free-joint value and
// returns the branch nearest the seed, falling back to damped least squares from the seed
// (dls_ik.h) when that value has no solution; mayHaveCandidates is an exact necessary condition on
// |W - S| (widened by what the grasp tolerance can move W).
//
// Frames: the chain's root frame (base_link). Units m, rad. Immutable, thread-safe.

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "baseplan/ik/dls_ik.h"
#include "baseplan/ik/ik_solver.h"
#include "baseplan/robot/arm_chain.h"
#include "baseplan/robot/robot_model.h"

namespace baseplan::ik {

/// Whether a chain has the structure above, and its constants when it does.
struct AnalyticStructure {
  bool ok = false;
  std::string why;      ///< empty when ok; otherwise which condition fails, naming joint indices
  int free_joint = -1;  ///< index of the free joint, -1 for a 6-joint arm
  int core = 0;         ///< index of the first core joint (c1)
  Eigen::Vector3d S = Eigen::Vector3d::Zero();  ///< shoulder point at q = 0 (root frame) [m]
  Eigen::Vector3d W = Eigen::Vector3d::Zero();  ///< wrist point at q = 0 (root frame) [m]
};

/// Detects the structure on `chain`. `tolerance` [m, or rad for parallel axes] decides when two
/// axes meet and when they are parallel.
AnalyticStructure detectAnalyticStructure(const robot::ArmChain& chain, double tolerance = 1e-7);

struct AnalyticIkOptions {
  /// Spacing of the free joint's samples in forEachCandidate [rad] (> 0).
  double free_joint_step = 0.05;
  /// A solution is returned when its FK pose is within these of the (possibly moved) target [m],
  /// [rad] (> 0).
  double position_tolerance = 1e-6;
  double orientation_tolerance = 1e-6;
  /// Grasp tolerance at the reach limit (see above) [m], [rad] (>= 0, at most 0.01 m and 0.1 rad):
  /// by default DLS's planning tolerances, those of query_refined.
  double reach_position_tolerance = DlsOptions{}.position_tolerance;
  double reach_orientation_tolerance = DlsOptions{}.orientation_tolerance;
  /// solveNear: the nearest branch is taken when no joint differs from the seed by more than
  /// this [rad]; otherwise (a branch switch) damped least squares from the seed decides.
  double near_distance = 0.5;
  DlsOptions dls = [] {
    DlsOptions o;
    o.max_iterations = 20;
    return o;
  }();  ///< solveNear's fallback (planning tolerances as RefinedIk)

  std::string validate() const;
};

/// Up to kMaxSolutions arm configurations without heap allocation.
struct AnalyticSolutions {
  static constexpr int kMaxSolutions = 32;
  static constexpr int kMaxDof = 7;
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
  int count = 0;
  Vector q[kMaxSolutions];
};

class AnalyticIk final : public IkSolver {
 public:
  /// Throws InputError when the model is null, the options are invalid or the chain does not have
  /// the structure (the message says why).
  explicit AnalyticIk(std::shared_ptr<const robot::RobotModel> model,
                      const AnalyticIkOptions& options = {});

  const AnalyticStructure& structure() const { return structure_; }
  const AnalyticIkOptions& options() const { return options_; }

  /// Every solution for X_RootTip with the free joint at q_free (ignored for a 6-joint arm; a value
  /// outside the free joint's limits gives none), the target moved into reach within the grasp
  /// tolerance when it lies just beyond (see above). Replaces `out`; returns out.count.
  int solveAt(const Eigen::Isometry3d& X_RootTip, double q_free, AnalyticSolutions& out) const;

  /// The free-joint samples of forEachCandidate for X_RootTip, in visiting order (a single 0 for a
  /// 6-joint arm).
  std::vector<double> freeJointSamples(const Eigen::Isometry3d& X_RootTip) const;

  bool forEachCandidate(
      const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const override;
  /// The batches are the free-joint samples (none when mayHaveCandidates is false); a batch is
  /// solveAt at that value.
  std::vector<double> candidateBatches(const Eigen::Isometry3d& X_RootTip) const override;
  bool forEachCandidateInBatch(
      const Eigen::Isometry3d& X_RootTip, double q_free,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const override;
  /// Necessary condition: some shoulder position of the free joint's range lies within the elbow's
  /// reach of the wrist point, widened by the grasp tolerance's (exact bounds of |W - S|; never
  /// false for a pose solveAt can solve).
  bool mayHaveCandidates(const Eigen::Isometry3d& X_RootTip) const override;
  bool solveNear(const Eigen::Isometry3d& X_RootTip, const Eigen::VectorXd& seed,
                 Eigen::VectorXd& q) const override;
  bool candidatesDependOnTargetOnly() const override { return true; }
  bool candidatesReachTarget() const override { return true; }
  /// The solution of the seed's branch at the seed's free-joint value: each subproblem's root
  /// nearest the seed (elbow, then shoulder, then wrist), every joint within near_distance of the
  /// seed, verified by FK. False when that branch has no admissible solution there.
  bool solveBranchNear(const Eigen::Isometry3d& X_RootTip, const Eigen::VectorXd& seed,
                       Eigen::VectorXd& q) const;
  const char* name() const override { return "analytic"; }

  /// Largest horizontal distance of the tip origin from the root's z axis over all configurations
  /// (an upper bound from the chain's link lengths, plus the grasp tolerance's reach) [m]: a
  /// sampling radius that cannot clip a region.
  double maxHorizontalReach() const { return max_horizontal_reach_; }

 private:
  // g = exp(xi_f q_f)^-1 T M^-1 moved so that |g W - S| lies within the elbow's range, by a
  // translation of at most reach_position_tolerance after a turn about the tip point of at most
  // reach_orientation_tolerance (g unchanged when it is within range); `target` is the tip pose
  // the moved g stands for, exp(xi_f q_f) g M, and T itself when g is unchanged (no work on the
  // common path). False when the tolerances cannot bring it within range.
  bool moveIntoReach(Eigen::Isometry3d& g, double q_free, const Eigen::Isometry3d& T,
                     Eigen::Isometry3d& target) const;

  // Joint i's admissible value raw + 2 k pi nearest `near` (continuous: wrapped); ok false when
  // none lies within the limits.
  double nearestAdmissible(int i, double raw, double near, bool& ok) const;

  struct Twist {
    Eigen::Vector3d w, r;  // unit axis and a point on it (root frame, q = 0)
  };

  std::shared_ptr<const robot::RobotModel> model_;
  const robot::ArmChain& chain_;
  AnalyticIkOptions options_;
  AnalyticStructure structure_;
  std::vector<Twist> twists_;
  Eigen::Isometry3d M_ = Eigen::Isometry3d::Identity();  // tip at q = 0
  Eigen::Isometry3d M_inv_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd lower_, upper_;
  std::vector<char> continuous_;
  // |exp(xi_c3 q) W - S| over the elbow's range [m].
  double elbow_min_ = 0.0, elbow_max_ = 0.0;
  // The most the grasp tolerance can move the wrist point: reach_position_tolerance +
  // reach_orientation_tolerance |W - tip| [m].
  double reach_slack_ = 0.0;
  // The free joint's circle of shoulder points: S's distance from the free axis, its height along
  // the axis relative to r_f [m].
  double shoulder_radius_ = 0.0, shoulder_height_ = 0.0;
  double max_horizontal_reach_ = 0.0;
};

}  // namespace baseplan::ik
