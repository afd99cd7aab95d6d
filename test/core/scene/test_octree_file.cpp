// The checked OctoMap reader (scene/octree_file.h): trees OctoMap wrote read back with the same
// leaves and OctoMap's own node count; every truncation of a file, every byte of it flipped, and a
// table of broken headers and streams are refused with the file and the field named (a crafted
// deep file that would overflow OctoMap's recursive reader among them), never a crash.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <tuple>

#include "baseplan/common/error.h"
#include "baseplan/scene/octree_file.h"
#include "test_utils/test_paths.h"

namespace baseplan::scene {
namespace {

using ::testing::HasSubstr;

// A tree with occupied and free leaves at several levels (some pruned into bigger leaves).
octomap::OcTree sampleTree(int points, unsigned seed) {
  octomap::OcTree tree(0.05);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int i = 0; i < points; ++i) tree.updateNode(u(rng), u(rng), 0.5f * u(rng), i % 3 != 0);
  for (float x = 0.0f; x < 0.4f; x += 0.05f)  // a solid block, pruned into larger leaves
    for (float y = 0.0f; y < 0.4f; y += 0.05f)
      for (float z = 0.0f; z < 0.4f; z += 0.05f) tree.updateNode(x + 2.0f, y, z, true);
  tree.prune();
  return tree;
}

std::string bytesOf(const octomap::OcTree& tree) {
  std::ostringstream s;
  tree.writeBinaryConst(s);
  return s.str();
}

// (key, depth) -> occupied, over every leaf.
std::map<std::tuple<unsigned, unsigned, unsigned, unsigned>, bool> leaves(
    const octomap::OcTree& tree) {
  std::map<std::tuple<unsigned, unsigned, unsigned, unsigned>, bool> out;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey k = it.getKey();
    out[{k[0], k[1], k[2], it.getDepth()}] = tree.isNodeOccupied(*it);
  }
  return out;
}

std::string errorOf(const std::string& bytes) {
  try {
    checkOcTreeBinary(bytes, "t.bt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OcTreeFile, WhatOctoMapWroteReadsBackWithTheSameLeaves) {
  const std::string dir = test::makeTempDir();
  for (unsigned seed : {1u, 2u, 3u}) {
    const octomap::OcTree tree = sampleTree(400 * seed, seed);
    const std::string path = dir + "/map" + std::to_string(seed) + ".bt";
    ASSERT_TRUE(tree.writeBinaryConst(path));
    std::ifstream f(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    const OcTreeFileInfo info = checkOcTreeBinary(bytes, path);
    EXPECT_EQ(info.nodes, tree.size()) << "OctoMap's own node count";
    EXPECT_EQ(info.max_level, tree.getTreeDepth()) << "the random points' leaves are finest";
    EXPECT_DOUBLE_EQ(info.resolution_m, 0.05);
    EXPECT_EQ(info.id, "OcTree");
    const std::unique_ptr<octomap::OcTree> back = readOcTreeFile(path);
    EXPECT_EQ(back->size(), tree.size());
    EXPECT_EQ(leaves(*back), leaves(tree));
    EXPECT_GT(leaves(tree).size(), 300u);
  }
  // An empty tree: "size 0" and no node stream.
  const octomap::OcTree empty(0.1);
  EXPECT_EQ(checkOcTreeBinary(bytesOf(empty), "empty.bt").nodes, 0u);
}

TEST(OcTreeFile, EveryTruncationIsRefusedNamingTheData) {
  const std::string bytes = bytesOf(sampleTree(60, 7));
  const std::size_t data = checkOcTreeBinary(bytes, "t.bt").data_offset;
  ASSERT_GT(bytes.size(), data + 100);
  for (std::size_t n = data; n < bytes.size(); ++n) {
    const std::string e = errorOf(bytes.substr(0, n));
    ASSERT_THAT(e, HasSubstr("t.bt: data: expected a complete node stream")) << n << " bytes";
  }
  for (std::size_t n = 0; n < data; ++n) EXPECT_NE(errorOf(bytes.substr(0, n)), "") << n;
}

// Every byte of the node stream flipped in turn (and random bytes over the whole file): either the
// check refuses the file, or OctoMap reads the checked bytes to a tree with the counted nodes.
TEST(OcTreeFile, FlippedBytesAreRefusedOrReadConsistently) {
  const std::string bytes = bytesOf(sampleTree(60, 9));
  const std::size_t data = checkOcTreeBinary(bytes, "t.bt").data_offset;
  std::mt19937 rng(5);
  int refused = 0, read = 0;
  for (std::size_t i = 0; i < bytes.size() + 300; ++i) {
    std::string b = bytes;
    const std::size_t at = i < bytes.size() ? i : rng() % bytes.size();
    b[at] = static_cast<char>(i < bytes.size() ? ~b[at] : static_cast<char>(rng()));
    OcTreeFileInfo info;
    try {
      info = checkOcTreeBinary(b, "t.bt");
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("t.bt: ")) << at;
      ++refused;
      continue;
    }
    ++read;
    octomap::OcTree tree(0.1);
    std::istringstream in(b);
    ASSERT_TRUE(tree.readBinary(in)) << "byte " << at;
    EXPECT_EQ(tree.size(), info.nodes) << "byte " << at;
  }
  std::cout << "flipped: " << refused << " refused, " << read << " read (data at byte " << data
            << " of " << bytes.size() << ")\n";
  EXPECT_GT(refused, 0);
}

TEST(OcTreeFile, BrokenHeadersAndStreamsAreRefusedNamingTheField) {
  const std::string head = "# Octomap OcTree binary file\n";
  // 200,000 levels of a first child that is an inner node. OctoMap's reader (1.9) recurses once
  // per level: with this file it died of SIGSEGV (stack overflow) from 100,000 levels on, and it
  // accepted 60,000 levels (a tree 16 levels deep at most) as a valid tree.
  std::string deep;
  for (int i = 0; i < 200000; ++i) deep += std::string("\x03\x00", 2);
  const std::string leaf("\x01\x00", 2);  // a root whose first child is a free leaf
  struct Case {
    std::string name, bytes, expected;
  };
  const std::vector<Case> cases = {
      {"not a .bt", "hello\n", "t.bt: header: expected a first line"},
      {"no data line", head + "id OcTree\nsize 1\nres 0.1\n", "header: expected a line 'data'"},
      {"no id", head + "size 1\nres 0.1\ndata\n" + std::string(2, '\0'), "header.id"},
      {"no res", head + "id OcTree\nsize 1\ndata\n" + std::string(2, '\0'), "header.res"},
      {"res 0", head + "id OcTree\nsize 1\nres 0\ndata\n", "header.res: expected a resolution > 0"},
      {"res nan", head + "id OcTree\nsize 1\nres nan\ndata\n", "header.res"},
      {"res text", head + "id OcTree\nsize 1\nres 0.1m\ndata\n", "got '0.1m'"},
      {"no size", head + "id OcTree\nres 0.1\ndata\n" + std::string(2, '\0'), "header.size"},
      {"size negative", head + "id OcTree\nsize -1\nres 0.1\ndata\n", "header.size"},
      {"size 2^32", head + "id OcTree\nsize 4294967296\nres 0.1\ndata\n", "header.size"},
      {"size larger than the stream", head + "id OcTree\nsize 3\nres 0.1\ndata\n" + leaf,
       "header.size: expected the number of nodes in the stream (2), got 3"},
      {"size smaller than the stream", head + "id OcTree\nsize 1\nres 0.1\ndata\n" + leaf,
       "header.size"},
      {"no stream", head + "id OcTree\nsize 1\nres 0.1\ndata\n", "data: expected a complete"},
      {"deeper than 16 levels", head + "id OcTree\nsize 200001\nres 0.1\ndata\n" + deep,
       "an inner node at level 16"},
  };
  for (const Case& c : cases) EXPECT_THAT(errorOf(c.bytes), HasSubstr(c.expected)) << c.name;
  // A valid minimal file, with a comment and an unknown keyword, as OctoMap accepts it: a root
  // with one occupied leaf.
  const OcTreeFileInfo ok = checkOcTreeBinary(
      head + "# made by hand\nid OcTree\nsize 2\nres 0.1\ncolour none\ndata\n" + std::string("\x02\x00", 2), "t.bt");
  EXPECT_EQ(ok.nodes, 2u);
}

TEST(OcTreeFile, FilesThatAreNotThereOrNotRegularAreRefused) {
  const std::string dir = test::makeTempDir();
  auto errorOfFile = [](const std::string& p) -> std::string {
    try {
      readOcTreeFile(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(errorOfFile(dir + "/none.bt"),
              HasSubstr("none.bt: file: expected a regular OctoMap binary (.bt) file, got no such "
                        "file"));
  EXPECT_THAT(errorOfFile(dir), HasSubstr("got a directory"));
  EXPECT_THAT(errorOfFile("/dev/null"), HasSubstr("got a character device"));
}

}  // namespace
}  // namespace baseplan::scene
