#pragma once
// The reachability database of the paper (section IV-A): every configuration of a uniform joint
// grid, binned by the 6D voxel of its tip pose, so that a pose's voxel lists many diverse
// approximate IK solutions (the paper's "IK query").
//
// Frame: tip poses are in the robot's root frame (base_link), with the torso held at the model's
// fixed value (recorded in the file). Immutable once built or loaded; share as shared_ptr<const
// ...>; all queries are const and thread-safe.
//
// File format (little-endian), version 2:
//   header   magic "BPRDB\0\0\1", version, robot hash (RobotModel::hash), joint grid (dof, per
//   joint
//            first/step/count), voxel resolutions and binning frame, torso height, voxel count V,
//            configuration count N, checksum (FNV-1a 64 over everything after the header)
//   voxels   V entries {VoxelKey key; uint64 offset} sorted by key, then one sentinel offset = N
//   configs  N ConfigIndex (4 bytes each), grouped by voxel in key order
//   robot    (version 2) the robot record (robotRecord: URDF hash, root and tip links, arm joints,
//            held joint values as text), zero-padded to 8 bytes, then its length as a uint64
// A file built for another robot is refused naming the first field that differs (e.g. "held joint
// torso_lift_joint: expected 0.2 (the robot given), got 0.38 (the database's)"). Version 1 files
// (no robot record) still load when the robot hash matches; on a mismatch they are refused with
// the torso heights, the one held value they recorded.
// Written to a temporary file beside it and renamed (common/atomic_file.h), so no half-written
// database is ever visible. Loaded with mmap; a missing, truncated or corrupt file, a wrong magic
// or version, or a file built for another robot is refused with an InputError naming the file and
// the problem. The checksum only says the file is as written, so the layout is checked too and a
// file is refused naming the reason: finite positive resolutions and joint steps, joint samples
// within the model's limits, the configuration count equal to the joint grid's, keys sorted, unique
// and packed, offsets from 0 to N strictly increasing, every configuration index of the grid
// exactly once, and a sample of configurations whose tip pose lies in their voxel.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "baseplan/reach/joint_grid.h"
#include "baseplan/reach/voxel_grid.h"
#include "baseplan/robot/robot_model.h"

namespace baseplan::reach {

struct DbBuildOptions {
  double joint_step = 0.35;  ///< [rad] (the paper); see JointGrid for the sample placement
  VoxelGrid voxels;          ///< default 0.1 m / 0.26 rad (the paper)
  int threads = 0;           ///< 0: all hardware threads
  /// Called now and then with the fraction done in [0, 1] and a stage name; may be empty.
  std::function<void(double fraction, const char* stage)> progress;

  std::string validate() const;
};

struct DbBuildSummary {
  std::uint64_t poses = 0;   ///< configurations sampled (all are stored)
  std::uint64_t voxels = 0;  ///< non-empty voxels
  double seconds = 0.0;      ///< wall time of the build
};

/// A contiguous run of configuration indices inside the database (valid while the database lives).
struct ConfigSpan {
  const ConfigIndex* data = nullptr;
  std::size_t size = 0;
  const ConfigIndex* begin() const { return data; }
  const ConfigIndex* end() const { return data + size; }
  bool empty() const { return size == 0; }
};

class ReachabilityDb {
 public:
  ~ReachabilityDb();
  ReachabilityDb(const ReachabilityDb&) = delete;
  ReachabilityDb& operator=(const ReachabilityDb&) = delete;

  /// Samples the joint grid of `model`'s arm, computes each tip pose and bins it.
  static std::shared_ptr<const ReachabilityDb> build(std::shared_ptr<const robot::RobotModel> model,
                                                     const DbBuildOptions& options,
                                                     DbBuildSummary* summary = nullptr);
  /// Writes the database atomically (temporary file + rename). Throws InputError on I/O failure.
  void save(const std::string& path) const;
  /// Maps a database file; `model` must be the robot it was built for (hash compared). Only a
  /// regular file is opened (common/input_file.h).
  static std::shared_ptr<const ReachabilityDb> load(const std::string& path,
                                                    std::shared_ptr<const robot::RobotModel> model);
  /// The robot record a version-2 file holds: lines "field=value" for urdf_hash (hex), root_link,
  /// tip_link, arm_joints (comma-separated, root first) and one "held <joint>=<value>" per movable
  /// joint that is not an arm joint (value printed to 17 significant digits, rad or m).
  static std::string robotRecord(const robot::RobotModel& model);
  /// The torso height [m] a database file records in its header (the value of the model's
  /// torso_lift_joint it was built with; 0 for a robot without one), read without a robot model
  /// so that a tool can load the robot the file was built for. The rest of the file is checked
  /// by load(). Throws InputError (not a regular file, too short, wrong magic, unknown version,
  /// a torso height that is not finite).
  static double recordedTorsoHeight(const std::string& path);
  /// Whether `path` is a regular file starting with the database's magic number (a previous
  /// result that may be replaced).
  static bool isDatabaseFile(const std::string& path);
  /// The checksum field's value for the file image `file` of `bytes` bytes (the field itself taken
  /// as zero), and the field's byte offset: for tools and tests that write files by hand.
  static std::uint64_t checksum(const void* file, std::size_t bytes);
  static std::size_t checksumOffset();

  const robot::RobotModel& model() const { return *model_; }
  std::shared_ptr<const robot::RobotModel> modelPtr() const { return model_; }
  const JointGrid& jointGrid() const { return grid_; }
  const VoxelGrid& voxelGrid() const { return voxels_; }
  std::uint64_t poseCount() const { return config_count_; }
  std::uint64_t voxelCount() const { return voxel_count_; }
  /// Bytes of the file this database saves to (header + tables).
  std::uint64_t fileBytes() const;

  /// The paper's IK query: the configurations whose tip pose lies in the voxel of X_RootTip.
  ConfigSpan query(const Eigen::Isometry3d& X_RootTip) const {
    return voxel(voxels_.keyOf(X_RootTip));
  }
  /// Configurations of one voxel (empty span when the voxel holds none). O(log V).
  ConfigSpan voxel(VoxelKey key) const;
  /// Configurations of the voxel of X_RootTip and its 3^6 - 1 neighbours (±1 in every coordinate).
  std::vector<ConfigIndex> queryNeighbourhood(const Eigen::Isometry3d& X_RootTip) const;
  /// Configurations of the 12 voxels that share a face with the voxel of X_RootTip (±1 in exactly
  /// one coordinate), not the voxel itself: the nearest neighbours, 12 look-ups instead of 728.
  std::vector<ConfigIndex> queryFaceNeighbours(const Eigen::Isometry3d& X_RootTip) const;
  /// Configurations of the 32 voxels next to the voxel of X_RootTip that a small change of the tip
  /// pose reaches first: the 26 of the 3 x 3 x 3 position block around it with the same orientation
  /// coordinates, and the 6 orientation face neighbours. Not the voxel itself.
  std::vector<ConfigIndex> queryNearNeighbours(const Eigen::Isometry3d& X_RootTip) const;
  /// Whether any of those 32 voxels holds a configuration (stops at the first that does).
  bool anyNearNeighbour(const Eigen::Isometry3d& X_RootTip) const;

  /// Joint values of a configuration (size armDof()).
  Eigen::VectorXd configuration(ConfigIndex index) const { return grid_.decode(index); }

  /// Horizontal reach: the largest distance from the root's z axis of any voxel's far corner [m],
  /// and the z range of the voxels [m]. Used to size the base grid around a tray.
  double maxHorizontalReach() const { return max_reach_xy_; }
  double minZ() const { return min_z_; }
  double maxZ() const { return max_z_; }

  /// Keys of all non-empty voxels, sorted (V entries).
  std::vector<VoxelKey> voxelKeys() const;

 private:
  ReachabilityDb() = default;
  void computeExtents();
  /// After load: throws InputError naming `path` and the reason when the tables are inconsistent.
  void validateLayout(const std::string& path) const;

  std::shared_ptr<const robot::RobotModel> model_;
  JointGrid grid_;
  VoxelGrid voxels_;
  std::uint64_t voxel_count_ = 0;
  std::uint64_t config_count_ = 0;
  // Either owned vectors (after build) or views into an mmap'ed file (after load).
  std::vector<VoxelKey> owned_keys_;
  std::vector<std::uint64_t> owned_offsets_;
  std::vector<ConfigIndex> owned_configs_;
  const VoxelKey* keys_ = nullptr;
  const std::uint64_t* offsets_ = nullptr;  ///< voxel_count_ + 1 entries
  const ConfigIndex* configs_ = nullptr;
  void* mapping_ = nullptr;
  std::size_t mapping_bytes_ = 0;
  double max_reach_xy_ = 0.0, min_z_ = 0.0, max_z_ = 0.0;
};

}  // namespace baseplan::reach
