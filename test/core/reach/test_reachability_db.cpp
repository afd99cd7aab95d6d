// The reachability database on a coarse grid: every stored pose lies in its voxel, the query is
// complete against a brute-force scan, save/load round-trips, bad files are refused.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <random>
#include <regex>

#include "baseplan/common/error.h"
#include "baseplan/ik/db_ik_query.h"
#include "baseplan/reach/joint_grid.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/robot/kinematics.h"
#include "test_utils/fetch_model.h"
#include "test_utils/test_paths.h"

namespace baseplan::reach {
namespace {

using ::testing::HasSubstr;

std::shared_ptr<const robot::RobotModel> fetch(double torso = 0.0) {
  return test::fetchWithTorso(torso);
}

DbBuildOptions coarse() {
  DbBuildOptions options;
  options.joint_step = 0.8;  // 5 4 8 6 8 6 8 samples: 368,640 configurations
  options.voxels.xyz_resolution = 0.2;
  options.voxels.rpy_resolution = 0.5;
  return options;
}

class CoarseDb : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = fetch();
    DbBuildSummary summary;
    db_ = ReachabilityDb::build(model_, coarse(), &summary);
    summary_ = summary;
  }
  static std::shared_ptr<const robot::RobotModel> model_;
  static std::shared_ptr<const ReachabilityDb> db_;
  static DbBuildSummary summary_;
};
std::shared_ptr<const robot::RobotModel> CoarseDb::model_;
std::shared_ptr<const ReachabilityDb> CoarseDb::db_;
DbBuildSummary CoarseDb::summary_;

TEST(JointGridSize, ATooFineStepIsRefusedNamingTheSmallestThatFits) {
  // Fetch's 7 joints at 0.1 rad: about 8e11 configurations. The message names the smallest step
  // (to 0.01 rad) that fits in kMaxConfigurations: that step builds, 0.01 rad less does not.
  const auto model = test::fetchWithTorso();
  std::string message;
  try {
    JointGrid::forModel(*model, 0.1);
  } catch (const InputError& e) {
    message = e.what();
  }
  std::smatch m;
  ASSERT_TRUE(std::regex_search(message, m, std::regex(R"(for this arm's 7 joints \(([0-9.]+) rad or more fits\))")))
      << message;
  const double fits = std::stod(m[1]);
  EXPECT_LE(JointGrid::forModel(*model, fits).size(), kMaxConfigurations);
  EXPECT_THROW(JointGrid::forModel(*model, fits - 0.01), InputError);
}

TEST_F(CoarseDb, CountsAreConsistent) {
  EXPECT_EQ(summary_.poses, db_->jointGrid().size());
  EXPECT_EQ(db_->poseCount(), summary_.poses);
  EXPECT_EQ(db_->voxelCount(), summary_.voxels);
  std::uint64_t total = 0;
  for (VoxelKey key : db_->voxelKeys()) {
    const ConfigSpan span = db_->voxel(key);
    EXPECT_FALSE(span.empty());
    total += span.size;
  }
  EXPECT_EQ(total, db_->poseCount());
}

TEST_F(CoarseDb, EveryStoredPoseLiesInItsVoxel) {
  const auto keys = db_->voxelKeys();
  std::mt19937 rng(1);
  std::uniform_int_distribution<std::size_t> pick(0, keys.size() - 1);
  for (int i = 0; i < 300; ++i) {
    const VoxelKey key = keys[pick(rng)];
    const VoxelCoords v = VoxelGrid::unpack(key);
    for (ConfigIndex c : db_->voxel(key)) {
      const Pose6 p = fromIsometry(robot::tipPose(*model_, db_->configuration(c)));
      const Pose6 b = db_->voxelGrid().binningPose(robot::tipPose(*model_, db_->configuration(c)));
      ASSERT_TRUE(db_->voxelGrid().contains(v, p))
          << "configuration " << c << " binning pose " << b.x << " " << b.y << " " << b.z << " "
          << b.roll << " " << b.pitch << " " << b.yaw << " voxel " << v.c[0] << " " << v.c[1] << " "
          << v.c[2] << " " << v.c[3] << " " << v.c[4] << " " << v.c[5];
    }
  }
}

TEST_F(CoarseDb, QueryIsCompleteAgainstBruteForce) {
  // Brute force: FK every grid configuration (full FK of all links, an independent code path) and
  // group by voxel.
  std::map<VoxelKey, std::vector<ConfigIndex>> expected;
  robot::RobotData data(*model_);
  for (ConfigIndex c = 0; c < db_->poseCount(); ++c) {
    robot::forwardKinematics(*model_, data, db_->jointGrid().decode(c));
    expected[db_->voxelGrid().keyOf(data.X_RootLink[model_->tipLink()])].push_back(c);
  }
  EXPECT_EQ(expected.size(), db_->voxelCount());
  for (const auto& [key, configs] : expected) {
    const ConfigSpan span = db_->voxel(key);
    ASSERT_EQ(std::vector<ConfigIndex>(span.begin(), span.end()), configs);
  }
  // And a pose's query returns its voxel's configurations.
  const Eigen::Isometry3d X = robot::tipPose(*model_, db_->configuration(12345));
  const ConfigSpan span = db_->query(X);
  EXPECT_NE(std::find(span.begin(), span.end(), 12345u), span.end());
}

TEST_F(CoarseDb, NeighbourhoodContainsTheVoxelAndItsNeighbours) {
  const Eigen::Isometry3d X = robot::tipPose(*model_, db_->configuration(4242));
  const ConfigSpan centre = db_->query(X);
  const std::vector<ConfigIndex> all = db_->queryNeighbourhood(X);
  EXPECT_GT(all.size(), centre.size);
  for (ConfigIndex c : centre) EXPECT_NE(std::find(all.begin(), all.end(), c), all.end());
  const VoxelCoords v0 = db_->voxelGrid().coordsOf(X);
  for (ConfigIndex c : all) {
    const VoxelCoords v = db_->voxelGrid().coordsOf(robot::tipPose(*model_, db_->configuration(c)));
    for (int d = 0; d < 6; ++d) ASSERT_LE(std::abs(v.c[d] - v0.c[d]), 1);
  }
}

TEST_F(CoarseDb, IkQueryVisitsTheVoxelInOrderAndStopsEarly) {
  const ik::DbIkQuery query(db_);
  const Eigen::Isometry3d X = robot::tipPose(*model_, db_->configuration(777));
  const ConfigSpan span = db_->query(X);
  std::vector<std::uint32_t> seen;
  EXPECT_FALSE(query.forEachCandidate(X, [&](const Eigen::VectorXd& q, std::uint32_t id) {
    EXPECT_TRUE(q.isApprox(db_->configuration(id)));
    seen.push_back(id);
    return false;
  }));
  EXPECT_EQ(seen, std::vector<std::uint32_t>(span.begin(), span.end()));
  int visits = 0;
  EXPECT_TRUE(query.forEachCandidate(
      X, [&](const Eigen::VectorXd&, std::uint32_t) { return ++visits == 1; }));
  EXPECT_EQ(visits, 1);
  EXPECT_TRUE(query.mayHaveCandidates(X));
  EXPECT_FALSE(query.mayHaveCandidates(Eigen::Isometry3d(Eigen::Translation3d(5, 5, 5))));
}

TEST_F(CoarseDb, BuildDoesNotDependOnThreadCount) {
  DbBuildOptions one = coarse();
  one.threads = 1;
  const auto single = ReachabilityDb::build(model_, one);
  ASSERT_EQ(single->voxelKeys(), db_->voxelKeys());
  for (VoxelKey key : db_->voxelKeys()) {
    const ConfigSpan a = db_->voxel(key), b = single->voxel(key);
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end()));
  }
}

class DbFiles : public CoarseDb {
 protected:
  void SetUp() override {
    dir_ = test::makeTempDir("baseplan_db");
    path_ = dir_ + "/fetch.bpdb";
    db_->save(path_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string expectLoadError(const std::string& path, std::shared_ptr<const robot::RobotModel> m) {
    try {
      ReachabilityDb::load(path, m);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "load of " << path << " succeeded";
    return {};
  }
  std::vector<char> bytes() {
    std::ifstream in(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  void write(const std::string& path, const std::vector<char>& b) {
    std::ofstream(path, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
  }
  std::string dir_, path_;
};

TEST_F(DbFiles, RoundTripGivesIdenticalQueries) {
  EXPECT_EQ(std::filesystem::file_size(path_), db_->fileBytes());
  const auto loaded = ReachabilityDb::load(path_, model_);
  EXPECT_EQ(loaded->poseCount(), db_->poseCount());
  EXPECT_EQ(loaded->jointGrid().count, db_->jointGrid().count);
  EXPECT_EQ(loaded->voxelKeys(), db_->voxelKeys());
  for (VoxelKey key : db_->voxelKeys()) {
    const ConfigSpan a = db_->voxel(key), b = loaded->voxel(key);
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end()));
  }
  EXPECT_DOUBLE_EQ(loaded->maxHorizontalReach(), db_->maxHorizontalReach());
  // No temporary file is left beside the database.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir_))
    files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST_F(DbFiles, CorruptTruncatedAndForeignFilesAreRefused) {
  std::vector<char> b = bytes();
  std::vector<char> corrupt = b;
  corrupt[corrupt.size() / 2] ^= 0x5a;
  write(dir_ + "/corrupt.bpdb", corrupt);
  EXPECT_THAT(expectLoadError(dir_ + "/corrupt.bpdb", model_), HasSubstr("checksum mismatch"));

  write(dir_ + "/truncated.bpdb", std::vector<char>(b.begin(), b.begin() + b.size() - 100));
  EXPECT_THAT(expectLoadError(dir_ + "/truncated.bpdb", model_), HasSubstr("truncated"));

  write(dir_ + "/tiny.bpdb", std::vector<char>(b.begin(), b.begin() + 10));
  EXPECT_THAT(expectLoadError(dir_ + "/tiny.bpdb", model_), HasSubstr("truncated"));

  std::vector<char> magic = b;
  magic[0] = 'X';
  write(dir_ + "/magic.bpdb", magic);
  EXPECT_THAT(expectLoadError(dir_ + "/magic.bpdb", model_), HasSubstr("wrong magic"));

  std::vector<char> version = b;
  version[8] = 7;
  write(dir_ + "/version.bpdb", version);
  EXPECT_THAT(expectLoadError(dir_ + "/version.bpdb", model_),
              HasSubstr("format version: expected 1 or 2, got 7"));

  EXPECT_THAT(expectLoadError(path_, fetch(0.2)), HasSubstr("built for another robot"));
  EXPECT_THAT(expectLoadError(dir_ + "/missing.bpdb", model_),
              HasSubstr("missing.bpdb: file: expected a regular reachability database file, got "
                        "no such file"));
  // A FIFO is refused by name at once (opening it for reading would wait for a writer forever).
  const std::string fifo = dir_ + "/fifo.bpdb";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(expectLoadError(fifo, model_), HasSubstr("got a FIFO (named pipe)"));
  EXPECT_THAT(expectLoadError(dir_, model_), HasSubstr("got a directory"));
}

// The file records the robot (URDF hash, chain, held values) and names the field that differs.
TEST_F(DbFiles, AnotherRobotIsRefusedNamingTheField) {
  EXPECT_THAT(expectLoadError(path_, fetch(0.2)),
              HasSubstr("built for another robot: held torso_lift_joint: expected "
                        "0.20000000000000001 (the robot given), got 0 (the database's)"));
  robot::RobotModelOptions tip;
  tip.tip_link = "wrist_roll_link";
  const auto other = robot::RobotModel::fromUrdfFile(
      test::sourcePath("data/robots/fetch/fetch.urdf"), tip);
  EXPECT_THAT(expectLoadError(path_, other),
              HasSubstr("tip_link: expected wrist_roll_link (the robot given), got gripper_link"));
  EXPECT_THAT(ReachabilityDb::robotRecord(*model_),
              HasSubstr("root_link=base_link\ntip_link=gripper_link\narm_joints=shoulder_pan_joint,"
                        "shoulder_lift_joint,upperarm_roll_joint,elbow_flex_joint,"
                        "forearm_roll_joint,wrist_flex_joint,wrist_roll_joint\n"));
}

// A version-1 file (no robot record: the format before issue 16) still loads for its robot and is
// refused for another one by the robot hash.
TEST_F(DbFiles, VersionOneFilesStillLoad) {
  std::vector<char> b = bytes();
  std::uint64_t length = 0;
  std::memcpy(&length, b.data() + b.size() - 8, 8);
  ASSERT_EQ(length, ReachabilityDb::robotRecord(*model_).size());
  b.resize(b.size() - ((length + 7) / 8 * 8 + 8));
  const std::uint32_t one = 1;
  std::memcpy(b.data() + 8, &one, 4);
  const std::uint64_t sum = ReachabilityDb::checksum(b.data(), b.size());
  std::memcpy(b.data() + ReachabilityDb::checksumOffset(), &sum, 8);
  write(dir_ + "/v1.bpdb", b);
  const auto loaded = ReachabilityDb::load(dir_ + "/v1.bpdb", model_);
  EXPECT_EQ(loaded->voxelKeys(), db_->voxelKeys());
  EXPECT_THAT(expectLoadError(dir_ + "/v1.bpdb", fetch(0.2)),
              HasSubstr("built for another robot: the URDF, the chain or the held joint values"));
}

// Files whose checksum is right (recomputed after the change) but whose tables are not: each is
// refused with the reason (before this check they loaded and gave empty or wrong answers).
TEST_F(DbFiles, ValidChecksumButWrongLayoutIsRefused) {
  const std::vector<char> good = bytes();
  const std::uint64_t dof = db_->jointGrid().dof(), V = db_->voxelCount(), N = db_->poseCount();
  const std::size_t records = 96, keys = 96 + 24 * dof, offsets = keys + 8 * V,
                    configs = offsets + 8 * (V + 1);
  auto forged = [&](const std::function<void(std::vector<char>&)>& change) {
    std::vector<char> b = good;
    change(b);
    const std::uint64_t sum = ReachabilityDb::checksum(b.data(), b.size());
    std::memcpy(b.data() + ReachabilityDb::checksumOffset(), &sum, 8);
    write(dir_ + "/forged.bpdb", b);
    return expectLoadError(dir_ + "/forged.bpdb", model_);
  };
  auto u64 = [](std::vector<char>& b, std::size_t at) -> std::uint64_t& {
    return *reinterpret_cast<std::uint64_t*>(b.data() + at);
  };
  auto u32 = [](std::vector<char>& b, std::size_t at) -> std::uint32_t& {
    return *reinterpret_cast<std::uint32_t*>(b.data() + at);
  };
  auto f64 = [](std::vector<char>& b, std::size_t at) -> double& {
    return *reinterpret_cast<double*>(b.data() + at);
  };
  ASSERT_GT(V, 4u);
  {  // The forging itself is right: the unchanged file with its checksum recomputed loads.
    std::vector<char> b = good;
    const std::uint64_t sum = ReachabilityDb::checksum(b.data(), b.size());
    EXPECT_EQ(std::memcmp(&sum, b.data() + ReachabilityDb::checksumOffset(), 8), 0);
    write(dir_ + "/same.bpdb", b);
    EXPECT_NO_THROW(ReachabilityDb::load(dir_ + "/same.bpdb", model_));
  }

  EXPECT_THAT(forged([&](auto& b) { std::swap(u64(b, keys), u64(b, keys + 8)); }),
              HasSubstr("key of voxel 1: expected keys sorted and unique"));
  EXPECT_THAT(forged([&](auto& b) { u64(b, keys + 8) = u64(b, keys); }),
              HasSubstr("key of voxel 1: expected keys sorted and unique"));
  EXPECT_THAT(forged([&](auto& b) { u64(b, keys + 8 * (V - 1)) |= std::uint64_t{1} << 62; }),
              HasSubstr("expected a packed voxel key"));
  EXPECT_THAT(forged([&](auto& b) {  // reversed offsets
                std::reverse(reinterpret_cast<std::uint64_t*>(b.data() + offsets),
                             reinterpret_cast<std::uint64_t*>(b.data() + offsets) + V + 1);
              }),
              HasSubstr("offset of voxel 0: expected 0"));
  EXPECT_THAT(forged([&](auto& b) { std::swap(u64(b, offsets + 8), u64(b, offsets + 16)); }),
              HasSubstr("offset of voxel 2: expected offsets increasing"));
  EXPECT_THAT(forged([&](auto& b) { u32(b, configs) = static_cast<std::uint32_t>(N); }),
              HasSubstr("configuration 0: expected an index of the joint grid (< " +
                        std::to_string(N) + ")"));
  EXPECT_THAT(forged([&](auto& b) { u32(b, configs + 4) = u32(b, configs); }),
              HasSubstr("configuration 1: expected each index of the joint grid once"));
  EXPECT_THAT(forged([&](auto& b) {  // a permutation, but configurations in the wrong voxels
                std::mt19937 rng(3);
                auto* c = reinterpret_cast<std::uint32_t*>(b.data() + configs);
                std::shuffle(c, c + N, rng);
              }),
              HasSubstr("voxel contents: expected configurations whose tip pose lies in their "
                        "voxel"));
  EXPECT_THAT(forged([&](auto& b) { f64(b, records + 8) = 0.0; }),
              HasSubstr("joint 0 step: expected a finite positive step, got 0"));
  EXPECT_THAT(forged([&](auto& b) { f64(b, records + 8) = std::nan(""); }),
              HasSubstr("joint 0 step: expected a finite positive step"));
  EXPECT_THAT(forged([&](auto& b) { f64(b, records) = -100.0; }),
              HasSubstr("joint 0 samples: expected values within the joint's limits"));
  EXPECT_THAT(forged([&](auto& b) { u32(b, records + 16) += 1; }),
              HasSubstr("configuration count: expected the product of the joint sample counts"));
  EXPECT_THAT(forged([&](auto& b) { f64(b, 24) = 0.0; }),
              HasSubstr("voxel grid: expected finite positive resolutions"));
  EXPECT_THAT(forged([&](auto& b) { f64(b, 32) = std::nan(""); }),
              HasSubstr("voxel grid: expected finite positive resolutions"));
}

}  // namespace
}  // namespace baseplan::reach
