// Saving, loading (mmap) and querying the reachability database. Building is in
// reachability_db_build.cpp.

#include "baseplan/reach/reachability_db.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/common/input_file.h"
#include "baseplan/robot/kinematics.h"

namespace baseplan::reach {
namespace {

constexpr char kMagic[8] = {'B', 'P', 'R', 'D', 'B', '\0', '\0', '\1'};
constexpr std::uint32_t kVersion = 2;  // 2: the robot record at the end (1 still loads)

// Fixed part of the header; the per-joint grid (JointRecord × dof) follows it.
struct FileHeader {
  char magic[8];
  std::uint32_t version;
  std::uint32_t dof;
  std::uint64_t robot_hash;
  double xyz_resolution;
  double rpy_resolution;
  double binning_rpy[3];  ///< the binning frame in the tip frame (voxel_grid.h)
  double torso_height;
  std::uint64_t voxel_count;
  std::uint64_t config_count;
  std::uint64_t checksum;  ///< FNV-1a 64 over the header (this field zero) and the payload
};
struct JointRecord {
  double first;
  double step;
  std::uint32_t count;
  std::uint32_t padding;
};
static_assert(sizeof(FileHeader) == 96, "unexpected header layout");
static_assert(sizeof(JointRecord) == 24, "unexpected joint record layout");

// FNV-1a over 64-bit words (a trailing partial word is zero-padded): fast enough to verify a
// several-hundred-megabyte file on every load.
struct Checksum {
  std::uint64_t h = 1469598103934665603ull;
  void add(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= bytes; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      h = (h ^ w) * 1099511628211ull;
    }
    if (i < bytes) {
      std::uint64_t w = 0;
      std::memcpy(&w, p + i, bytes - i);
      h = (h ^ w) * 1099511628211ull;
    }
  }
};

double torsoHeight(const robot::RobotModel& model) {
  const int j = model.jointIndex("torso_lift_joint");
  return j >= 0 ? model.heldJointValues()[j] : 0.0;
}

std::size_t headerBytes(std::uint32_t dof) {
  return sizeof(FileHeader) + dof * sizeof(JointRecord);
}

std::uint64_t payloadBytes(std::uint64_t voxels, std::uint64_t configs) {
  return voxels * 8 + (voxels + 1) * 8 + configs * 4;
}

constexpr std::uint64_t kMaxRecordBytes = 1 << 20;

// Bytes of the robot record trailer for a record of `length` bytes: padded text and its length.
std::uint64_t trailerBytes(std::uint64_t length) { return (length + 7) / 8 * 8 + 8; }

// The record's lines as field -> value ("held <joint>" fields for held values).
std::vector<std::pair<std::string, std::string>> recordFields(const std::string& record) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t at = 0;
  while (at < record.size()) {
    std::size_t end = record.find('\n', at);
    if (end == std::string::npos) end = record.size();
    const std::string line = record.substr(at, end - at);
    const std::size_t eq = line.find('=');
    if (eq != std::string::npos) out.emplace_back(line.substr(0, eq), line.substr(eq + 1));
    at = end + 1;
  }
  return out;
}

// The first field in which two robot records differ, as "field: expected <model's>, got <db's>".
std::string recordDifference(const std::string& model_record, const std::string& db_record) {
  const auto m = recordFields(model_record), d = recordFields(db_record);
  auto find = [](const auto& fields, const std::string& key) -> const std::string* {
    for (const auto& [k, v] : fields)
      if (k == key) return &v;
    return nullptr;
  };
  for (const auto* side : {&m, &d})
    for (const auto& [key, unused] : *side) {
      (void)unused;
      const std::string* a = find(m, key);
      const std::string* b = find(d, key);
      if (a && b && *a == *b) continue;
      const std::string name = key == "urdf_hash" ? "URDF (hash of its text)" : key;
      return name + ": expected " + (a ? *a : "none") + " (the robot given), got " +
             (b ? *b : "none") + " (the database's)";
    }
  return {};
}

void validateHeader(const std::string& path, const FileHeader& h,
                    const std::vector<JointRecord>& records) {
  auto refuse = [&](const std::string& field, const std::string& expected,
                    const std::string& got) {
    throw InputError::field(path, "corrupt layout: " + field, expected, got);
  };
  VoxelGrid voxels;
  voxels.xyz_resolution = h.xyz_resolution;
  voxels.rpy_resolution = h.rpy_resolution;
  voxels.binning_rpy = Eigen::Vector3d(h.binning_rpy[0], h.binning_rpy[1], h.binning_rpy[2]);
  if (const std::string why = voxels.validate(); !why.empty())
    refuse("voxel grid", "finite positive resolutions", why);
  if (!std::isfinite(h.torso_height))
    refuse("torso height", "a finite number", std::to_string(h.torso_height));
  double configurations = 1;
  for (std::size_t j = 0; j < records.size(); ++j) {
    const JointRecord& r = records[j];
    const std::string f = "joint " + std::to_string(j);
    if (!std::isfinite(r.first)) refuse(f + " first sample", "a finite number", "NaN or infinity");
    if (!(r.step > 0) || !std::isfinite(r.step))
      refuse(f + " step", "a finite positive step", std::to_string(r.step));
    if (r.count < 1 || r.count > 0x7fffffffu)
      refuse(f + " samples", "1 to 2^31 - 1", std::to_string(r.count));
    configurations *= r.count;
  }
  if (configurations != static_cast<double>(h.config_count) ||
      h.config_count > std::numeric_limits<ConfigIndex>::max())
    refuse("configuration count", "the product of the joint sample counts",
           std::to_string(h.config_count) + " (the product is " + std::to_string(configurations) +
               ")");
  if (h.config_count > 0 && h.voxel_count == 0)
    refuse("voxel count", "at least one voxel for " + std::to_string(h.config_count) +
                              " configurations",
           "0");
}

}  // namespace

ReachabilityDb::~ReachabilityDb() {
  if (mapping_) munmap(mapping_, mapping_bytes_);
}

std::uint64_t ReachabilityDb::fileBytes() const {
  return headerBytes(grid_.dof()) + payloadBytes(voxel_count_, config_count_) +
         trailerBytes(robotRecord(*model_).size());
}

void ReachabilityDb::save(const std::string& path) const {
  FileHeader header{};
  std::memcpy(header.magic, kMagic, 8);
  header.version = kVersion;
  header.dof = static_cast<std::uint32_t>(grid_.dof());
  header.robot_hash = model_->hash();
  header.xyz_resolution = voxels_.xyz_resolution;
  header.rpy_resolution = voxels_.rpy_resolution;
  for (int i = 0; i < 3; ++i) header.binning_rpy[i] = voxels_.binning_rpy[i];
  header.torso_height = torsoHeight(*model_);
  header.voxel_count = voxel_count_;
  header.config_count = config_count_;
  std::vector<JointRecord> records(grid_.dof());
  for (int j = 0; j < grid_.dof(); ++j)
    records[j] = {grid_.first[j], grid_.step[j], static_cast<std::uint32_t>(grid_.count[j]), 0};

  // The robot record, zero-padded to 8 bytes, then its length.
  const std::string record = robotRecord(*model_);
  std::string trailer = record;
  trailer.resize(trailerBytes(record.size()) - 8, '\0');
  const std::uint64_t record_length = record.size();
  trailer.append(reinterpret_cast<const char*>(&record_length), 8);

  // The checksum is FNV-1a over the file's 64-bit words in file order (checksum()): the configs'
  // odd last 4 bytes, if any, share a word with the trailer, so they are hashed together.
  Checksum sum;
  sum.add(&header, sizeof header);
  sum.add(records.data(), records.size() * sizeof(JointRecord));
  sum.add(keys_, voxel_count_ * 8);
  sum.add(offsets_, (voxel_count_ + 1) * 8);
  const std::uint64_t aligned = config_count_ / 2 * 2;
  sum.add(configs_, aligned * 4);
  std::string tail(reinterpret_cast<const char*>(configs_ + aligned), (config_count_ - aligned) * 4);
  tail += trailer;
  sum.add(tail.data(), tail.size());
  header.checksum = sum.h;

  writeFileAtomic(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(&header), sizeof header);
    out.write(reinterpret_cast<const char*>(records.data()), records.size() * sizeof(JointRecord));
    out.write(reinterpret_cast<const char*>(keys_), voxel_count_ * 8);
    out.write(reinterpret_cast<const char*>(offsets_), (voxel_count_ + 1) * 8);
    out.write(reinterpret_cast<const char*>(configs_), config_count_ * 4);
    out.write(trailer.data(), static_cast<std::streamsize>(trailer.size()));
  });
}

std::uint64_t ReachabilityDb::checksum(const void* file, std::size_t bytes) {
  if (bytes < sizeof(FileHeader)) return 0;
  FileHeader zeroed;
  std::memcpy(&zeroed, file, sizeof zeroed);
  zeroed.checksum = 0;
  Checksum sum;
  sum.add(&zeroed, sizeof zeroed);
  sum.add(static_cast<const unsigned char*>(file) + sizeof zeroed, bytes - sizeof zeroed);
  return sum.h;
}

std::size_t ReachabilityDb::checksumOffset() { return offsetof(FileHeader, checksum); }

std::string ReachabilityDb::robotRecord(const robot::RobotModel& model) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(model.urdfHash()));
  std::string r = "urdf_hash=" + std::string(hex) + "\n";
  r += "root_link=" + model.links()[model.rootLink()].name + "\n";
  r += "tip_link=" + model.links()[model.tipLink()].name + "\n";
  std::string arm;
  for (const std::string& n : model.armJointNames()) arm += (arm.empty() ? "" : ",") + n;
  r += "arm_joints=" + arm + "\n";
  const auto& arm_joints = model.armJoints();
  for (std::size_t j = 0; j < model.joints().size(); ++j) {
    const robot::Joint& joint = model.joints()[j];
    if (!joint.movable() ||
        std::find(arm_joints.begin(), arm_joints.end(), static_cast<int>(j)) != arm_joints.end())
      continue;
    char value[40];
    std::snprintf(value, sizeof value, "%.17g", model.heldJointValues()[j]);
    r += "held " + joint.name + "=" + value + "\n";
  }
  return r;
}

bool ReachabilityDb::isDatabaseFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) return false;  // before opening: a FIFO blocks
  std::ifstream in(path, std::ios::binary);
  char magic[8];
  return in.read(magic, 8) && std::memcmp(magic, kMagic, 8) == 0;
}

double ReachabilityDb::recordedTorsoHeight(const std::string& path) {
  const int fd = openRegularFile(path, "reachability database file",
                                 std::numeric_limits<std::size_t>::max());
  FileHeader header;
  std::size_t got = 0;
  while (got < sizeof header) {
    const ssize_t n = ::read(fd, reinterpret_cast<char*>(&header) + got, sizeof header - got);
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (got < sizeof header)
    throw InputError(path + ": not a reachability database or truncated: " + std::to_string(got) +
                     " bytes, the header alone needs " + std::to_string(sizeof(FileHeader)));
  if (std::memcmp(header.magic, kMagic, 8) != 0)
    throw InputError(path + ": not a baseplan reachability database (wrong magic number)");
  if (header.version != 1 && header.version != kVersion)
    throw InputError::field(path, "format version", "1 or " + std::to_string(kVersion),
                            std::to_string(header.version));
  if (!std::isfinite(header.torso_height))
    throw InputError::field(path, "torso height", "a finite number",
                            std::to_string(header.torso_height));
  return header.torso_height;
}

std::shared_ptr<const ReachabilityDb> ReachabilityDb::load(
    const std::string& path, std::shared_ptr<const robot::RobotModel> model) {
  if (!model) throw InputError(path + ": load: expected a robot model, got null");
  const int fd = openRegularFile(path, "reachability database file",
                                 std::numeric_limits<std::size_t>::max());
  struct stat st {};
  if (fstat(fd, &st) != 0) {
    ::close(fd);
    throw InputError(path + ": cannot stat the reachability database");
  }
  const std::size_t bytes = static_cast<std::size_t>(st.st_size);
  if (bytes < sizeof(FileHeader)) {
    ::close(fd);
    throw InputError(path + ": not a reachability database or truncated: " + std::to_string(bytes) +
                     " bytes, the header alone needs " + std::to_string(sizeof(FileHeader)));
  }
  void* map = mmap(nullptr, bytes, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (map == MAP_FAILED) throw InputError(path + ": cannot mmap the reachability database");

  std::shared_ptr<ReachabilityDb> db(new ReachabilityDb());
  db->mapping_ = map;
  db->mapping_bytes_ = bytes;
  const auto* base = static_cast<const unsigned char*>(map);
  FileHeader header;
  std::memcpy(&header, base, sizeof header);
  if (std::memcmp(header.magic, kMagic, 8) != 0)
    throw InputError(path + ": not a baseplan reachability database (wrong magic number)");
  if (header.version != 1 && header.version != kVersion)
    throw InputError::field(path, "format version", "1 or " + std::to_string(kVersion),
                            std::to_string(header.version));
  if (header.dof == 0 || header.dof > 64)
    throw InputError(path + ": corrupt header: dof " + std::to_string(header.dof));
  const std::size_t head = headerBytes(header.dof);
  if (header.voxel_count > bytes || header.config_count > bytes)
    throw InputError(path + ": corrupt header: voxel/configuration counts exceed the file size");
  std::uint64_t expected = head + payloadBytes(header.voxel_count, header.config_count);
  std::string db_record;  // version 2: the robot record at the end
  if (header.version >= 2) {
    std::uint64_t length = 0;
    if (bytes >= expected + 8) std::memcpy(&length, base + bytes - 8, 8);
    if (length > kMaxRecordBytes)
      throw InputError(path + ": truncated or corrupt: robot record of " + std::to_string(length) +
                       " bytes");
    if (bytes >= expected + trailerBytes(length))
      db_record.assign(reinterpret_cast<const char*>(base + expected), length);
    expected += trailerBytes(length);
  }
  if (bytes != expected)
    throw InputError(path + ": truncated or corrupt: the header announces " +
                     std::to_string(expected) + " bytes, the file has " + std::to_string(bytes));

  std::vector<JointRecord> records(header.dof);
  std::memcpy(records.data(), base + sizeof header, header.dof * sizeof(JointRecord));
  if (checksum(base, bytes) != header.checksum)
    throw InputError(path + ": corrupt: checksum mismatch (the file was damaged or modified)");
  // The checksum says the file is as written, not that the writer was right: every field the
  // queries rely on is checked too.
  validateHeader(path, header, records);

  const std::string model_record = robotRecord(*model);
  if (header.version >= 2 && db_record != model_record) {
    const std::string why = recordDifference(model_record, db_record);
    throw InputError(path + ": built for another robot: " +
                     (why.empty() ? "the robot records differ" : why));
  }
  if (header.robot_hash != model->hash())
    throw InputError(path +
                     ": built for another robot: the URDF, the chain or the held joint values "
                     "differ (database torso height " +
                     std::to_string(header.torso_height) + " m, model " +
                     std::to_string(torsoHeight(*model)) + " m)");
  if (static_cast<int>(header.dof) != model->armDof())
    throw InputError::field(path, "dof", std::to_string(model->armDof()),
                            std::to_string(header.dof));

  db->model_ = model;
  for (const JointRecord& r : records) {
    db->grid_.first.push_back(r.first);
    db->grid_.step.push_back(r.step);
    db->grid_.count.push_back(static_cast<int>(r.count));
  }
  if (db->grid_.size() != header.config_count)
    throw InputError(path + ": corrupt: joint grid size does not match the configuration count");
  db->voxels_.xyz_resolution = header.xyz_resolution;
  db->voxels_.rpy_resolution = header.rpy_resolution;
  db->voxels_.binning_rpy =
      Eigen::Vector3d(header.binning_rpy[0], header.binning_rpy[1], header.binning_rpy[2]);
  db->voxel_count_ = header.voxel_count;
  db->config_count_ = header.config_count;
  db->keys_ = reinterpret_cast<const VoxelKey*>(base + head);
  db->offsets_ = reinterpret_cast<const std::uint64_t*>(base + head + header.voxel_count * 8);
  db->configs_ = reinterpret_cast<const ConfigIndex*>(base + head + header.voxel_count * 16 + 8);
  db->validateLayout(path);
  db->computeExtents();
  return db;
}

void ReachabilityDb::validateLayout(const std::string& path) const {
  auto refuse = [&](const std::string& field, const std::string& expected,
                    const std::string& got) {
    throw InputError::field(path, "corrupt layout: " + field, expected, got);
  };
  // Voxels: keys strictly increasing (sorted, unique) and within the packed fields; offsets from 0
  // to N, strictly increasing (no empty voxel is stored).
  if (offsets_[0] != 0) refuse("offset of voxel 0", "0", std::to_string(offsets_[0]));
  if (offsets_[voxel_count_] != config_count_)
    refuse("final offset", std::to_string(config_count_) + " (the configuration count)",
           std::to_string(offsets_[voxel_count_]));
  for (std::uint64_t i = 0; i < voxel_count_; ++i) {
    if ((keys_[i] >> 60) != 0)
      refuse("key of voxel " + std::to_string(i), "a packed voxel key (top 4 bits zero)",
             std::to_string(keys_[i]));
    if (i > 0 && !(keys_[i - 1] < keys_[i]))
      refuse("key of voxel " + std::to_string(i),
             "keys sorted and unique (greater than voxel " + std::to_string(i - 1) + "'s)",
             std::to_string(keys_[i]) + " after " + std::to_string(keys_[i - 1]));
    if (!(offsets_[i] < offsets_[i + 1]))
      refuse("offset of voxel " + std::to_string(i + 1),
             "offsets increasing (every stored voxel holds a configuration)",
             std::to_string(offsets_[i + 1]) + " after " + std::to_string(offsets_[i]));
  }
  // The joint grid inside the model's joint limits (queries hand its values to IK as seeds).
  const Eigen::VectorXd lower = model_->armLower(), upper = model_->armUpper();
  for (int j = 0; j < grid_.dof(); ++j) {
    if (model_->armJointIsContinuous(j)) continue;
    const double last = grid_.value(j, grid_.count[j] - 1);
    const double tol = 1e-9 * (1 + std::abs(lower[j]) + std::abs(upper[j]));
    if (!(grid_.first[j] >= lower[j] - tol && last <= upper[j] + tol))
      refuse("joint " + std::to_string(j) + " samples",
             "values within the joint's limits [" + std::to_string(lower[j]) + ", " +
                 std::to_string(upper[j]) + "]",
             "[" + std::to_string(grid_.first[j]) + ", " + std::to_string(last) + "]");
  }
  // Configurations: each index of the joint grid exactly once (the build stores every one).
  std::vector<bool> seen(config_count_, false);
  for (std::uint64_t i = 0; i < config_count_; ++i) {
    const ConfigIndex c = configs_[i];
    if (c >= config_count_)
      refuse("configuration " + std::to_string(i),
             "an index of the joint grid (< " + std::to_string(config_count_) + ")",
             std::to_string(c));
    if (seen[c])
      refuse("configuration " + std::to_string(i), "each index of the joint grid once",
             std::to_string(c) + " a second time");
    seen[c] = true;
  }
  // A sample of configurations must lie in the voxel that holds them: their tip pose is computed
  // again. (A configuration on a voxel boundary may fall on either side by rounding, so a few
  // disagreements are allowed; a shuffled or forged table disagrees almost everywhere.)
  const int samples = static_cast<int>(std::min<std::uint64_t>(64, config_count_));
  int wrong = 0;
  for (int k = 0; k < samples; ++k) {
    const std::uint64_t i = config_count_ * static_cast<std::uint64_t>(k) / samples;
    const std::uint64_t v = static_cast<std::uint64_t>(
        std::upper_bound(offsets_, offsets_ + voxel_count_ + 1, i) - offsets_ - 1);
    const VoxelKey key = voxels_.keyOf(robot::tipPose(*model_, grid_.decode(configs_[i])));
    wrong += key != keys_[v];
  }
  if (wrong > samples / 4)
    refuse("voxel contents",
           "configurations whose tip pose lies in their voxel (checked on " +
               std::to_string(samples) + ")",
           std::to_string(wrong) + " elsewhere");
}

ConfigSpan ReachabilityDb::voxel(VoxelKey key) const {
  const VoxelKey* end = keys_ + voxel_count_;
  const VoxelKey* it = std::lower_bound(keys_, end, key);
  if (it == end || *it != key) return {};
  const std::size_t i = static_cast<std::size_t>(it - keys_);
  return {configs_ + offsets_[i], static_cast<std::size_t>(offsets_[i + 1] - offsets_[i])};
}

std::vector<ConfigIndex> ReachabilityDb::queryNeighbourhood(
    const Eigen::Isometry3d& X_RootTip) const {
  const VoxelCoords centre = voxels_.coordsOf(X_RootTip);
  std::vector<ConfigIndex> out;
  for (int code = 0; code < 729; ++code) {
    VoxelCoords v = centre;
    for (int d = 0, c = code; d < 6; ++d, c /= 3) v.c[d] += c % 3 - 1;
    const ConfigSpan span = voxel(VoxelGrid::pack(v));
    out.insert(out.end(), span.begin(), span.end());
  }
  return out;
}

std::vector<ConfigIndex> ReachabilityDb::queryFaceNeighbours(
    const Eigen::Isometry3d& X_RootTip) const {
  const VoxelCoords centre = voxels_.coordsOf(X_RootTip);
  std::vector<ConfigIndex> out;
  for (int d = 0; d < 6; ++d)
    for (int step : {-1, 1}) {
      VoxelCoords v = centre;
      v.c[d] += step;
      const ConfigSpan span = voxel(VoxelGrid::pack(v));
      out.insert(out.end(), span.begin(), span.end());
    }
  return out;
}

namespace {

// The 32 near neighbours of `centre` (see queryNearNeighbours), until visit returns true.
template <class Visit>
bool forEachNearNeighbour(const VoxelCoords& centre, Visit&& visit) {
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        VoxelCoords v = centre;
        v.c[0] += dx, v.c[1] += dy, v.c[2] += dz;
        if (visit(VoxelGrid::pack(v))) return true;
      }
  for (int d = 3; d < 6; ++d)
    for (int step : {-1, 1}) {
      VoxelCoords v = centre;
      v.c[d] += step;
      if (visit(VoxelGrid::pack(v))) return true;
    }
  return false;
}

}  // namespace

std::vector<ConfigIndex> ReachabilityDb::queryNearNeighbours(
    const Eigen::Isometry3d& X_RootTip) const {
  std::vector<ConfigIndex> out;
  forEachNearNeighbour(voxels_.coordsOf(X_RootTip), [&](VoxelKey key) {
    const ConfigSpan span = voxel(key);
    out.insert(out.end(), span.begin(), span.end());
    return false;
  });
  return out;
}

bool ReachabilityDb::anyNearNeighbour(const Eigen::Isometry3d& X_RootTip) const {
  return forEachNearNeighbour(voxels_.coordsOf(X_RootTip),
                              [&](VoxelKey key) { return !voxel(key).empty(); });
}

std::vector<VoxelKey> ReachabilityDb::voxelKeys() const { return {keys_, keys_ + voxel_count_}; }

void ReachabilityDb::computeExtents() {
  max_reach_xy_ = 0.0;
  min_z_ = 1e9;
  max_z_ = -1e9;
  const double dx = voxels_.xyz_resolution;
  for (std::uint64_t i = 0; i < voxel_count_; ++i) {
    const VoxelCoords v = VoxelGrid::unpack(keys_[i]);
    const double x = std::max(std::abs(v.c[0] * dx), std::abs((v.c[0] + 1) * dx));
    const double y = std::max(std::abs(v.c[1] * dx), std::abs((v.c[1] + 1) * dx));
    max_reach_xy_ = std::max(max_reach_xy_, std::hypot(x, y));
    min_z_ = std::min(min_z_, v.c[2] * dx);
    max_z_ = std::max(max_z_, (v.c[2] + 1) * dx);
  }
}

}  // namespace baseplan::reach
