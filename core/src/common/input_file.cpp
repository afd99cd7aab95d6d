#include "baseplan/common/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "baseplan/common/error.h"

namespace baseplan {
namespace {

std::string kindOf(const struct stat& st) {
  if (S_ISREG(st.st_mode)) return "a regular file";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISFIFO(st.st_mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "a special file";
}

[[noreturn]] void refuse(const std::string& path, const std::string& what,
                         const std::string& got) {
  throw InputError::field(path, "file", "a regular " + what, got);
}

}  // namespace

std::string formatBytes(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 30) && bytes % (std::size_t{1} << 30) == 0)
    return std::to_string(bytes >> 30) + " GiB";
  if (bytes >= (std::size_t{1} << 20) && bytes % (std::size_t{1} << 20) == 0)
    return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

std::string describePath(const std::string& path) {
  if (path.empty()) return "an empty path";
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    std::string kind = kindOf(st);
    struct stat lst {};
    if (::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode)) kind += " (through a link)";
    return kind;
  }
  const int err = errno;
  struct stat lst {};
  if (::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode)) {
    if (err == ELOOP) return "a loop of links";
    return "a link to a missing file";
  }
  if (err == ENOENT) return "no such file";
  if (err == ENOTDIR) return "no such file (a folder on the path is a file)";
  if (err == EACCES) return "a path that cannot be accessed (permission denied)";
  return std::string("a path that cannot be examined (") + std::strerror(err) + ")";
}

void requireRegularFile(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) refuse(path, what, describePath(path));
}

int openRegularFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  requireRegularFile(path, what);
  // O_NONBLOCK: should the path have become a FIFO since the check, open() must not wait for a
  // writer. It has no effect on regular files.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) refuse(path, what, std::string("a file that cannot be opened (") +
                                     std::strerror(errno) + ")");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const std::string kind = ::fstat(fd, &st) == 0 ? kindOf(st) : "a file that cannot be examined";
    ::close(fd);
    refuse(path, what, kind);
  }
  if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    ::close(fd);
    refuse(path, what + " of at most " + formatBytes(max_bytes),
           "a file of " + std::to_string(st.st_size) + " bytes");
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  return fd;
}

std::string readRegularFile(const std::string& path, const std::string& what,
                            std::size_t max_bytes) {
  const int fd = openRegularFile(path, what, max_bytes);
  std::string bytes;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = std::strerror(errno);
      ::close(fd);
      refuse(path, what, "a read error (" + why + ")");
    }
    if (n == 0) break;
    bytes.append(buffer, static_cast<std::size_t>(n));
    if (bytes.size() > max_bytes) {  // the file grew while it was read
      ::close(fd);
      refuse(path, what + " of at most " + formatBytes(max_bytes),
             "a file growing beyond that while it was read");
    }
  }
  ::close(fd);
  return bytes;
}

}  // namespace baseplan
