#pragma once
// Shared by the fuzz harnesses (test/fuzz): the repository's data folder and an in-memory file for
// loaders that take a path. Each harness defines LLVMFuzzerTestOneInput; only baseplan::InputError
// may come out of a loader (any other exception, a crash, a leak or a hang is a finding).

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace baseplan::fuzz {

/// Absolute path of a file of the repository (data/…).
inline std::string sourcePath(const std::string& relative) {
  return std::string(BASEPLAN_SOURCE_DIR) + "/" + relative;
}

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// An anonymous in-memory regular file holding some bytes, reachable as /proc/self/fd/<n>.
class MemoryFile {
 public:
  explicit MemoryFile(const std::string& bytes) {
    fd_ = ::memfd_create("baseplan_fuzz", MFD_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error("memfd_create failed");
    for (std::size_t done = 0; done < bytes.size();) {
      const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) throw std::runtime_error("memfd write failed");
      done += static_cast<std::size_t>(n);
    }
  }
  ~MemoryFile() { ::close(fd_); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  std::string path() const { return "/proc/self/fd/" + std::to_string(fd_); }

 private:
  int fd_ = -1;
};

}  // namespace baseplan::fuzz
