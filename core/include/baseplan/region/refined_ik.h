#pragma once
// An IkSolver decorator that refines every candidate of an inner solver to the exact target with
// ik::refineIk (Ceres) before offering it — the paper's footnote, made part of the region test.
//
// Why: a database configuration of the grasp's voxel reaches a pose up to one voxel (0.1 m, 0.26
// rad) away from the grasp. Collision-checking it there says little about the grasp itself: with
// parts 0.08 m apart its fingers land on the neighbours (on paper_row9 the plain query found no
// tray region at all). Refined candidates sit on the grasp, so the collision check is the check of
// the grasp, and the query still supplies the diversity (each candidate refines to the IK solution
// of its own branch: elbow up, elbow down, wrist flipped…).
//
// When the inner solver offers nothing acceptable (e.g. the grasp's voxel is empty — voxel edges
// fall anywhere), the optional fallback solver is asked (e.g. the voxel's 12 face neighbours).
// At most `max_candidates` candidates are refined per solver and target; those that do not converge
// are dropped. Refined configurations are not database entries: their id is ik::kNoConfigId.
// Thread-safe if the inner solver is.

#include <memory>

#include "baseplan/ik/arm_chain.h"
#include "baseplan/ik/ik_refine.h"
#include "baseplan/ik/ik_solver.h"
#include "baseplan/robot/robot_model.h"

namespace baseplan::region {

struct RefinedIkOptions {
  int max_candidates = 8;  ///< candidates refined per target at most (> 0)
  /// Planning-grade tolerances: 0.5 mm and 0.005 rad are far below the collision margins.
  ik::RefineOptions refine = [] {
    ik::RefineOptions o;
    o.position_tolerance = 5e-4;
    o.orientation_tolerance = 5e-3;
    o.max_iterations = 20;
    o.limit_retry = false;
    return o;
  }();
  std::string validate() const;
};

class RefinedIk final : public ik::IkSolver {
 public:
  /// Throws InputError on invalid options.
  RefinedIk(const ik::IkSolver& inner, std::shared_ptr<const robot::RobotModel> model,
            const RefinedIkOptions& options = {}, const ik::IkSolver* fallback = nullptr);

  bool forEachCandidate(
      const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const override;
  bool mayHaveCandidates(const Eigen::Isometry3d& X_RootTip) const override {
    return inner_.mayHaveCandidates(X_RootTip) ||
           (fallback_ != nullptr && fallback_->mayHaveCandidates(X_RootTip));
  }
  const char* name() const override { return "query_refined"; }

 private:
  bool refineAndVisit(
      const ik::IkSolver& solver, const Eigen::Isometry3d& X_RootTip,
      const std::function<bool(const Eigen::VectorXd&, std::uint32_t)>& visit) const;

  const ik::IkSolver& inner_;
  const ik::IkSolver* fallback_;
  std::shared_ptr<const robot::RobotModel> model_;
  ik::ArmChain chain_;
  RefinedIkOptions options_;
};

}  // namespace baseplan::region
