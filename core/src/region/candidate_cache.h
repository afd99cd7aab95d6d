#pragma once
// Internal to the region builder: IK candidates free of self collision, computed once per
// base-frame target pose and shared by every cell, object and tray that asks for the same pose.
//
// Why: with the base yaw fixed per tray, a grasp's orientation in base_link is the same at every
// cell and only its position shifts by the cell offset; objects of equal height and grasp
// orientation (all objects of a tray, and every tray on one bench at one yaw) ask for the same
// base-frame poses on a lattice of the grid step. Self collision depends on q alone, so which of a
// pose's IK candidates are free of it is computed once; each cell then only checks those against
// the scene. Used only for solvers whose candidates depend on the target alone
// (ik::IkSolver::candidatesDependOnTargetOnly, e.g. the analytic IK).
//
// Key: the rotation's exact bits and the position rounded to kPositionQuantum; the candidates are
// computed for the pose with the rounded position (so the entry does not depend on which caller
// came first, nor the result on the threads). An entry is filled lazily, batch by batch
// (ik::IkSolver::candidateBatches: one free-joint value at a time), as far as its callers visit:
// a caller that accepts an early candidate never pays for the later batches. Thread-safe (sharded
// map locks, one lock per entry while it grows).

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "baseplan/ik/ik_solver.h"
#include "baseplan/validity/configuration_checker.h"

namespace baseplan::region::detail {

class CandidateCache {
 public:
  static constexpr double kPositionQuantum = 1e-7;  ///< [m]

  CandidateCache(std::shared_ptr<const ik::IkSolver> ik,
                 std::shared_ptr<const validity::ConfigurationChecker> checker);

  /// The pose whose candidates serve X_BaseTip: same rotation, position rounded.
  static Eigen::Isometry3d canonical(const Eigen::Isometry3d& X_BaseTip);

  /// Calls visit(q) for the self-collision-free candidates of canonical(X_BaseTip), in the
  /// solver's order, until visit returns true; returns whether one did. `scratch` is the calling
  /// thread's checker scratch (used when the entry is computed now).
  bool forEachSelfFree(const Eigen::Isometry3d& X_BaseTip, validity::CheckerScratch& scratch,
                       const std::function<bool(const Eigen::VectorXd&)>& visit,
                       std::uint64_t* computed_candidates = nullptr);

  std::uint64_t entries() const;

 private:
  struct Key {
    std::array<std::int64_t, 3> p;
    std::array<std::uint64_t, 9> r;
    bool operator==(const Key& o) const { return p == o.p && r == o.r; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  struct Entry {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();  // the canonical pose
    std::mutex mutex;           // guards the members below while the entry grows
    std::vector<double> batches;  // ik_->candidateBatches(X)
    std::size_t next_batch = 0;   // batches[0, next_batch) are in q
    int dof = 0;
    std::vector<double> q;  // dof values per self-collision-free candidate, in visiting order
  };
  struct Shard {
    std::mutex mutex;
    std::unordered_map<Key, std::shared_ptr<Entry>, KeyHash> map;
  };
  static Key keyOf(const Eigen::Isometry3d& X);

  std::shared_ptr<const ik::IkSolver> ik_;
  std::shared_ptr<const validity::ConfigurationChecker> checker_;
  static constexpr int kShards = 64;
  std::array<Shard, kShards> shards_;
};

}  // namespace baseplan::region::detail
