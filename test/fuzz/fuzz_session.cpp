// Fuzz harness: the session loader (io/session.h) on arbitrary YAML text as the session.yaml of
// data/sessions/demo_regular (its scenario, camera and images are there). BASEPLAN_CACHE_DIR is
// pointed at a folder that is never written (the loader only computes the default database path).
#include <cstdlib>

#include "baseplan/common/error.h"
#include "baseplan/io/session.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string dir = [] {
    ::setenv("BASEPLAN_CACHE_DIR", "/nonexistent/baseplan_fuzz_cache", 1);
    return baseplan::fuzz::sourcePath("data/sessions/demo_regular");
  }();
  try {
    const baseplan::io::Session s =
        baseplan::io::loadSessionFromString(baseplan::fuzz::text(data, size), dir, "session.yaml");
    (void)baseplan::io::sessionInputs(s);
  } catch (const baseplan::InputError&) {
  }
  return 0;
}
