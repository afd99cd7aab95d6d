#pragma once
// Opening input files safely: only regular files are read. A FIFO would block the reader forever, a
// device (/dev/zero) never ends, a directory is not a file; each is refused by name before anything
// is opened or allocated, and a file larger than the reader's limit is refused with the limit in
// the message. Symbolic links are followed (a link to a device is refused as that device).
//
// Every failure throws InputError "<path>: file: expected a regular <what>, got <what was found>".

#include <cstddef>
#include <string>

namespace baseplan {

/// What a path names, for error messages: "a regular file", "a directory", "a FIFO (named pipe)",
/// "a character device", "a block device", "a socket", "no such file", "a link to a missing file".
std::string describePath(const std::string& path);

/// Throws InputError unless `path` names a regular file (after following links). `what` names the
/// expected content in the message ("scenario YAML", "depth image"…).
void requireRegularFile(const std::string& path, const std::string& what);

/// Opens `path` for reading without blocking (a FIFO swapped in after the check cannot block),
/// checks again on the open descriptor that it is a regular file of at most `max_bytes`, and
/// returns the descriptor (the caller closes it). Throws InputError.
int openRegularFile(const std::string& path, const std::string& what, std::size_t max_bytes);

/// The whole content of a regular file of at most `max_bytes` bytes. Throws InputError.
std::string readRegularFile(const std::string& path, const std::string& what,
                            std::size_t max_bytes);

/// Limits of the readers [bytes]: text formats (YAML, URDF, JSON) and images.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{64} << 20;    // 64 MiB
inline constexpr std::size_t kMaxImageFileBytes = std::size_t{1} << 30;    // 1 GiB

/// "64 MiB", "1 GiB", "300 bytes": a byte count for messages.
std::string formatBytes(std::size_t bytes);

}  // namespace baseplan
