#pragma once
// Paths used by tests: the repository (data/…) and the real data in ../shared/data.

#include <gtest/gtest.h>

#include <string>

namespace baseplan::test {

/// Absolute path of a file in the repository, e.g. sourcePath("data/robots/fetch/fetch.urdf").
std::string sourcePath(const std::string& relative);

/// Absolute path of a file in ../shared/data, or "" when that file is absent.
std::string sharedDataPath(const std::string& relative);

/// A fresh empty directory in the system's temporary folder, named `<prefix>_XXXXXX`. It is
/// removed with everything in it when the test program ends (a normal exit, whatever the tests'
/// outcome), so a test run leaves nothing behind. Set BASEPLAN_KEEP_TEST_DIRS=1 to keep them, e.g.
/// to look at what a failing test wrote; each kept folder is then named on stderr at exit.
std::string makeTempDir(const std::string& prefix = "baseplan_test");

}  // namespace baseplan::test

/// Skips the current test with a clear message when a file of ../shared/data is absent;
/// otherwise declares `const std::string var` holding its absolute path.
#define BASEPLAN_REQUIRE_SHARED_DATA(var, relative)                                   \
  const std::string var = ::baseplan::test::sharedDataPath(relative);                 \
  if (var.empty()) {                                                                  \
    GTEST_SKIP() << "shared data not found: ../shared/data/" << (relative)            \
                 << " (tests on real data run only where ../shared/data is present)"; \
  }
