#include "opencv_decode.h"

#include <dlfcn.h>

// For the declaration of cv::imdecode only: the library is not linked (opencv_decode.h).
#include <opencv2/imgcodecs.hpp>

#include "baseplan/common/error.h"

namespace baseplan::perception {
namespace {

using Imdecode = cv::Mat (*)(const cv::_InputArray&, int);
// The symbol of `cv::Mat cv::imdecode(cv::InputArray, int)` in the Itanium C++ ABI (GCC, Clang).
// The static_cast below fails to compile if the header no longer declares that overload.
constexpr const char* kImdecodeSymbol = "_ZN2cv8imdecodeERKNS_11_InputArrayEi";
[[maybe_unused]] constexpr auto kSameDeclaration = sizeof(static_cast<Imdecode>(&cv::imdecode));

struct Library {
  Imdecode imdecode = nullptr;
  std::string error;  // why it could not be loaded
};

Library load() {
  Library lib;
  // BASEPLAN_IMGCODECS_SONAME: the soname of the imgcodecs found at build time (CMakeLists.txt).
  void* handle = ::dlopen(BASEPLAN_IMGCODECS_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* e = ::dlerror();
    lib.error = e ? e : "dlopen failed";
    return lib;
  }
  lib.imdecode = reinterpret_cast<Imdecode>(::dlsym(handle, kImdecodeSymbol));
  if (lib.imdecode == nullptr) lib.error = std::string("no ") + kImdecodeSymbol + " in it";
  return lib;  // the library stays loaded until the process ends
}

}  // namespace

cv::Mat imdecodeOnDemand(const std::string& bytes, int imread_flags, const std::string& source) {
  static const Library lib = load();
  if (lib.imdecode == nullptr)
    throw InputError::field(source, "image decoder",
                            "OpenCV's imgcodecs (" BASEPLAN_IMGCODECS_SONAME ") for this format",
                            lib.error);
  const cv::Mat buffer(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data()));
  return lib.imdecode(buffer, imread_flags);
}

}  // namespace baseplan::perception
