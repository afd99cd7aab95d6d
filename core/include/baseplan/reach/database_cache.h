#pragma once
// A reachability database kept in a file: loaded when the file exists, otherwise built and saved
// there (atomically) so the next run only loads it.

#include <functional>
#include <memory>
#include <string>

#include "baseplan/reach/reachability_db.h"

namespace baseplan::reach {

struct CachedDb {
  std::shared_ptr<const ReachabilityDb> db;
  bool built = false;      ///< true: the file was missing and has been built now
  DbBuildSummary summary;  ///< of the build (when built)
  double seconds = 0.0;    ///< load or build + save [s]
};

/// Loads `path` for `model`; when the file does not exist, builds the database with `options`,
/// creates the folder and saves it to `path`. `notice` (may be empty) is told which happens before
/// it starts ("loading …" / "building … (not found)"). A file that exists but is corrupt, truncated
/// or built for another robot is refused with InputError (never silently rebuilt: the caller
/// decides).
CachedDb loadOrBuildDb(const std::string& path, std::shared_ptr<const robot::RobotModel> model,
                       const DbBuildOptions& options,
                       const std::function<void(const std::string&)>& notice = {});

}  // namespace baseplan::reach
