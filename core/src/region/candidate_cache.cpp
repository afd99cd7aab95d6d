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
  std::shared_ptr<const Entry> entry;
  {
    std::lock_guard<std::mutex> lock(shard.mutex);
    const auto it = shard.map.find(key);
    if (it != shard.map.end()) entry = it->second;
  }
  if (!entry) {
    auto e = std::make_shared<Entry>();
    ik_->forEachCandidate(canonical(X_BaseTip), [&](const Eigen::VectorXd& q, std::uint32_t id) {
      if (computed_candidates) ++*computed_candidates;
      e->dof = static_cast<int>(q.size());
      if (checker_->isSelfCollisionFree(q, id, scratch)) e->q.insert(e->q.end(), q.data(), q.data() + q.size());
      return false;
    });
    std::lock_guard<std::mutex> lock(shard.mutex);
    entry = shard.map.emplace(key, std::move(e)).first->second;  // a concurrent twin is identical
  }
  if (entry->dof == 0) return false;
  Eigen::VectorXd q(entry->dof);
  for (std::size_t k = 0; k + entry->dof <= entry->q.size(); k += entry->dof) {
    q = Eigen::Map<const Eigen::VectorXd>(entry->q.data() + k, entry->dof);
    if (visit(q)) return true;
  }
  return false;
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
