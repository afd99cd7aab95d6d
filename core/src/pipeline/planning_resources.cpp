#include "baseplan/pipeline/planning_resources.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "baseplan/common/format.h"
#include "baseplan/scene/collision_scene.h"

namespace baseplan::pipeline {

std::string DatabaseOptions::validate() const {
  const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(joint_step)) return "joint_step: expected > 0, got " + std::to_string(joint_step);
  if (!positive(xyz_resolution))
    return "xyz_resolution: expected > 0, got " + std::to_string(xyz_resolution);
  if (!positive(rpy_resolution))
    return "rpy_resolution: expected > 0, got " + std::to_string(rpy_resolution);
  if (threads < 0) return "threads: expected >= 0, got " + std::to_string(threads);
  return {};
}

namespace {

bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * (1 + std::abs(a) + std::abs(b)); }

// Throws InputError when the loaded database differs from a parameter the options state.
void checkStatedParameters(const reach::ReachabilityDb& db, const std::string& path,
                           const DatabaseOptions& o) {
  const std::string by = o.stated_by.empty() ? std::string("the options") : o.stated_by;
  if (o.check_joint_step) {
    const reach::JointGrid want = reach::JointGrid::forModel(db.model(), o.joint_step);
    const reach::JointGrid& got = db.jointGrid();
    bool same = want.dof() == got.dof();
    for (int j = 0; same && j < want.dof(); ++j)
      same = want.count[j] == got.count[j] && close(want.step[j], got.step[j]) &&
             close(want.first[j], got.first[j]);
    if (!same) {
      std::string steps;
      for (int j = 0; j < got.dof(); ++j) steps += (j ? ", " : "") + significant(got.step[j]);
      throw InputError::field(path, "joint step",
                              significant(o.joint_step) + " rad (stated by " + by + ")",
                              "a database of joint steps [" + steps +
                                  "] rad; use a database built with the stated step, or remove "
                                  "the stated step");
    }
  }
  if (o.check_xyz_resolution && !close(o.xyz_resolution, db.voxelGrid().xyz_resolution))
    throw InputError::field(path, "xyz_resolution",
                            significant(o.xyz_resolution) + " m (stated by " + by + ")",
                            significant(db.voxelGrid().xyz_resolution) + " m in the file");
  if (o.check_rpy_resolution && !close(o.rpy_resolution, db.voxelGrid().rpy_resolution))
    throw InputError::field(path, "rpy_resolution",
                            significant(o.rpy_resolution) + " rad (stated by " + by + ")",
                            significant(db.voxelGrid().rpy_resolution) + " rad in the file");
}

// An exclusive flock on a folder, released on destruction.
class FolderLock {
 public:
  FolderLock(const std::filesystem::path& folder, const DatabaseOptions& options,
             const std::string& path) {
    fd_ = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ < 0)
      throw InputError::field(path, "cache folder", "a folder that can be opened and locked",
                              folder.string() + " (" + std::strerror(errno) + ")");
    if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) return;
    if (errno != EWOULDBLOCK) fail(path, folder);
    if (options.notice)
      options.notice("waiting for another process building a database in " + folder.string());
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) fail(path, folder);
  }
  ~FolderLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  [[noreturn]] void fail(const std::string& path, const std::filesystem::path& folder) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    throw InputError::field(path, "cache folder", "a folder that can be locked",
                            folder.string() + " (" + why + ")");
  }
  int fd_ = -1;
};

}  // namespace

bool databaseNamed(const DatabaseOptions& o) {
  return (!o.path.empty() && !o.path_is_default) || o.check_joint_step || o.check_xyz_resolution ||
         o.check_rpy_resolution;
}

PlanningResources loadPlanningResources(std::shared_ptr<const robot::RobotModel> model,
                                        const DatabaseOptions& options) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("DatabaseOptions: " + why);
  if (!model) throw InputError("loadPlanningResources: expected a robot model, got null");
  const auto t0 = std::chrono::steady_clock::now();
  PlanningResources r;
  r.model = std::move(model);
  reach::DbBuildOptions build;
  build.joint_step = options.joint_step;
  build.voxels.xyz_resolution = options.xyz_resolution;
  build.voxels.rpy_resolution = options.rpy_resolution;
  build.threads = options.threads;
  build.progress = options.progress;
  if (!options.needed) return r;
  auto load = [&] {
    if (options.notice) options.notice("loading the reachability database " + options.path);
    r.db = reach::ReachabilityDb::load(options.path, r.model);
    checkStatedParameters(*r.db, options.path, options);
  };
  namespace fs = std::filesystem;
  std::error_code ec;
  if (options.path.empty()) {
    if (options.notice)
      options.notice("building an in-memory reachability database (joint step " +
                     std::to_string(options.joint_step) + " rad)");
    r.db = reach::ReachabilityDb::build(r.model, build, &r.build);
    r.db_built = true;
  } else if (!options.build_if_missing ||
             fs::symlink_status(options.path, ec).type() != fs::file_type::not_found) {
    load();  // also a FIFO, a folder… (refused by name)
  } else {
    const fs::path folder = fs::absolute(options.path).parent_path();
    fs::create_directories(folder, ec);
    if (ec)
      throw InputError(options.path + ": cannot create the folder " + folder.string() + ": " +
                       ec.message());
    const FolderLock lock(folder, options, options.path);
    removeStaleStaging(folder);  // killed builders' temporary files
    if (fs::symlink_status(options.path, ec).type() != fs::file_type::not_found) {
      load();  // another process built it while this one waited
    } else {
      if (options.notice)
        options.notice("building the reachability database (" + options.path +
                       " not found; it is saved there for the next runs)");
      r.db = reach::ReachabilityDb::build(r.model, build, &r.build);
      r.db->save(options.path);
      r.db_built = true;
    }
  }
  r.db_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

PlanningResources loadPlanningResources(const scene::Scenario& scenario,
                                        const DatabaseOptions& options) {
  if (const std::string why = options.validate(); !why.empty())
    throw InputError("DatabaseOptions: " + why);
  return loadPlanningResources(scene::loadScenarioRobot(scenario), options);
}

}  // namespace baseplan::pipeline
