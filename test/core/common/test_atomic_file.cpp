// Output safety (common/atomic_file.h): every rule of the table in the header, checked on real
// folders: what is replaced, what is refused (and left byte for byte as it was), what --force
// allows and what it still refuses, and the clean-up of staging left by dead processes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "baseplan/common/atomic_file.h"
#include "baseplan/common/error.h"
#include "test_utils/refusal.h"
#include "test_utils/test_paths.h"

namespace baseplan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void write(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << s;
}

// Every path under `folder` (relative, folders with a trailing '/').
std::set<std::string> tree(const fs::path& folder) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(folder))
    out.insert(e.path().lexically_relative(folder).generic_string() +
               (e.is_directory() ? "/" : ""));
  return out;
}

// Writes a result folder {plan.json: text, sub/a.txt} at `target`.
void writeResult(const fs::path& target, const std::string& text, OutputOptions o = {}) {
  StagedFolder staged(target.string(), o);
  write(staged.path() / "plan.json", text);
  write(staged.path() / "sub" / "a.txt", "a");
  staged.commit();
}

using test::refusal;

class OutputSafety : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTempDir("baseplan_output_safety"); }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_F(OutputSafety, NewAndEmptyFoldersAreFilledAndMarked) {
  writeResult(dir_ / "new", "1");
  EXPECT_EQ(tree(dir_ / "new"),
            (std::set<std::string>{".baseplan-result", "plan.json", "sub/", "sub/a.txt"}));
  // The marker names the tool and lists every entry.
  const std::string marker = slurp(dir_ / "new" / kResultMarker);
  EXPECT_THAT(marker, HasSubstr("plan.json\nsub/\nsub/a.txt\n"));
  fs::create_directories(dir_ / "empty");
  writeResult(dir_ / "empty", "2");
  EXPECT_EQ(slurp(dir_ / "empty" / "plan.json"), "2");
  // Nothing temporary is left beside them.
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".baseplan-tmp-"), std::string::npos);
}

TEST_F(OutputSafety, APreviousResultIsReplacedWhole) {
  writeResult(dir_ / "r", "old");
  write(dir_ / "r" / "sub" / "a.txt", "changed by hand");  // still a listed file
  writeResult(dir_ / "r", "new");
  EXPECT_EQ(slurp(dir_ / "r" / "plan.json"), "new");
  EXPECT_EQ(slurp(dir_ / "r" / "sub" / "a.txt"), "a");
  EXPECT_EQ(fs::directory_iterator(dir_) == fs::directory_iterator(), false);
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir_)) ++entries, (void)e;
  EXPECT_EQ(entries, 1);  // no staged or old copy left
}

TEST_F(OutputSafety, AFolderHoldingOtherFilesIsRefusedAndKept) {
  // A previous result to which the user added a file: the marker does not list it.
  writeResult(dir_ / "r", "old");
  write(dir_ / "r" / "notes.txt", "mine");
  EXPECT_THAT(refusal([&] { writeResult(dir_ / "r", "new"); }),
              HasSubstr("a folder holding files its .baseplan-result does not list (\"notes.txt\")"));
  EXPECT_EQ(slurp(dir_ / "r" / "plan.json"), "old");
  // A folder that is no result at all.
  write(dir_ / "f" / "photo.jpg", "jpeg");
  const std::string why = refusal([&] { writeResult(dir_ / "f", "new"); });
  EXPECT_THAT(why, HasSubstr(dir_.string() + "/f: output folder: expected a new or empty folder"));
  EXPECT_THAT(why, HasSubstr("a non-empty folder that is not a baseplan result (\"photo.jpg\")"));
  EXPECT_THAT(why, HasSubstr("--force"));
  EXPECT_EQ(tree(dir_ / "f"), std::set<std::string>{"photo.jpg"});
  // With force the result is moved in; the other files stay.
  OutputOptions force;
  force.force = true;
  writeResult(dir_ / "f", "forced", force);
  EXPECT_EQ(slurp(dir_ / "f" / "photo.jpg"), "jpeg");
  EXPECT_EQ(slurp(dir_ / "f" / "plan.json"), "forced");
  writeResult(dir_ / "r", "forced", force);
  EXPECT_EQ(slurp(dir_ / "r" / "notes.txt"), "mine");
  EXPECT_EQ(slurp(dir_ / "r" / "plan.json"), "forced");
}

TEST_F(OutputSafety, ARegularFileIsRefusedUnlessForced) {
  write(dir_ / "out", "a file");
  EXPECT_THAT(refusal([&] { writeResult(dir_ / "out", "x"); }), HasSubstr("got a regular file"));
  EXPECT_EQ(slurp(dir_ / "out"), "a file");
  OutputOptions force;
  force.force = true;
  writeResult(dir_ / "out", "x", force);
  EXPECT_EQ(slurp(dir_ / "out" / "plan.json"), "x");
}

TEST_F(OutputSafety, InputsAreNeverReplacedEvenWithForce) {
  write(dir_ / "in" / "session.yaml", "input");
  OutputOptions o;
  o.inputs = {(dir_ / "in").string(), (dir_ / "in" / "session.yaml").string()};
  // The input folder itself, with and without force.
  EXPECT_THAT(refusal([&] { writeResult(dir_ / "in", "x", o); }), HasSubstr("an input of this run"));
  o.force = true;
  EXPECT_THAT(refusal([&] { writeResult(dir_ / "in", "x", o); }), HasSubstr("an input of this run"));
  // An input file as the output folder.
  EXPECT_THAT(refusal([&] { writeResult(dir_ / "in" / "session.yaml", "x", o); }),
              HasSubstr("an input of this run"));
  // A path inside an input folder: refused, allowed with force (the inputs stay untouched).
  o.force = false;
  EXPECT_THAT(refusal([&] { writeResult(dir_ / "in" / "out", "x", o); }),
              HasSubstr("a path inside the input folder"));
  o.force = true;
  writeResult(dir_ / "in" / "out", "x", o);
  EXPECT_EQ(slurp(dir_ / "in" / "session.yaml"), "input");
  // A folder holding an input, as its parent: with force the result is merged, the input kept.
  writeResult(dir_, "merged", o);
  EXPECT_EQ(slurp(dir_ / "in" / "session.yaml"), "input");
  EXPECT_EQ(slurp(dir_ / "plan.json"), "merged");
  // …but a result entry named like an input folder is never put over it.
  OutputOptions o2 = o;
  o2.inputs = {(dir_ / "sub").string()};
  write(dir_ / "sub" / "keep.txt", "keep");
  EXPECT_THAT(refusal([&] { writeResult(dir_, "again", o2); }),
              HasSubstr("is or holds an input of this run"));
  EXPECT_EQ(slurp(dir_ / "sub" / "keep.txt"), "keep");
  // Links are resolved: a link to the input folder is the input folder.
  fs::create_directory_symlink(dir_ / "in", dir_ / "link");
  EXPECT_THAT(refusal([&] { writeResult(dir_ / "link", "x", o); }), HasSubstr("an input"));
}

TEST_F(OutputSafety, SpecialFilesAreRefused) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  OutputOptions force;
  force.force = true;
  EXPECT_THAT(refusal([&] { writeResult(fifo, "x", force); }), HasSubstr("a FIFO (named pipe)"));
  EXPECT_THAT(refusal([&] { checkOutputFile(fifo.string(), force, nullptr); }), HasSubstr("FIFO"));
}

TEST_F(OutputSafety, OutputFilesFollowTheSameRules) {
  const auto ours = [](const std::string& p) { return std::ifstream(p).get() == 'B'; };
  OutputOptions o;
  checkOutputFile((dir_ / "new.bin").string(), o, ours);  // missing: fine
  write(dir_ / "prev.bin", "Baseplan");
  checkOutputFile((dir_ / "prev.bin").string(), o, ours);  // a previous result: fine
  write(dir_ / "other.bin", "other");
  EXPECT_THAT(refusal([&] { checkOutputFile((dir_ / "other.bin").string(), o, ours); }),
              HasSubstr("a file this tool did not write"));
  o.force = true;
  checkOutputFile((dir_ / "other.bin").string(), o, ours);
  o.inputs = {(dir_ / "other.bin").string()};
  EXPECT_THAT(refusal([&] { checkOutputFile((dir_ / "other.bin").string(), o, ours); }),
              HasSubstr("an input of this run"));
  EXPECT_THAT(refusal([&] { checkOutputFile(dir_.string(), o, ours); }), HasSubstr("a folder"));
}

TEST_F(OutputSafety, StagingOfDeadProcessesIsRemovedAndAnInterruptedSwapPutBack) {
  // A process that has exited: its pid no longer runs.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);
  const std::string dead = std::to_string(child);
  write(dir_ / (".plan.json.baseplan-tmp-" + dead), "half a file");
  write(dir_ / (".out.baseplan-tmp-" + dead) / "plan.json", "half a folder");
  // An interrupted swap: the previous result moved aside, the target missing.
  write(dir_ / (".kept.baseplan-tmp-" + dead + "-old") / "plan.json", "previous result");
  // Staging of this (running) process and unrelated hidden files are left alone.
  write(dir_ / (".mine.baseplan-tmp-" + std::to_string(::getpid())), "mine");
  write(dir_ / ".hidden", "hidden");
  EXPECT_EQ(removeStaleStaging(dir_), 2);
  EXPECT_EQ(tree(dir_), (std::set<std::string>{".hidden", ".mine.baseplan-tmp-" +
                                                               std::to_string(::getpid()),
                                               "kept/", "kept/plan.json"}));
  EXPECT_EQ(slurp(dir_ / "kept" / "plan.json"), "previous result");
  // The next writer into the folder cleans up the same way.
  write(dir_ / (".x.baseplan-tmp-" + dead), "stale");
  writeFileAtomic((dir_ / "y").string(), "y");
  EXPECT_FALSE(fs::exists(dir_ / (".x.baseplan-tmp-" + dead)));
}

TEST_F(OutputSafety, AnAbandonedStagedFolderLeavesTheTargetAsItWas) {
  writeResult(dir_ / "r", "old");
  {
    StagedFolder staged((dir_ / "r").string());
    write(staged.path() / "plan.json", "new, never committed");
  }  // an exception on the way: no commit
  EXPECT_EQ(slurp(dir_ / "r" / "plan.json"), "old");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir_)) ++entries, (void)e;
  EXPECT_EQ(entries, 1);
}

}  // namespace
}  // namespace baseplan
