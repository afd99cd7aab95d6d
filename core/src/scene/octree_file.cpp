#include "baseplan/scene/octree_file.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "baseplan/common/error.h"
#include "baseplan/common/input_file.h"

namespace baseplan::scene {

namespace {

constexpr const char* kHeader = "# Octomap OcTree binary file";
// OcTree's depth: leaves lie at level 16 at most, so inner nodes at level 15 at most.
constexpr std::size_t kTreeDepth = 16;

// Skips to just after the next '\n' (or to the end).
void skipLine(std::istream& in) {
  char c = 0;
  while (in.get(c) && c != '\n') {
  }
}

}  // namespace

OcTreeFileInfo checkOcTreeBinary(const std::string& bytes, const std::string& source) {
  OcTreeFileInfo info;
  std::istringstream in(bytes);
  std::string first;
  std::getline(in, first);
  if (first.rfind(kHeader, 0) != 0)
    throw InputError::field(source, "header", std::string("a first line '") + kHeader + "'",
                            "'" + first.substr(0, 40) + "'");
  bool have_res = false, have_size = false, have_data = false;
  unsigned long long size = 0;
  std::string token;
  while (!have_data && in >> token) {
    if (token == "data") {
      have_data = true;
      skipLine(in);
    } else if (token[0] == '#') {
      skipLine(in);
    } else if (token == "id") {
      if (!(in >> info.id))
        throw InputError::field(source, "header.id", "a tree type name", "nothing");
    } else if (token == "res") {
      std::string text;
      in >> text;
      char* end = nullptr;
      info.resolution_m = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(info.resolution_m) ||
          info.resolution_m <= 0)
        throw InputError::field(source, "header.res", "a resolution > 0 m", "'" + text + "'");
      have_res = true;
    } else if (token == "size") {
      std::string text;
      in >> text;
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
          text.size() > 10 || (size = std::stoull(text)) > 0xffffffffULL)
        throw InputError::field(source, "header.size", "a node count (0 to 4294967295)",
                                "'" + text + "'");
      have_size = true;
    } else {
      skipLine(in);  // an unknown keyword: OctoMap skips its line too
    }
  }
  if (!have_data)
    throw InputError::field(source, "header", "a line 'data' before the node stream",
                            "the end of the file");
  if (info.id.empty()) throw InputError::field(source, "header.id", "an 'id' line", "none");
  if (!have_res) throw InputError::field(source, "header.res", "a 'res' line", "none");
  if (!have_size) throw InputError::field(source, "header.size", "a 'size' line", "none");
  const std::streampos at = in.tellg();
  info.data_offset = at < 0 ? bytes.size() : static_cast<std::size_t>(at);
  if (size == 0) return info;  // an empty tree: OctoMap reads no node stream

  // The node stream, depth first without recursion: per open inner node, its level and how many
  // of its inner children are still to be read.
  struct Open {
    std::size_t level;
    int inner_left;
  };
  std::size_t pos = info.data_offset;
  auto readNode = [&](std::size_t level) -> int {
    if (pos + 2 > bytes.size())
      throw InputError::field(source, "data",
                              "a complete node stream (" + std::to_string(size) + " nodes)",
                              "a truncated file (it ends inside node " +
                                  std::to_string(info.nodes) + ", at byte " +
                                  std::to_string(bytes.size()) + ")");
    int inner = 0;
    for (int half = 0; half < 2; ++half) {
      const auto b = static_cast<unsigned char>(bytes[pos + half]);
      for (int child = 0; child < 4; ++child) {
        const unsigned code = (b >> (2 * child)) & 3u;  // bit 2i: "free", bit 2i+1: "occupied"
        if (code == 0) continue;
        ++info.nodes;
        info.max_level = std::max(info.max_level, level + 1);
        if (code == 3) {
          if (level + 1 >= kTreeDepth)
            throw InputError::field(source, "data",
                                    "inner nodes at most " + std::to_string(kTreeDepth - 1) +
                                        " levels deep (OcTree depth " +
                                        std::to_string(kTreeDepth) + ")",
                                    "an inner node at level " + std::to_string(level + 1) +
                                        " (byte " + std::to_string(pos + half) + ")");
          ++inner;
        }
      }
    }
    pos += 2;
    return inner;
  };
  info.nodes = 1;  // the root
  std::vector<Open> open{{0, readNode(0)}};
  while (!open.empty()) {
    if (open.back().inner_left == 0) {
      open.pop_back();
      continue;
    }
    --open.back().inner_left;
    const std::size_t level = open.back().level + 1;
    open.push_back({level, readNode(level)});
    if (info.nodes > size)
      throw InputError::field(source, "header.size",
                              "the number of nodes in the stream", std::to_string(size) +
                                  " (the stream holds more)");
  }
  if (info.nodes != size)
    throw InputError::field(source, "header.size", "the number of nodes in the stream (" +
                                                       std::to_string(info.nodes) + ")",
                            std::to_string(size));
  return info;
}

std::unique_ptr<octomap::OcTree> readOcTreeFile(const std::string& path) {
  std::string bytes = readRegularFile(path, "OctoMap binary (.bt) file", kMaxOcTreeFileBytes);
  const OcTreeFileInfo info = checkOcTreeBinary(bytes, path);
  // The node stream only (the header is read above): OctoMap's readBinary would parse the header
  // again and print it on stderr.
  auto tree = std::make_unique<octomap::OcTree>(info.resolution_m);
  if (info.nodes > 0) {
    std::istringstream in(std::move(bytes));
    in.seekg(static_cast<std::streamoff>(info.data_offset));
    tree->readBinaryData(in);
  }
  if (tree->size() != info.nodes)  // cannot happen on checked bytes; kept as a guard
    throw InputError::field(path, "data", std::to_string(info.nodes) + " nodes",
                            std::to_string(tree->size()) + " read by OctoMap");
  return tree;
}

}  // namespace baseplan::scene
