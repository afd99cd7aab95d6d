// Reading input without trusting it: common/input_file.h (only regular files, limits) and the
// strict YAML parser of core/src/common/yaml_reader.h (what YAML::Load silently accepts is refused
// naming the file, line and key; every YAML file of data/ parses to what YAML::Load gives).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "../../../core/src/common/yaml_reader.h"
#include "baseplan/common/error.h"
#include "baseplan/common/input_file.h"
#include "test_utils/refusal.h"
#include "test_utils/test_paths.h"

namespace baseplan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::refusal;

std::string strict(const std::string& text) {
  return refusal([&] { detail::parseStrictYaml(text, "f.yaml"); });
}

TEST(InputFile, OnlyRegularFilesAreReadAndEachOtherKindIsNamed) {
  const fs::path dir = test::makeTempDir("baseplan_input_file");
  const fs::path file = dir / "a.yaml", fifo = dir / "fifo", link = dir / "zero",
                 dangling = dir / "dangling";
  std::ofstream(file) << "hello";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", link);
  fs::create_symlink(dir / "nothing", dangling);
  EXPECT_EQ(readRegularFile(file.string(), "YAML file", 100), "hello");
  EXPECT_EQ(describePath(file.string()), "a regular file");
  EXPECT_EQ(describePath(dir.string()), "a directory");
  EXPECT_EQ(describePath(fifo.string()), "a FIFO (named pipe)");
  EXPECT_EQ(describePath("/dev/null"), "a character device");
  EXPECT_EQ(describePath(link.string()), "a character device (through a link)");
  EXPECT_EQ(describePath(dangling.string()), "a link to a missing file");
  EXPECT_EQ(describePath((dir / "missing").string()), "no such file");
  EXPECT_EQ(describePath((file / "below").string()),
            "no such file (a folder on the path is a file)");
  // Refusals name the path, what was expected and what was found; a FIFO returns at once.
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(refusal([&] { readRegularFile(fifo.string(), "scenario", 100); }),
            fifo.string() + ": file: expected a regular scenario, got a FIFO (named pipe)");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_THAT(refusal([&] { readRegularFile(link.string(), "depth image", 100); }),
              HasSubstr("got a character device (through a link)"));
  EXPECT_THAT(refusal([&] { readRegularFile(dir.string(), "session", 100); }),
              HasSubstr("got a directory"));
  // Larger than the reader's limit: refused with the limit, before reading.
  EXPECT_EQ(refusal([&] { readRegularFile(file.string(), "YAML file", 4); }),
            file.string() + ": file: expected a regular YAML file of at most 4 bytes, got a file "
                            "of 5 bytes");
  EXPECT_EQ(formatBytes(kMaxTextFileBytes), "64 MiB");
  fs::remove_all(dir);
}

TEST(StrictYaml, DuplicateKeysAreRefusedWithTheirLines) {
  EXPECT_EQ(strict("a: 1\nb: 2\na: 3\n"),
            "f.yaml:3: (top level): expected each key once, got \"a\" a second time (first at "
            "line 1)");
  EXPECT_EQ(strict("trays:\n  - id: t1\n    pose: [0, 0, 0]\n    pose: [1, 1, 1]\n"),
            "f.yaml:4: trays[0]: expected each key once, got \"pose\" a second time (first at "
            "line 3)");
  EXPECT_THAT(strict("x: {a: 1, b: {c: 2, c: 3}}\n"), HasSubstr("f.yaml:1: x.b: expected each key once"));
  // The same key in two mappings is not a duplicate.
  EXPECT_NO_THROW(detail::parseStrictYaml("a: {k: 1}\nb: {k: 2}\n", "f.yaml"));
}

TEST(StrictYaml, SecondDocumentsAndNonScalarKeysAreRefused) {
  EXPECT_THAT(strict("a: 1\n---\nb: 2\n"), HasSubstr("expected a single YAML document, got a second"));
  EXPECT_THAT(strict("? [a, b]\n: 1\n"), HasSubstr("f.yaml:1: (top level): expected a plain (scalar) key, got a sequence as key"));
  EXPECT_THAT(strict("x:\n  ? {a: 1}\n  : 2\n"), HasSubstr("f.yaml:2: x: expected a plain (scalar) key, got a mapping as key"));
  EXPECT_THAT(strict("a: &k v\n*k : 2\n"), HasSubstr("f.yaml:2: (top level): expected a plain key, got an alias as key"));
  EXPECT_THAT(strict("~: 2\n"), HasSubstr("f.yaml:1: (top level): expected a key, got an empty (null) key"));
}

TEST(StrictYaml, AliasBombsSelfReferencesAndDeepNestingAreRefused) {
  std::string laughs = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'g'; ++c) {
    laughs += std::string(1, c) + ": &" + c + " [";
    for (int i = 0; i < 10; ++i) laughs += std::string(i ? ", *" : "*") + char(c - 1);
    laughs += "]\n";
  }
  EXPECT_THAT(strict(laughs), HasSubstr("expected at most 1000000 nodes (aliases expanded)"));
  EXPECT_THAT(strict("a: &x [1, *x]\n"), HasSubstr("f.yaml:1: a[1]: expected an alias of a complete anchor"));
  std::string deep = "a: " + std::string(70, '[') + std::string(70, ']') + "\n";
  EXPECT_THAT(strict(deep), HasSubstr("expected at most 64 levels of nesting"));
  // Aliases of complete anchors within the limits are fine.
  const YAML::Node n = detail::parseStrictYaml("a: &p [1, 2]\nb: *p\n", "f.yaml");
  EXPECT_EQ(n["b"][1].as<int>(), 2);
  EXPECT_THAT(strict("a: [unclosed\n"), HasSubstr("f.yaml: malformed YAML"));
}

TEST(StrictYaml, EveryYamlFileOfTheRepositoryParsesAsYamlLoadDoes) {
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(test::sourcePath("data"))) {
    if (e.path().extension() != ".yaml") continue;
    ++files;
    const YAML::Node strict_node = detail::loadStrictYamlFile(e.path().string(), "YAML file");
    YAML::Emitter a, b;
    a << strict_node;
    b << YAML::LoadFile(e.path().string());
    EXPECT_EQ(std::string(a.c_str()), std::string(b.c_str())) << e.path();
  }
  EXPECT_GE(files, 10);
}

TEST(YamlReader, NumbersAreFiniteAndWithinTheirBounds) {
  const detail::YamlReader r("f.yaml", ".");
  EXPECT_THAT(refusal([&] { r.number(YAML::Load(".nan"), "x"); }),
              HasSubstr("f.yaml: x: expected a finite number, got .nan"));
  EXPECT_THAT(refusal([&] { r.positive(YAML::Load(".inf"), "x"); }), HasSubstr("x: expected a finite"));
  EXPECT_THAT(refusal([&] { r.positive(YAML::Load("2000"), "x"); }),
              HasSubstr("x: expected a positive number (at most 1000)"));
  EXPECT_THAT(refusal([&] { r.pose(YAML::Load("[1e9, 0, 0]"), "p"); }), HasSubstr("|x|, |y|, |z| <= 1000 m"));
  EXPECT_THAT(refusal([&] { r.integerIn(YAML::Load("5"), "k", 1, 2); }),
              HasSubstr("k: expected an integer in [1, 2], got 5"));
  EXPECT_DOUBLE_EQ(r.numberIn(YAML::Load("0.5"), "v", 0, 1), 0.5);
}

}  // namespace
}  // namespace baseplan
