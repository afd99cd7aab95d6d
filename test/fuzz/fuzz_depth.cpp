// Fuzz harness: the depth readers (perception/depth_io.h: 16-bit PNG/TIFF, float TIFF, .npy;
// pcd_depth.h: PCD point clouds) on arbitrary bytes: a .npy when they start with the .npy magic, a
// PCD when they start with a letter or '#' (PCD headers are text), else an image file.
#include <cstring>

#include "baseplan/common/error.h"
#include "baseplan/perception/depth_io.h"
#include "baseplan/perception/pcd_depth.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = baseplan::fuzz::text(data, size);
  const bool npy = bytes.size() >= 6 && std::memcmp(bytes.data(), "\x93NUMPY", 6) == 0;
  const bool pcd = !bytes.empty() && (bytes[0] == '#' || (bytes[0] >= 'A' && bytes[0] <= 'Z'));
  try {
    const cv::Mat depth =
        pcd ? baseplan::perception::decodePcdDepth(bytes, "fuzz.pcd")
            : baseplan::perception::decodeDepth(bytes, npy ? "fuzz.npy" : "fuzz.png");
    (void)depth.total();
  } catch (const baseplan::InputError&) {
  }
  return 0;
}
