#pragma once
// Reading an OctoMap binary tree file (.bt, the format of octomap::OcTree::writeBinary) that the
// user names (a scenario's `octomap:` key, a session's map), checked in full before OctoMap sees it.
//
// Why: OctoMap's own reader trusts the stream. It descends one C++ call per tree level, so a
// crafted file that nests inner nodes deeper than the tree's 16 levels overflows the stack; and at
// the end of a truncated file it goes on with the uninitialised bytes of its failed reads, which
// can do the same. Here the whole file is checked first, without recursion:
//   - header: the first line starts with "# Octomap OcTree binary file"; then, until a line
//     "data", the keywords "id <name>", "size <nodes>", "res <metres>" and "#" comments (other
//     keywords are skipped, as OctoMap does). id must be given, res finite and > 0;
//   - node stream: 2 bytes per inner node, 2 bits per child (00 none, 01 occupied leaf, 10 free
//     leaf, 11 inner node, whose own 2 bytes follow in depth-first order); the stream must not end
//     early, no inner node may lie below level 15 (leaves at 16 at most), and the number of nodes
//     (root included) must equal the header's size. Bytes after the stream are ignored, as OctoMap
//     ignores them.
// Only then is the tree built by OctoMap from the checked bytes. A file of more than
// kMaxOcTreeFileBytes is refused before it is read.

#include <cstddef>
#include <memory>
#include <string>

namespace octomap {
class OcTree;
}

namespace baseplan::scene {

inline constexpr std::size_t kMaxOcTreeFileBytes = std::size_t(1) << 30;  ///< 1 GiB

/// What the check of a .bt file's bytes found (plain data; no tree is built).
struct OcTreeFileInfo {
  std::string id;            ///< the header's id, e.g. "OcTree"
  double resolution_m = 0;   ///< the header's res
  std::size_t nodes = 0;     ///< nodes in the stream, root included (= the header's size)
  std::size_t max_level = 0; ///< deepest level that holds a node (root = 0)
  std::size_t data_offset = 0;  ///< byte offset of the node stream
};

/// Checks the bytes of a .bt file as described at the top. `source` names it in errors. Throws
/// InputError::field(source, "header" | "header.id" | "header.res" | "header.size" | "data", ...).
OcTreeFileInfo checkOcTreeBinary(const std::string& bytes, const std::string& source);

/// Reads and checks the file at `path`, then builds the tree. Throws InputError naming `path`:
/// field "file" (common/input_file.h's readRegularFile: no such file, a directory, FIFO or device,
/// larger than kMaxOcTreeFileBytes) or those of checkOcTreeBinary.
std::unique_ptr<octomap::OcTree> readOcTreeFile(const std::string& path);

}  // namespace baseplan::scene
