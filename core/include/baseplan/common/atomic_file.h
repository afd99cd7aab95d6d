#pragma once
// Writing results so that nothing half-written is ever visible: a file is written beside its target
// under a temporary name and renamed over it; a folder is built beside its target and swapped into
// place. Every writer of the project goes through these two.
//
// Temporary names: "<folder>/.<name>.baseplan-tmp-<pid>" (hidden, and naming the process that
// writes it).

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace baseplan {

/// The temporary name beside `target` used by the writers below.
std::filesystem::path stagingPath(const std::filesystem::path& target);

/// Writes `bytes` to `path` atomically. Throws InputError (naming the path) when the file cannot
/// be written; no temporary file is left behind.
void writeFileAtomic(const std::string& path, const std::string& bytes);

/// Same, streaming: `write` writes the content to the stream (binary). A stream error or an
/// exception from `write` removes the temporary file and throws (InputError, or the exception).
void writeFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& write);

/// A folder built at stagingPath(target) and swapped into place by commit(): an existing target is
/// moved aside first and removed after the swap. Without commit() (an exception on the way) the
/// staged folder is removed on destruction and the target is untouched.
class StagedFolder {
 public:
  /// Creates the staged folder (and target's parent folders). Throws InputError when it cannot.
  explicit StagedFolder(const std::string& target);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// The folder to write into.
  const std::filesystem::path& path() const { return staged_; }
  const std::filesystem::path& target() const { return target_; }
  /// Swaps the staged folder into place. Throws InputError when the rename fails.
  void commit();

 private:
  std::filesystem::path target_, staged_;
  bool committed_ = false;
};

}  // namespace baseplan
