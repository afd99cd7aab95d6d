#pragma once
// The small IK interface that region computation uses: candidate arm configurations for a tip pose.
//
// The IK family (all in this module; pipeline/region_ik.h composes them for the region test):
//  - sources of candidates:
//      DbIkQuery     (db_ik_query.h)   the paper's IK query: the configurations stored in the pose's
//                                      reachability-database voxel (approximate, many, diverse);
//      KdlIkSolver   (kdl_ik_solver.h) KDL's numerical solver with random restarts (few, exact): the
//                                      "IK solver" baseline of the paper's figures;
//  - decorators (share ownership of the solvers they wrap):
//      FilteredIk    (filtered_ik.h)    keeps the candidates within a tolerance of the target;
//      PrefilteredIk (prefiltered_ik.h) adds a second solver's cheap pre-test;
//      RefinedIk     (refined_ik.h)     refines candidates onto the exact target (dls_ik.h);
//  - local solvers from a seed (functions, not IkSolvers): solveDls (dls_ik.h, damped least
//    squares, fast) and refineIk (ceres_refine.h, Ceres, the independent reference).
// All of them evaluate the tip pose on the one flattened chain, robot::ArmChain (robot/arm_chain.h).
// Implementations are immutable and thread-safe (const methods keep their scratch on the stack).

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace baseplan::ik {

/// Identifies a candidate: the database ConfigIndex for DbIkQuery, kNoConfigId for solver
/// solutions. Lets callers cache per-configuration results (e.g. self-collision, which does not
/// depend on the base).
inline constexpr std::uint32_t kNoConfigId = std::numeric_limits<std::uint32_t>::max();

class IkSolver {
 public:
  virtual ~IkSolver() = default;

  /// Calls visit(q, id) for candidate configurations for the tip pose X_RootTip (root frame) until
  /// visit returns true. Returns true when some visit returned true.
  virtual bool forEachCandidate(
      const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const = 0;

  /// A cheap necessary condition for any candidate to exist (e.g. the database voxel is non-empty);
  /// lets callers skip a cell before any collision work. Default: true.
  virtual bool mayHaveCandidates(const Eigen::Isometry3d& X_RootTip) const { return true; }

  /// Continuation: an exact solution for X_RootTip found by local descent from `seed` (e.g. the
  /// solution accepted for the neighbouring base cell), written to q. Only solvers whose candidates
  /// are exact solutions support it; the default (the approximate database query) returns false.
  virtual bool solveNear(const Eigen::Isometry3d& X_RootTip, const Eigen::VectorXd& seed,
                         Eigen::VectorXd& q) const {
    return false;
  }

  /// True when every candidate is an exact solution of the target and the candidates are a
  /// function of the target pose alone (no database ids): callers may then compute them once per
  /// target and share them (region/candidate_cache.h). Default: false.
  virtual bool candidatesDependOnTargetOnly() const { return false; }

  /// True when every candidate puts the tip on the target (within planning tolerances: the
  /// analytic IK, refined database candidates, KDL), so that what is rigid with the tip sits at
  /// the target whatever the candidate: the region test then checks those links once per grasp
  /// (validity::ConfigurationChecker::isTipCollisionFree) instead of once per candidate. False
  /// (the default) for approximate candidates (the database query), whose tip lies up to a voxel
  /// away: each is checked whole where it puts the tip.
  virtual bool candidatesReachTarget() const { return false; }

  /// Candidates in batches, for callers that compute them lazily and may stop early (e.g. the
  /// region builder's shared candidates, region/candidate_cache.h): candidateBatches lists the
  /// batches in visiting order (for a redundant arm: the free-joint values) and
  /// forEachCandidateInBatch visits one batch's candidates, as forEachCandidate does (until visit
  /// returns true). Visiting every batch in order visits exactly forEachCandidate's candidates, in
  /// its order. Default: one batch (parameter 0) with every candidate.
  virtual std::vector<double> candidateBatches(const Eigen::Isometry3d& X_RootTip) const {
    return {0.0};
  }
  virtual bool forEachCandidateInBatch(
      const Eigen::Isometry3d& X_RootTip, double batch,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const {
    return forEachCandidate(X_RootTip, visit);
  }

  virtual const char* name() const = 0;
};

}  // namespace baseplan::ik
