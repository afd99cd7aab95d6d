#include "test_utils/test_paths.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace baseplan::test {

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
  return pattern;
}

}  // namespace baseplan::test
