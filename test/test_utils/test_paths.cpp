#include "test_utils/test_paths.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace baseplan::test {
namespace {

/// The directories makeTempDir made in this process; its destructor (at exit) removes them.
/// A forked child that exits normally does not remove its parent's folders.
class TempDirRegistry {
 public:
  ~TempDirRegistry() {
    if (::getpid() != owner_) return;
    const bool keep = std::getenv("BASEPLAN_KEEP_TEST_DIRS") != nullptr;
    for (const std::string& dir : dirs_) {
      if (keep) {
        std::cerr << "kept test folder " << dir << "\n";
        continue;
      }
      std::error_code ignored;  // a folder a test removed itself is fine
      std::filesystem::remove_all(dir, ignored);
    }
  }
  void add(const std::string& dir) {
    const std::lock_guard<std::mutex> lock(mutex_);
    dirs_.push_back(dir);
  }

 private:
  const pid_t owner_ = ::getpid();
  std::mutex mutex_;
  std::vector<std::string> dirs_;
};

TempDirRegistry& tempDirRegistry() {
  static TempDirRegistry registry;
  return registry;
}

}  // namespace

std::string sourcePath(const std::string& relative) {
  return (std::filesystem::path(BASEPLAN_SOURCE_DIR) / relative).string();
}

std::string sharedDataPath(const std::string& relative) {
  const std::filesystem::path p = std::filesystem::path(BASEPLAN_SHARED_DATA_DIR) / relative;
  return std::filesystem::exists(p) ? std::filesystem::canonical(p).string() : std::string();
}

std::string makeTempDir(const std::string& prefix) {
  std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
  tempDirRegistry().add(pattern);
  return pattern;
}

}  // namespace baseplan::test
