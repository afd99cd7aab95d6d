// Fuzz harness: the reachability database loader (reach/reachability_db.h). The input is a database
// file image; its checksum field is set to the checksum of the rest before loading, so the fuzzer
// reaches the layout checks behind the checksum (a file with a valid checksum but a wrong layout is
// exactly what they must refuse). The robot: Fetch with the torso at 0.38 m (the seed's).
#include <cstring>

#include "baseplan/common/error.h"
#include "baseplan/reach/reachability_db.h"
#include "baseplan/robot/robot_model.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using baseplan::reach::ReachabilityDb;
  static const auto model = [] {
    baseplan::robot::RobotModelOptions o;
    o.fixed_joint_values["torso_lift_joint"] = 0.38;
    return baseplan::robot::RobotModel::fromUrdfFile(
        baseplan::fuzz::sourcePath("data/robots/fetch/fetch.urdf"), o);
  }();
  std::string bytes = baseplan::fuzz::text(data, size);
  const std::size_t at = ReachabilityDb::checksumOffset();
  if (bytes.size() >= at + 8) {
    const std::uint64_t sum = ReachabilityDb::checksum(bytes.data(), bytes.size());
    std::memcpy(bytes.data() + at, &sum, 8);
  }
  try {
    const baseplan::fuzz::MemoryFile file(bytes);
    const auto db = ReachabilityDb::load(file.path(), model);
    const auto keys = db->voxelKeys();
    if (!keys.empty()) (void)db->voxel(keys.front());
    (void)db->query(Eigen::Isometry3d::Identity());
  } catch (const baseplan::InputError&) {
  }
  return 0;
}
