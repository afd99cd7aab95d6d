#include "baseplan/ik/kdl_ik_solver.h"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/robot/arm_chain.h"
#include "baseplan/ik/ceres_refine.h"

namespace baseplan::ik {
namespace {

KDL::Frame toKdl(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

Eigen::Isometry3d fromKdl(const KDL::Frame& F) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = F.M(r, c);
    X.translation()[r] = F.p[r];
  }
  return X;
}

// Root offset as a fixed segment, then per arm joint a segment whose joint sits at the segment
// start and whose tip frame is the fixed offset to the next joint (or to the tip link).
KDL::Chain buildChain(const robot::ArmChain& arm) {
  KDL::Chain chain;
  const int n = arm.dof();
  chain.addSegment(KDL::Segment("root_offset", KDL::Joint(KDL::Joint::None),
                                toKdl(n > 0 ? arm.joints()[0].X_PrevJoint : arm.X_LastTip())));
  for (int i = 0; i < n; ++i) {
    const auto& j = arm.joints()[i];
    const KDL::Vector axis(j.axis.x(), j.axis.y(), j.axis.z());
    const KDL::Joint joint("arm_" + std::to_string(i), KDL::Vector::Zero(), axis,
                           j.prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis);
    const Eigen::Isometry3d next = i + 1 < n ? arm.joints()[i + 1].X_PrevJoint : arm.X_LastTip();
    chain.addSegment(KDL::Segment("arm_" + std::to_string(i), joint, toKdl(next)));
  }
  return chain;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t poseHash(const Eigen::Isometry3d& X, std::uint64_t seed) {
  std::uint64_t h = 1469598103934665603ULL ^ splitmix64(seed);  // FNV-1a over the bytes
  const Eigen::Matrix4d M = X.matrix();
  for (int k = 0; k < 16; ++k) {
    double v = M.data()[k];
    if (v == 0.0) v = 0.0;  // -0 and +0 hash alike
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &v, sizeof v);
    for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ULL;
  }
  return splitmix64(h);
}

}  // namespace

struct KdlIkSolver::Impl {
  explicit Impl(const robot::RobotModel& model) : arm(model), chain(buildChain(arm)) {}
  robot::ArmChain arm;
  KDL::Chain chain;
};

std::string KdlIkOptions::validate() const {
  if (max_solutions < 1) return "max_solutions must be >= 1, got " + std::to_string(max_solutions);
  if (max_attempts < 1) return "max_attempts must be >= 1, got " + std::to_string(max_attempts);
  if (max_iterations < 1)
    return "max_iterations must be >= 1, got " + std::to_string(max_iterations);
  if (std::string e =
          validateTipPoseWeights(orientation_weight, position_tolerance, orientation_tolerance);
      !e.empty())
    return e;
  if (!(distinct_tolerance > 0.0))
    return "distinct_tolerance must be positive, got " + std::to_string(distinct_tolerance);
  return {};
}

KdlIkSolver::KdlIkSolver(std::shared_ptr<const robot::RobotModel> model,
                         const KdlIkOptions& options)
    : model_(std::move(model)), options_(options) {
  if (!model_) throw InputError::field("KdlIkSolver", "model", "a robot model", "null");
  if (const std::string e = options_.validate(); !e.empty())
    throw InputError::field("KdlIkSolver", "options", "valid KdlIkOptions", e);
  impl_ = std::make_unique<const Impl>(*model_);
}

KdlIkSolver::~KdlIkSolver() = default;

int KdlIkSolver::kdlSegmentCount() const {
  return static_cast<int>(impl_->chain.getNrOfSegments());
}
int KdlIkSolver::kdlJointCount() const { return static_cast<int>(impl_->chain.getNrOfJoints()); }

Eigen::Isometry3d KdlIkSolver::kdlTipPose(const Eigen::VectorXd& q) const {
  if (q.size() != impl_->arm.dof())
    throw InputError::field("KdlIkSolver::kdlTipPose", "q",
                            std::to_string(impl_->arm.dof()) + " values", std::to_string(q.size()));
  KDL::ChainFkSolverPos_recursive fk(impl_->chain);
  KDL::JntArray jq(q.size());
  jq.data = q;
  KDL::Frame F;
  fk.JntToCart(jq, F);
  return fromKdl(F);
}

bool KdlIkSolver::forEachCandidate(
    const Eigen::Isometry3d& X_RootTip,
    const std::function<bool(const Eigen::VectorXd& q, std::uint32_t id)>& visit) const {
  const robot::ArmChain& arm = impl_->arm;
  const int n = arm.dof();
  if (!X_RootTip.matrix().allFinite()) return false;
  const double w = options_.orientation_weight;
  Eigen::Matrix<double, 6, 1> L;
  L << 1, 1, 1, w, w, w;
  // LMA stops when the weighted twist error norm is below eps: make it tighter than both
  // tolerances.
  const double eps =
      0.5 * std::min(options_.position_tolerance, w * options_.orientation_tolerance);
  KDL::ChainIkSolverPos_LMA lma(impl_->chain, L, eps, options_.max_iterations);
  const KDL::Frame goal = toKdl(X_RootTip);

  std::mt19937_64 rng(poseHash(X_RootTip, options_.seed));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  KDL::JntArray q_init(n), q_out(n);
  std::vector<Eigen::VectorXd> found;
  for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
    for (int i = 0; i < n; ++i) {
      const auto& j = arm.joints()[i];
      const double mid = j.continuous ? 0.0 : 0.5 * (j.lower + j.upper);
      q_init(i) = attempt == 0 ? mid : j.lower + (j.upper - j.lower) * unit(rng);
    }
    if (lma.CartToJnt(q_init, goal, q_out) < 0 && !q_out.data.allFinite()) continue;
    Eigen::VectorXd q = q_out.data;
    bool within = q.allFinite();
    for (int i = 0; i < n && within; ++i) {
      const auto& j = arm.joints()[i];
      if (j.continuous) {
        q[i] = wrapAngle(q[i]);
      } else if (!j.prismatic && (q[i] < j.lower || q[i] > j.upper)) {
        const double shifted = j.lower + std::fmod(q[i] - j.lower, 2.0 * M_PI) +
                               (std::fmod(q[i] - j.lower, 2.0 * M_PI) < 0.0 ? 2.0 * M_PI : 0.0);
        if (shifted <= j.upper)
          q[i] = shifted;
        else
          within = false;
      } else if (q[i] < j.lower || q[i] > j.upper) {
        within = false;
      }
    }
    if (!within) continue;
    // Judge by our own FK, not LMA's return code.
    const Eigen::Isometry3d X = arm.tipPose(q);
    if ((X.translation() - X_RootTip.translation()).norm() > options_.position_tolerance) continue;
    if (rotationLog(X_RootTip.linear().transpose() * X.linear()).norm() >
        options_.orientation_tolerance)
      continue;
    const bool duplicate = std::any_of(found.begin(), found.end(), [&](const Eigen::VectorXd& o) {
      for (int i = 0; i < n; ++i) {
        const double d =
            arm.joints()[i].prismatic ? std::abs(q[i] - o[i]) : std::abs(wrapAngle(q[i] - o[i]));
        if (d > options_.distinct_tolerance) return false;
      }
      return true;
    });
    if (duplicate) continue;
    found.push_back(q);
    if (visit(q, kNoConfigId)) return true;
    if (static_cast<int>(found.size()) >= options_.max_solutions) return false;
  }
  return false;
}

std::vector<Eigen::VectorXd> KdlIkSolver::solve(const Eigen::Isometry3d& X_RootTip) const {
  std::vector<Eigen::VectorXd> out;
  forEachCandidate(X_RootTip, [&](const Eigen::VectorXd& q, std::uint32_t) {
    out.push_back(q);
    return false;
  });
  return out;
}

}  // namespace baseplan::ik
