#include "baseplan/common/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "baseplan/common/error.h"
#include "baseplan/common/input_file.h"

namespace fs = std::filesystem;

namespace baseplan {
namespace {

constexpr const char* kTmpTag = ".baseplan-tmp-";

// The target as an absolute, normalised path without a trailing separator.
fs::path normalTarget(const fs::path& target) {
  fs::path t = fs::absolute(target).lexically_normal();
  if (t.filename().empty()) t = t.parent_path();
  return t;
}

// The path with every existing prefix's links resolved (for comparing with inputs).
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
  if (ec) r = fs::absolute(p).lexically_normal();
  if (r.filename().empty()) r = r.parent_path();
  return r;
}

// Whether `inner` is `outer` or lies below it (component-wise).
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin(), o = outer.begin();
  for (; o != outer.end(); ++o, ++i)
    if (i == inner.end() || *i != *o) return false;
  return true;
}

// Atomically exchanges two existing paths; false when the file system cannot (errno set).
bool exchange(const fs::path& a, const fs::path& b) {
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
}

bool processRuns(long pid) {
  if (pid <= 0) return true;  // not a pid we wrote: leave it
  if (pid == static_cast<long>(::getpid())) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
}

std::string quote(const fs::path& p) { return "\"" + p.string() + "\""; }

[[noreturn]] void refuseFolder(const fs::path& target, const std::string& got, bool force_helps) {
  throw InputError::field(
      target.string(), "output folder",
      "a new or empty folder, or a previous baseplan result (a folder with " +
          std::string(kResultMarker) + " listing everything in it)",
      got + (force_helps ? "; choose another output folder, or pass --force (the files already "
                           "there are kept, the inputs are never touched)"
                         : ""));
}

// The marker's list of a previous result folder; empty when there is no (readable) marker.
bool readManifest(const fs::path& folder, std::set<std::string>& listed) {
  const fs::path marker = folder / kResultMarker;
  std::error_code ec;
  if (!fs::is_regular_file(marker, ec)) return false;
  std::string text;
  try {
    text = readRegularFile(marker.string(), "result marker", kMaxTextFileBytes);
  } catch (const InputError&) {
    return false;
  }
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // the tool
  while (std::getline(in, line))
    if (!line.empty()) listed.insert(line);
  return true;
}

// The first entry of `folder` (recursively) that the manifest does not list, "" when none. Stops at
// the first one, so a large foreign folder costs little.
std::string firstUnlisted(const fs::path& folder, const std::set<std::string>* listed) {
  std::error_code ec;
  fs::recursive_directory_iterator it(folder, fs::directory_options::none, ec), end;
  if (ec) return "(unreadable: " + ec.message() + ")";
  for (; it != end; it.increment(ec)) {
    if (ec) return "(unreadable: " + ec.message() + ")";
    const fs::path rel = it->path().lexically_relative(folder);
    const std::string name = rel.generic_string();
    if (name == kResultMarker) continue;
    std::error_code e2;
    const bool dir = it->is_directory(e2) && !it->is_symlink(e2);
    if (!listed || !listed->count(dir ? name + "/" : name)) return name + (dir ? "/" : "");
  }
  return {};
}

enum class Mode { kCreate, kReplace, kReplaceFile, kMerge };

struct Decision {
  Mode mode = Mode::kCreate;
  std::vector<fs::path> inputs_inside;  ///< resolved inputs lying inside the target
};

Decision decideFolder(const fs::path& target, const OutputOptions& options) {
  Decision d;
  const fs::path t = resolved(target);
  for (const std::string& input : options.inputs) {
    if (input.empty()) continue;
    const fs::path in = resolved(input);
    if (in == t) refuseFolder(target, "an input of this run (" + quote(input) + ")", false);
    if (within(in, t)) d.inputs_inside.push_back(in);
    if (within(t, in) && !options.force)
      refuseFolder(target, "a path inside the input folder " + quote(input), true);
  }
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(target, ec);
  if (ec || link.type() == fs::file_type::not_found) return d;  // missing: created
  if (link.type() == fs::file_type::symlink) {
    if (!options.force) refuseFolder(target, "a symbolic link", true);
    d.mode = Mode::kReplaceFile;  // the link itself is replaced, never what it points to
    return d;
  }
  if (link.type() == fs::file_type::regular) {
    if (!options.force) refuseFolder(target, "a regular file", true);
    d.mode = Mode::kReplaceFile;
    return d;
  }
  if (link.type() != fs::file_type::directory)
    refuseFolder(target, describePath(target.string()), false);

  if (fs::is_empty(target, ec) && !ec) return d;  // an empty folder: renamed over
  std::set<std::string> listed;
  const bool marker = readManifest(target, listed);
  const std::string foreign = firstUnlisted(target, marker ? &listed : nullptr);
  if (foreign.empty()) {
    if (!d.inputs_inside.empty())
      refuseFolder(target,
                   "a previous result folder holding an input of this run (" +
                       quote(d.inputs_inside.front()) + "): replacing it would delete that input",
                   false);
    d.mode = Mode::kReplace;
    return d;
  }
  if (!options.force)
    refuseFolder(target,
                 std::string(marker ? "a folder holding files its " + std::string(kResultMarker) +
                                          " does not list (\""
                                    : "a non-empty folder that is not a baseplan result (\"") +
                     foreign + "\")",
                 true);
  d.mode = Mode::kMerge;
  return d;
}

void writeManifest(const fs::path& staged, const std::string& tool) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(staged)) {
    const std::string name = e.path().lexically_relative(staged).generic_string();
    if (name == kResultMarker) continue;
    names.push_back(e.is_directory() ? name + "/" : name);
  }
  std::sort(names.begin(), names.end());
  std::string text = "baseplan result written by " + tool +
                     " (the next run may replace this folder when it holds only these entries)\n";
  for (const std::string& n : names) text += n + "\n";
  writeFileAtomic((staged / kResultMarker).string(), text);
}

// Puts `from` (a staged entry) at `to`, which may exist: atomically exchanged, then the old entry
// (now at `from`) removed. Without RENAME_EXCHANGE, the old entry is moved aside to `aside` first
// (removeStaleStaging puts it back should the process die in between).
void putInPlace(const fs::path& from, const fs::path& to, const fs::path& aside) {
  std::error_code ec;
  const bool exists = fs::symlink_status(to, ec).type() != fs::file_type::not_found;
  if (!exists) {
    fs::rename(from, to, ec);
    if (ec)
      throw InputError::field(to.string(), "output", "a writable path",
                              "cannot rename " + from.string() + " (" + ec.message() + ")");
    return;
  }
  if (exchange(from, to)) {
    fs::remove_all(from, ec);
    return;
  }
  fs::remove_all(aside, ec);
  fs::rename(to, aside, ec);
  if (ec)
    throw InputError::field(to.string(), "output", "a path that can be replaced",
                            "cannot move it aside (" + ec.message() + ")");
  fs::rename(from, to, ec);
  if (ec) {
    std::error_code ignored;
    fs::rename(aside, to, ignored);
    throw InputError::field(to.string(), "output", "a writable path",
                            "cannot rename " + from.string() + " (" + ec.message() + ")");
  }
  fs::remove_all(aside, ec);
}

}  // namespace

fs::path stagingPath(const fs::path& target) {
  const fs::path t = normalTarget(target);
  return t.parent_path() / ("." + t.filename().string() + kTmpTag + std::to_string(::getpid()));
}

int removeStaleStaging(const fs::path& folder) {
  int removed = 0;
  std::error_code ec;
  fs::directory_iterator it(folder.empty() ? fs::path(".") : folder, ec), end;
  if (ec) return 0;
  std::vector<fs::path> stale;
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    const size_t tag = name.rfind(kTmpTag);
    if (name.empty() || name[0] != '.' || tag == std::string::npos || tag < 1) continue;
    std::string rest = name.substr(tag + std::strlen(kTmpTag));
    const bool old = rest.size() > 4 && rest.compare(rest.size() - 4, 4, "-old") == 0;
    if (old) rest.resize(rest.size() - 4);
    if (rest.empty() || rest.size() > 9 ||
        !std::all_of(rest.begin(), rest.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    if (processRuns(std::stol(rest))) continue;
    if (old) {  // an interrupted swap: the previous result goes back when nothing replaced it
      const fs::path target = it->path().parent_path() / name.substr(1, tag - 1);
      std::error_code e2;
      if (fs::symlink_status(target, e2).type() == fs::file_type::not_found) {
        fs::rename(it->path(), target, e2);
        if (!e2) continue;
      }
    }
    stale.push_back(it->path());
  }
  for (const fs::path& p : stale) {
    std::error_code e2;
    if (fs::remove_all(p, e2) > 0 && !e2) ++removed;
  }
  return removed;
}

void checkOutputFolder(const std::string& target, const OutputOptions& options) {
  if (target.empty()) throw InputError("output folder: expected a path, got an empty string");
  decideFolder(normalTarget(target), options);
}

void checkOutputFile(const std::string& target, const OutputOptions& options,
                     const std::function<bool(const std::string&)>& is_previous_result) {
  if (target.empty()) throw InputError("output file: expected a path, got an empty string");
  const fs::path t = normalTarget(target);
  const fs::path r = resolved(t);
  auto refuse = [&](const std::string& got, bool force_helps) {
    throw InputError::field(
        target, "output file", "a new file or a previous result of this tool",
        got + (force_helps ? "; choose another output file, or pass --force to replace it" : ""));
  };
  for (const std::string& input : options.inputs) {
    if (input.empty()) continue;
    const fs::path in = resolved(input);
    if (in == r) refuse("an input of this run (" + quote(input) + ")", false);
    if (within(in, r)) refuse("a folder holding an input of this run", false);
  }
  std::error_code ec;
  const fs::file_status st = fs::status(t, ec);
  if (fs::symlink_status(t, ec).type() == fs::file_type::not_found) return;
  if (st.type() == fs::file_type::not_found) return;  // a dangling link: replaced
  if (st.type() == fs::file_type::directory) refuse("a folder", false);
  if (st.type() != fs::file_type::regular) refuse(describePath(t.string()), false);
  if (is_previous_result && is_previous_result(t.string())) return;
  if (!options.force) refuse("a file this tool did not write", true);
}

void writeFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const fs::path tmp = stagingPath(path);
  removeStaleStaging(tmp.parent_path());
  try {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f)
      throw InputError::field(path, "file", "a writable path", "cannot create " + tmp.string());
    write(f);
    f.flush();
    if (!f)
      throw InputError::field(path, "file", "a writable path",
                              "writing " + tmp.string() + " failed (disk full or I/O error)");
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError::field(path, "file", "a writable path", "rename failed: " + ec.message());
  }
}

void writeFileAtomic(const std::string& path, const std::string& bytes) {
  writeFileAtomic(path, [&](std::ostream& out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
}

StagedFolder::StagedFolder(const std::string& target, OutputOptions options)
    : options_(std::move(options)) {
  checkOutputFolder(target, options_);
  target_ = normalTarget(target);
  staged_ = stagingPath(target_);
  std::error_code ec;
  fs::create_directories(target_.parent_path(), ec);
  if (ec)
    throw InputError::field(target, "output folder", "a path whose parent can be created",
                            ec.message());
  removeStaleStaging(target_.parent_path());
  fs::remove_all(staged_, ec);
  fs::create_directories(staged_, ec);
  if (ec)
    throw InputError::field(target, "output folder", "a writable folder",
                            "cannot create " + staged_.string() + " (" + ec.message() + ")");
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staged_, ec);
}

void StagedFolder::commit() {
  const Decision d = decideFolder(target_, options_);  // the target may have changed meanwhile
  try {
    writeManifest(staged_, options_.tool);
  } catch (const fs::filesystem_error& e) {
    throw InputError::field(target_.string(), "output folder", "a readable staged folder",
                            e.what());
  }
  const fs::path aside(staged_.string() + "-old");
  std::error_code ec;
  switch (d.mode) {
    case Mode::kCreate:
      fs::rename(staged_, target_, ec);  // over an empty folder too
      if (ec)
        throw InputError::field(target_.string(), "output folder", "a writable folder",
                                "cannot rename " + staged_.string() + " (" + ec.message() + ")");
      break;
    case Mode::kReplace:
    case Mode::kReplaceFile:
      putInPlace(staged_, target_, aside);
      break;
    case Mode::kMerge: {
      std::vector<fs::path> entries;
      for (const auto& e : fs::directory_iterator(staged_)) entries.push_back(e.path());
      std::sort(entries.begin(), entries.end());
      for (const fs::path& e : entries) {  // no entry that is or holds an input is replaced
        const fs::path dest = resolved(target_ / e.filename());
        for (const fs::path& in : d.inputs_inside)
          if (within(in, dest))
            refuseFolder(target_,
                         "a folder whose entry " + quote(e.filename()) +
                             " is or holds an input of this run (" + quote(in) + ")",
                         false);
      }
      for (const fs::path& e : entries) putInPlace(e, target_ / e.filename(), aside);
      fs::remove_all(staged_, ec);
      break;
    }
  }
  committed_ = true;
}

}  // namespace baseplan
