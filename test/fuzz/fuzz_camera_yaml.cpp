// Fuzz harness: the camera_info YAML reader (perception/camera_intrinsics.h) on arbitrary text.
#include "baseplan/common/error.h"
#include "baseplan/perception/camera_intrinsics.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto K =
        baseplan::perception::parseCameraIntrinsics(baseplan::fuzz::text(data, size), "camera.yaml");
    (void)K.backProject(0, 0, 1);
  } catch (const baseplan::InputError&) {
  }
  return 0;
}
