// Fuzz harness: the checked OctoMap reader (scene/octree_file.h). The input is a .bt file image.
// When the check accepts it, OctoMap builds the tree from it, and that tree must hold exactly the
// nodes the check counted (OctoMap's reader alone overflows the stack on deep or truncated files).
#include <octomap/OcTree.h>

#include "baseplan/common/error.h"
#include "baseplan/scene/octree_file.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = baseplan::fuzz::text(data, size);
  try {
    const baseplan::scene::OcTreeFileInfo info = baseplan::scene::checkOcTreeBinary(bytes, "in");
    const baseplan::fuzz::MemoryFile file(bytes);
    const std::unique_ptr<octomap::OcTree> tree = baseplan::scene::readOcTreeFile(file.path());
    if (tree->size() != info.nodes) __builtin_trap();
  } catch (const baseplan::InputError&) {
  }
  return 0;
}
