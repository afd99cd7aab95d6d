#include "baseplan/reach/database_cache.h"

#include <chrono>
#include <filesystem>

#include "baseplan/common/error.h"

namespace baseplan::reach {

CachedDb loadOrBuildDb(const std::string& path, std::shared_ptr<const robot::RobotModel> model,
                       const DbBuildOptions& options,
                       const std::function<void(const std::string&)>& notice) {
  const auto t0 = std::chrono::steady_clock::now();
  CachedDb out;
  if (std::filesystem::exists(path)) {
    if (notice) notice("loading the reachability database " + path);
    out.db = ReachabilityDb::load(path, model);
  } else {
    if (notice)
      notice("building the reachability database (" + path +
             " not found; it is saved there for the next runs)");
    out.db = ReachabilityDb::build(model, options, &out.summary);
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    std::error_code ec;
    if (!folder.empty()) std::filesystem::create_directories(folder, ec);
    if (ec)
      throw InputError(path + ": cannot create the folder " + folder.string() + ": " +
                       ec.message());
    out.db->save(path);
    out.built = true;
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace baseplan::reach
