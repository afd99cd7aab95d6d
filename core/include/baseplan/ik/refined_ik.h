#pragma once
// An IkSolver decorator that refines candidates of an inner solver to the exact target before
// offering them — the paper's footnote, made part of the region test.
//
// Why: a database configuration of the grasp's voxel reaches a pose up to one voxel (0.1 m, 0.26
// rad) away from the grasp. Collision-checking it there says little about the grasp itself: with
// parts 0.08 m apart its fingers land on the neighbours (on paper_row9 the plain query found no
// tray region at all). Refined candidates sit on the grasp, so the collision check is the check of
// the grasp, and the query still supplies the diversity (each candidate refines to the IK solution
// of its own branch: elbow up, elbow down, wrist flipped…).
//
// Per target: up to `max_seeds` candidates of the inner solver are ranked by how far their tip
// pose lies from the target (|dp| + orientation_weight * angle, by FK) and the nearest
// `max_candidates` are refined with solveDls (damped least squares, dls_ik.h); those that do not
// converge, and duplicates of a solution already offered, are dropped; when the nearest
// `max_failures` seeds fail before any converges, the target is taken as out of reach (the
// fallback is not asked). When the last joint is a
// continuous roll about an axis through the tip (Fetch's wrist roll), the voxel of the target
// turned by pi about that axis supplies seeds as well (with the roll turned back by pi): the same
// arm postures, binned elsewhere. When none is accepted, the
// optional fallback solver (e.g. the voxel's 12 face neighbours or
// ik::DbIkQuery::Voxels::kNearNeighbours — voxel edges fall anywhere) is asked the same way.
// solveNear refines a given seed (continuation from the neighbouring base cell, see
// region_builder.h). Refined configurations are not database entries: their id is ik::kNoConfigId.
// Thread-safe if the inner solver is.

#include <memory>

#include "baseplan/robot/arm_chain.h"
#include "baseplan/ik/dls_ik.h"
#include "baseplan/ik/ik_solver.h"
#include "baseplan/robot/robot_model.h"

namespace baseplan::ik {

struct RefinedIkOptions {
  int max_seeds = 256;      ///< inner candidates ranked per target at most (> 0)
  int max_candidates = 32;  ///< of which the nearest are refined (> 0)
  /// Refined solutions closer than this (largest joint difference) to one already offered are
  /// skipped: seeds of one branch converge to the same solution, whose check is already known
  /// [rad or m].
  double duplicate_distance = 0.05;
  /// A solver's remaining seeds are given up after this many of its nearest failed to converge:
  /// where a pose is reachable nearly every seed of its voxel converges, where it is not none does
  /// (measured on paper_exp1), so failures mean "out of reach", not "unlucky seed".
  int max_failures = 3;
  /// Planning-grade tolerances: 0.5 mm and 0.005 rad are far below the collision margins.
  DlsOptions dls = [] {
    DlsOptions o;
    o.max_iterations = 20;
    return o;
  }();
  std::string validate() const;
};

class RefinedIk final : public IkSolver {
 public:
  /// Shares ownership of the solvers and the model; fallback may be null. Throws InputError on
  /// invalid options or a null inner solver or model.
  RefinedIk(std::shared_ptr<const IkSolver> inner, std::shared_ptr<const robot::RobotModel> model,
            const RefinedIkOptions& options = {}, std::shared_ptr<const IkSolver> fallback = {});

  bool forEachCandidate(
      const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const override;
  bool mayHaveCandidates(const Eigen::Isometry3d& X_RootTip) const override {
    return inner_->mayHaveCandidates(X_RootTip) ||
           (fallback_ != nullptr && fallback_->mayHaveCandidates(X_RootTip));
  }
  bool solveNear(const Eigen::Isometry3d& X_RootTip, const Eigen::VectorXd& seed,
                 Eigen::VectorXd& q) const override;
  bool candidatesReachTarget() const override { return true; }
  const char* name() const override { return "query_refined"; }

 private:
  enum class Outcome {
    kAccepted,    // visit accepted a solution
    kRejected,    // solutions were offered, none accepted (e.g. all in collision)
    kOutOfReach,  // the nearest max_failures seeds did not converge, before any solution
    kNoSeeds,     // the solver had no candidates
  };
  Outcome refineAndVisit(
      const IkSolver& solver, const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd&, std::uint32_t)>& visit) const;

  std::shared_ptr<const IkSolver> inner_;
  std::shared_ptr<const IkSolver> fallback_;
  std::shared_ptr<const robot::RobotModel> model_;
  robot::ArmChain chain_;
  RefinedIkOptions options_;
  bool has_roll_symmetry_ = false;                          // see the file comment
  Eigen::Vector3d roll_axis_tip_ = Eigen::Vector3d::UnitX();  // last joint's axis, tip frame
};

}  // namespace baseplan::ik
