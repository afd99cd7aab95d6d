#pragma once
// Writing results so that nothing half-written is ever visible and nothing the run did not write is
// ever deleted. Every writer of the project goes through these.
//
//  - A file is written beside its target under a temporary name and renamed over it.
//  - A result folder is built beside its target (StagedFolder) and swapped into place. The folder
//    gets a marker file (kResultMarker) listing what it holds, which recognises it as a previous
//    baseplan result on the next run.
//
// Rules for an output folder (checkOutputFolder; an InputError, exit code 3, when refused):
//   missing or empty                        created / filled, atomically
//   a previous result (marker, and nothing  replaced whole, atomically (renameat2 RENAME_EXCHANGE;
//     in it the marker does not list)         the old result is removed after the swap)
//   any other folder (files the marker does refused; with force the result's entries are moved in
//     not list, or no marker)                 one by one (each atomically), the other files kept
//   a regular file                          refused; with force replaced by the folder
//   an input, a folder holding an input     refused, also with force
//   a path inside an input folder           refused; allowed with force (the inputs are untouched)
//   a FIFO, a device, a socket              refused
// Rules for an output file (checkOutputFile): a missing file or a previous result of the same
// writer (its recogniser says so) is replaced; another regular file is refused unless force; an
// input, a folder or a special file is always refused.
//
// Temporary names: "<folder>/.<name>.baseplan-tmp-<pid>" (hidden, naming the writing process; a
// replaced folder's old content briefly "...-<pid>-old"). Staging left behind by a process that no
// longer runs (killed) is removed by the next writer into the same folder (removeStaleStaging).

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace baseplan {

/// Name of the marker file in every committed result folder. Its first line names the tool; every
/// further line is one path (relative, '/'-separated; folders end in '/') the folder holds.
inline constexpr const char* kResultMarker = ".baseplan-result";

/// Where a result may be written (see the rules above).
struct OutputOptions {
  /// Allow a non-empty foreign folder (its other files are kept), a regular file (replaced) or a
  /// path inside an input folder. Never allows replacing or deleting an input.
  bool force = false;
  /// Files and folders the run reads; compared after resolving links.
  std::vector<std::string> inputs;
  /// Names the writer in the marker ("plan_session").
  std::string tool = "baseplan";
};

/// The temporary name beside `target` used by the writers below.
std::filesystem::path stagingPath(const std::filesystem::path& target);

/// Removes the staging files and folders of processes that no longer run from `folder` (a replaced
/// result whose swap was interrupted is put back first). Returns how many entries it removed.
/// Never throws; entries it cannot remove are left.
int removeStaleStaging(const std::filesystem::path& folder);

/// Throws InputError (naming the target, what was expected and found, and --force where it would
/// help) unless a result folder may be written at `target`. Tools call it before the work so that a
/// refused --out costs nothing; StagedFolder calls it again when it commits.
void checkOutputFolder(const std::string& target, const OutputOptions& options);

/// Same for a single output file; `is_previous_result(path)` says whether an existing regular file
/// is a previous result of this writer (e.g. a reachability database by its magic number).
void checkOutputFile(const std::string& target, const OutputOptions& options,
                     const std::function<bool(const std::string&)>& is_previous_result);

/// Writes `bytes` to `path` atomically. Throws InputError (naming the path) when the file cannot
/// be written; no temporary file is left behind.
void writeFileAtomic(const std::string& path, const std::string& bytes);

/// Same, streaming: `write` writes the content to the stream (binary). A stream error or an
/// exception from `write` removes the temporary file and throws (InputError, or the exception).
void writeFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& write);

/// A folder built at stagingPath(target) and put in place by commit() following the rules above.
/// Without commit() (an exception on the way) the staged folder is removed on destruction and the
/// target is untouched.
class StagedFolder {
 public:
  /// Checks the target (checkOutputFolder), removes stale staging beside it and creates the staged
  /// folder (and the target's parent folders). Throws InputError when it cannot.
  explicit StagedFolder(const std::string& target, OutputOptions options = {});
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// The folder to write into.
  const std::filesystem::path& path() const { return staged_; }
  const std::filesystem::path& target() const { return target_; }
  /// Writes the marker and puts the staged folder in place. Throws InputError when the target may
  /// no longer be written (checked again) or a rename fails; the target is then as it was.
  void commit();

 private:
  std::filesystem::path target_, staged_;
  OutputOptions options_;
  bool committed_ = false;
};

}  // namespace baseplan
