// Building the reachability database: sample the joint grid, FK every configuration, bin by voxel.
//
// Speed: FK is evaluated hierarchically — the transform up to joint i is computed once per prefix
// of samples and reused by all deeper samples — with the per-sample joint motions precomputed, so
// the innermost loop costs one rotation product, the rpy extraction and the binning. Memory: one
// 64-bit entry per configuration, (dense voxel number << 32 | configuration index), written at the
// configuration's own index, then stably radix-sorted on the voxel number (4 passes of 8 bits), so
// configurations within a voxel stay in index order and the result does not depend on threads.

#include <atomic>
#include <cassert>
#include <chrono>
#include <cmath>
#include <thread>

#include "baseplan/common/error.h"
#include "baseplan/common/pose.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/robot/arm_chain.h"

namespace baseplan::reach {
namespace {

struct Rt {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Rt operator*(const Rt& o) const { return {R * o.R, p + R * o.p}; }
};

Rt toRt(const Eigen::Isometry3d& X) { return {X.linear(), X.translation()}; }

// The dense numbering of the voxels a reach-bounded arm can occupy: mixed radix over the six voxel
// coordinates, x most significant, so dense order equals VoxelKey order.
struct DenseVoxels {
  std::array<int, 6> lo{}, n{};
  std::uint64_t size() const {
    std::uint64_t s = 1;
    for (int d = 0; d < 6; ++d) s *= n[d];
    return s;
  }
  std::uint32_t number(const std::array<int, 6>& c) const {
    std::uint64_t k = 0;
    for (int d = 0; d < 6; ++d) k = k * n[d] + (c[d] - lo[d]);
    return static_cast<std::uint32_t>(k);
  }
  VoxelCoords coords(std::uint32_t k) const {
    VoxelCoords v;
    for (int d = 5; d >= 0; --d) {
      v.c[d] = static_cast<int>(k % n[d]) + lo[d];
      k /= n[d];
    }
    return v;
  }
};

}  // namespace

std::string DbBuildOptions::validate() const {
  if (!(joint_step > 0) || !std::isfinite(joint_step))
    return "joint_step: expected a positive number";
  if (const std::string why = voxels.validate(); !why.empty()) return why;
  if (threads < 0) return "threads: expected 0 (all) or a positive count";
  return {};
}

std::shared_ptr<const ReachabilityDb> ReachabilityDb::build(
    std::shared_ptr<const robot::RobotModel> model, const DbBuildOptions& options,
    DbBuildSummary* summary) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!model) throw InputError("reachability database: build: expected a robot model, got null");
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("reachability database: build options: " + why);

  std::shared_ptr<ReachabilityDb> db(new ReachabilityDb());
  db->model_ = model;
  db->grid_ = JointGrid::forModel(*model, options.joint_step);
  db->voxels_ = options.voxels;
  const JointGrid& grid = db->grid_;
  const int dof = grid.dof();
  const std::uint64_t total = grid.size();

  // Fixed transforms between arm joints, from the model's flattened chain (robot/arm_chain.h):
  // A[i] takes the frame after arm joint i-1's motion to the frame of arm joint i before its motion
  // (A[0] from the root); A_tip from the last arm joint to the tip.
  const robot::ArmChain& chain = model->armChain();
  std::vector<Rt> A(dof);
  for (int i = 0; i < dof; ++i) A[i] = toRt(chain.joints()[i].X_PrevJoint);
  Rt A_tip = toRt(chain.X_LastTip());
  {
    // Bin the binning frame (see voxel_grid.h): a rotation on the right leaves the position alone.
    const Eigen::Vector3d& b = options.voxels.binning_rpy;
    A_tip.R = A_tip.R * rotationFromRpy(b[0], b[1], b[2]);
  }
  // B[i][s] = A[i] * motion of arm joint i at sample s.
  std::vector<std::vector<Rt>> B(dof);
  double reach_bound = A_tip.p.norm();
  for (int i = 0; i < dof; ++i) {
    const robot::ArmChain::ArmJoint& joint = chain.joints()[i];
    if (i > 0) reach_bound += A[i].p.norm();
    for (int s = 0; s < grid.count[i]; ++s) {
      Rt M;
      const double v = grid.value(i, s);
      if (joint.prismatic) {
        M.p = v * joint.axis;
      } else {
        M.R = Eigen::AngleAxisd(v, joint.axis).toRotationMatrix();
      }
      B[i].push_back(A[i] * M);
    }
  }
  // Prismatic arm joints extend the reach by their travel.
  for (int i = 0; i < dof; ++i)
    if (chain.joints()[i].prismatic)
      reach_bound += std::max(std::abs(chain.joints()[i].lower), std::abs(chain.joints()[i].upper));

  const double dx = options.voxels.xyz_resolution, da = options.voxels.rpy_resolution;
  DenseVoxels dense;
  const Eigen::Vector3d p0 = A[0].p;
  for (int d = 0; d < 3; ++d) {
    dense.lo[d] = static_cast<int>(std::floor((p0[d] - reach_bound) / dx)) - 1;
    dense.n[d] = static_cast<int>(std::floor((p0[d] + reach_bound) / dx)) + 2 - dense.lo[d];
  }
  dense.lo[3] = dense.lo[5] = static_cast<int>(std::floor(-M_PI / da)) - 1;
  dense.n[3] = dense.n[5] = static_cast<int>(std::floor(M_PI / da)) + 2 - dense.lo[3];
  dense.lo[4] = static_cast<int>(std::floor(-M_PI_2 / da)) - 1;
  dense.n[4] = static_cast<int>(std::floor(M_PI_2 / da)) + 2 - dense.lo[4];
  for (int d = 0; d < 6; ++d)
    if (dense.lo[d] < -500 || dense.lo[d] + dense.n[d] > 500)
      throw InputError("reachability database: voxel resolution too fine for the arm's reach of " +
                       std::to_string(reach_bound) + " m (over 500 voxels per axis side)");
  if (dense.size() > 0xffffffffull)
    throw InputError("reachability database: voxel resolution too fine: " +
                     std::to_string(dense.size()) + " possible voxels exceed 2^32");

  // Pass 1: FK of every configuration, in parallel over the samples of the first two joints.
  std::vector<std::uint64_t> entries(total);
  // Tasks enumerate the samples of the first one or two joints (never the innermost one).
  const int outer_joints = std::min(2, dof - 1);
  int outer = 1;
  for (int i = 0; i < outer_joints; ++i) outer *= grid.count[i];
  const std::uint64_t per_outer = total / outer;
  std::atomic<int> next_task{0}, done_tasks{0};
  const int threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  auto worker = [&]() {
    std::vector<Rt> T(dof);
    std::vector<int> s(dof, 0);
    for (int task; (task = next_task.fetch_add(1)) < outer;) {
      // Decode the outer samples, then walk the inner joints as an odometer.
      std::uint64_t index = static_cast<std::uint64_t>(task) * per_outer;
      for (int i = outer_joints - 1, rest = task; i >= 0; --i) {
        s[i] = rest % grid.count[i];
        rest /= grid.count[i];
      }
      const int first_inner = outer_joints;
      for (int i = first_inner; i < dof; ++i) s[i] = 0;
      for (int i = 0; i < dof; ++i) T[i] = (i > 0 ? T[i - 1] : Rt{}) * B[i][s[i]];
      const int last = dof - 1;
      for (;;) {
        // Innermost joint: all its samples.
        const Rt& parent = last > 0 ? T[last - 1] : Rt{};
        for (int k = 0; k < grid.count[last]; ++k, ++index) {
          const Rt tip = (parent * B[last][k]) * A_tip;
          const Eigen::Vector3d rpy = rpyFromRotation(tip.R);
          const std::array<int, 6> c = {
              voxelCoordinate(tip.p.x(), dx), voxelCoordinate(tip.p.y(), dx),
              voxelCoordinate(tip.p.z(), dx), angleVoxelCoordinate(rpy[0], da),
              voxelCoordinate(rpy[1], da),    angleVoxelCoordinate(rpy[2], da)};
          entries[index] = (static_cast<std::uint64_t>(dense.number(c)) << 32) | index;
        }
        // Advance the odometer over joints first_inner .. last-1.
        int i = last - 1;
        for (; i >= first_inner; --i) {
          if (++s[i] < grid.count[i]) break;
          s[i] = 0;
        }
        if (i < first_inner) break;
        for (int m = i; m < last; ++m) T[m] = (m > 0 ? T[m - 1] : Rt{}) * B[m][s[m]];
      }
      const int d = done_tasks.fetch_add(1) + 1;
      if (options.progress) options.progress(0.8 * d / outer, "forward kinematics");
    }
  };
  {
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& th : pool) th.join();
  }

  // Pass 2: stable LSD radix sort on the upper 32 bits.
  {
    std::vector<std::uint64_t> buffer(total);
    for (int pass = 0; pass < 4; ++pass) {
      const int shift = 32 + 8 * pass;
      std::array<std::uint64_t, 257> offsets{};
      for (std::uint64_t e : entries) ++offsets[((e >> shift) & 0xff) + 1];
      for (int b = 0; b < 256; ++b) offsets[b + 1] += offsets[b];
      for (std::uint64_t e : entries) buffer[offsets[(e >> shift) & 0xff]++] = e;
      entries.swap(buffer);
      if (options.progress) options.progress(0.8 + 0.05 * (pass + 1), "sorting by voxel");
    }
  }

  // Pass 3: the voxel table and the grouped configuration indices.
  db->owned_configs_.resize(total);
  std::uint32_t previous = 0;
  for (std::uint64_t i = 0; i < total; ++i) {
    const std::uint32_t number = static_cast<std::uint32_t>(entries[i] >> 32);
    if (i == 0 || number != previous) {
      db->owned_keys_.push_back(VoxelGrid::pack(dense.coords(number)));
      db->owned_offsets_.push_back(i);
      previous = number;
    }
    db->owned_configs_[i] = static_cast<ConfigIndex>(entries[i] & 0xffffffffu);
  }
  db->owned_offsets_.push_back(total);
  std::vector<std::uint64_t>().swap(entries);

  db->config_count_ = total;
  db->voxel_count_ = db->owned_keys_.size();
  db->keys_ = db->owned_keys_.data();
  db->offsets_ = db->owned_offsets_.data();
  db->configs_ = db->owned_configs_.data();
  db->computeExtents();
  if (options.progress) options.progress(1.0, "done");
  if (summary) {
    summary->poses = total;
    summary->voxels = db->voxel_count_;
    summary->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return db;
}

}  // namespace baseplan::reach
