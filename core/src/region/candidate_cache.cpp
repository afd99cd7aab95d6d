#include "candidate_cache.h"

#include <cmath>
#include <cstring>

namespace baseplan::region::detail {

CandidateCache::CandidateCache(std::shared_ptr<const ik::IkSolver> ik,
                               std::shared_ptr<const validity::ConfigurationChecker> checker)
    : ik_(std::move(ik)), checker_(std::move(checker)) {}

CandidateCache::Key CandidateCache::keyOf(const Eigen::Isometry3d& X) {
  Key k;
  for (int i = 0; i < 3; ++i) k.p[i] = std::llround(X.translation()[i] / kPositionQuantum);
  const Eigen::Matrix3d R = X.linear();
  for (int i = 0; i < 9; ++i) {
    const double v = R.data()[i] == 0.0 ? 0.0 : R.data()[i];  // -0 and +0 alike
    std::memcpy(&k.r[i], &v, sizeof(double));
  }
  return k;
}

std::size_t CandidateCache::KeyHash::operator()(const Key& k) const {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the words
  const auto mix = [&](std::uint64_t w) {
    for (int b = 0; b < 8; ++b) {
      h ^= (w >> (8 * b)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  for (std::int64_t v : k.p) mix(static_cast<std::uint64_t>(v));
  for (std::uint64_t v : k.r) mix(v);
  return static_cast<std::size_t>(h);
}

Eigen::Isometry3d CandidateCache::canonical(const Eigen::Isometry3d& X) {
  Eigen::Isometry3d C = X;
  for (int i = 0; i < 3; ++i)
    C.translation()[i] = static_cast<double>(std::llround(X.translation()[i] / kPositionQuantum)) *
                         kPositionQuantum;
  return C;
}

bool CandidateCache::forEachSelfFree(const Eigen::Isometry3d& X_BaseTip,
                                     validity::CheckerScratch& scratch,
                                     const std::function<bool(const Eigen::VectorXd&)>& visit,
                                     std::uint64_t* computed_candidates) {
  const Key key = keyOf(X_BaseTip);
  Shard& shard = shards_[KeyHash()(key) % kShards];
  std::shared_ptr<Entry> entry;
  {
    std::lock_guard<std::mutex> lock(shard.mutex);
    auto& slot = shard.map[key];
    if (!slot) {
      slot = std::make_shared<Entry>();
      slot->X = canonical(X_BaseTip);
      slot->batches = ik_->candidateBatches(slot->X);
    }
    entry = slot;
  }
  Entry& e = *entry;
  Eigen::VectorXd q;
  for (std::size_t k = 0;; ++k) {
    {
      std::lock_guard<std::mutex> lock(e.mutex);
      // Grow the entry until it holds candidate k or every batch is in.
      while ((e.dof == 0 || (k + 1) * e.dof > e.q.size()) && e.next_batch < e.batches.size()) {
        ik_->forEachCandidateInBatch(
            e.X, e.batches[e.next_batch], [&](const Eigen::VectorXd& c, std::uint32_t id) {
              if (computed_candidates) ++*computed_candidates;
              e.dof = static_cast<int>(c.size());
              if (checker_->isSelfCollisionFree(c, id, scratch))
                e.q.insert(e.q.end(), c.data(), c.data() + c.size());
              return false;
            });
        ++e.next_batch;
      }
      if (e.dof == 0 || (k + 1) * e.dof > e.q.size()) return false;
      q = Eigen::Map<const Eigen::VectorXd>(e.q.data() + k * e.dof, e.dof);
    }
    if (visit(q)) return true;
  }
}

std::uint64_t CandidateCache::entries() const {
  std::uint64_t n = 0;
  for (const Shard& s : shards_) {
    std::lock_guard<std::mutex> lock(const_cast<std::mutex&>(s.mutex));
    n += s.map.size();
  }
  return n;
}

}  // namespace baseplan::region::detail
