#include "baseplan/common/atomic_file.h"

#include <unistd.h>

#include <fstream>

#include "baseplan/common/error.h"

namespace fs = std::filesystem;

namespace baseplan {

fs::path stagingPath(const fs::path& target) {
  const fs::path t = fs::absolute(target).lexically_normal();
  const fs::path name = t.filename().empty() ? t.parent_path().filename() : t.filename();
  const fs::path folder = t.filename().empty() ? t.parent_path().parent_path() : t.parent_path();
  return folder / ("." + name.string() + ".baseplan-tmp-" + std::to_string(::getpid()));
}

void writeFileAtomic(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const fs::path tmp = stagingPath(path);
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

StagedFolder::StagedFolder(const std::string& target)
    : target_(fs::absolute(target).lexically_normal()), staged_(stagingPath(target)) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  std::error_code ec;
  fs::remove_all(staged_, ec);
  fs::create_directories(staged_, ec);
  if (ec)
    throw InputError::field(target, "folder", "a writable folder",
                            "cannot create " + staged_.string() + " (" + ec.message() + ")");
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staged_, ec);
}

void StagedFolder::commit() {
  std::error_code ec;
  const fs::path old = fs::path(staged_.string() + "-old");
  fs::remove_all(old, ec);
  const bool had_target = fs::exists(target_, ec);
  if (had_target) {
    fs::rename(target_, old, ec);
    if (ec)
      throw InputError::field(target_.string(), "folder", "a folder that can be replaced",
                              "cannot move it aside (" + ec.message() + ")");
  }
  fs::rename(staged_, target_, ec);
  if (ec) {
    std::error_code ignored;
    if (had_target) fs::rename(old, target_, ignored);
    throw InputError::field(target_.string(), "folder", "a writable folder",
                            "cannot rename " + staged_.string() + " (" + ec.message() + ")");
  }
  committed_ = true;
  fs::remove_all(old, ec);
}

}  // namespace baseplan
