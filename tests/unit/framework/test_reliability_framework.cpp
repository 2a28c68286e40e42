// Issue 18 at the framework level (these also run under ASan/UBSan in scripts/sanitize): YAML
// limits, checked writes, the run-folder lock, step arithmetic.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <chrono>
#include <future>
#include <limits>
#include <thread>

#include "framework/output_file.hpp"
#include "framework/run_lock.hpp"
#include "framework/scenario.hpp"
#include "framework/yaml_guard.hpp"

using namespace tidesurf;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

const char* kToy = "time: {start: 0 s, stop: 10 s, sync: 2 s}\ncomponents:\n  src: {type: toy.source}\n"
                   "  relay: {type: toy.relay}\n  sink: {type: toy.sink}\n";

std::string dir_for_test() {
  std::string d = testing::TempDir() + "/tidesurf_rel_" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string load_error(const std::string& text, std::vector<std::string> overrides = {}) {
  LoadOptions o;
  o.quiet = true;
  o.overrides = std::move(overrides);
  o.out_dir = dir_for_test();
  try {
    Scenario::from_text(text, "t.yaml", testing::TempDir(), o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string bomb(int levels) {
  std::string s = "{l0: &l0 [x, x, x, x, x, x, x, x, x, x]";
  for (int i = 1; i < levels; ++i) {
    s += ", l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) s += std::string(k ? ", " : "") + "*l" + std::to_string(i - 1);
    s += "]";
  }
  return s + "}";
}

}  // namespace

TEST(YamlGuard, SelfReferencingAliasIsRefusedNotRecursedInto) {
  EXPECT_THAT(load_error(kToy, {"components.src.slope=&a [*a]"}), HasSubstr("nests deeper than 64 levels"));
  EXPECT_THAT(load_error(std::string(kToy) + "x: &a {b: *a}\n"), HasSubstr("nests deeper than 64 levels"));
}

TEST(YamlGuard, AliasBombsAreRefusedByTheirExpandedSize) {
  EXPECT_THAT(load_error(kToy, {"components.src.slope=" + bomb(9)}), HasSubstr("expands to more than 10000 values"));
  EXPECT_THAT(load_error(std::string(kToy) + "x: " + bomb(9) + "\n"), HasSubstr("expands to more than 200000 values"));
  // An alias within the limits is fine.
  EXPECT_EQ(load_error(std::string(kToy) + "scenario: {name: &n toy, description: *n}\n"), "(no error)");
}

TEST(YamlGuard, DuplicateKeysNameBothLines) {
  std::string e = load_error("time: {start: 0 s, stop: 10 s, sync: 2 s}\ncomponents:\n  src: {type: toy.source}\n"
                             "  relay: {type: toy.relay}\n  sink: {type: toy.sink}\n  relay: {type: toy.relay}\n");
  EXPECT_THAT(e, HasSubstr("t.yaml:6:3"));
  EXPECT_THAT(e, HasSubstr("duplicate key 'relay': it is also at line 4"));
}

TEST(YamlGuard, TextChecksCatchDeepBracketsButNotQuotedOnes) {
  YamlLimits l;
  EXPECT_THROW(check_yaml_text("a: " + std::string(100, '[') + std::string(100, ']'), "x", l), InputError);
  EXPECT_NO_THROW(check_yaml_text("a: '" + std::string(100, '[') + "'\nb: Earth's [x]\n", "x", l));
  EXPECT_NO_THROW(check_yaml_text("a: 1 # " + std::string(100, '{') + "\n", "x", l));
  l.max_bytes = 10;
  EXPECT_THROW(check_yaml_text(std::string(11, 'a'), "x", l), InputError);
}

TEST(YamlGuard, ControlCharactersAreRefusedWithTheirPlace) {
  // yaml-cpp drops a NUL and reads "600\0 s" as "600": a silently wrong value.
  std::string text = std::string(kToy);
  std::string e = load_error(text + "x: 600" + std::string(1, '\0') + " s\n");
  EXPECT_THAT(e, HasSubstr("control character 0x00 (NUL)"));
  const int last_line = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  EXPECT_THAT(e, HasSubstr("t.yaml:" + std::to_string(last_line) + ":7"));
  EXPECT_THAT(load_error(kToy, {std::string("components.src.slope=1") + '\x1b'}), HasSubstr("control character 0x1B"));
  // Tabs in a value, CRLF line ends and UTF-8 text stay legal.
  EXPECT_NO_THROW(check_yaml_text("a: 'x\ty'\r\nb: \xc2\xb0 deg\r\n", "x", YamlLimits{}));
}

TEST(SyncSteps, SaturateInsteadOfOverflowing) {
  RunContext ctx;
  ctx.t_start = 0;
  ctx.t_stop = 1e18 * 3600;
  ctx.sync = 1e-9;
  EXPECT_EQ(sync_steps(ctx), std::numeric_limits<long>::max());
  ctx.t_stop = 6 * 3600;
  ctx.sync = 60;
  EXPECT_EQ(sync_steps(ctx), 360);
  ctx.t_stop = 0;
  EXPECT_EQ(sync_steps(ctx), 0);
  EXPECT_THAT(load_error(kToy, {"time.stop=1e18 h"}), HasSubstr("more than run.max_steps"));
}

TEST(OutputFileTest, AFullDeviceThrowsAndLeavesNoFinalFile) {
  std::string d = dir_for_test();
  fs::create_symlink("/dev/full", d + "/x.csv.tmp");
  OutputFile f(d + "/x.csv");
  EXPECT_THROW(
      {
        for (int i = 0; i < 10000; ++i) f.write("0123456789,0123456789\n");
        f.commit();
      },
      RunError);
  EXPECT_FALSE(fs::exists(d + "/x.csv"));
  EXPECT_FALSE(fs::is_symlink(d + "/x.csv.tmp"));
  // commit_stream: the same for a std::ofstream, whose error shows only at the close.
  fs::create_symlink("/dev/full", d + "/y.csv.tmp");
  std::ofstream s(d + "/y.csv.tmp");
  s << "short";
  EXPECT_TRUE(bool(s)) << "still buffered";
  EXPECT_THROW(commit_stream(s, d + "/y.csv"), RunError);
  EXPECT_FALSE(fs::exists(d + "/y.csv"));
}

TEST(OutputFileTest, AnUncommittedFileIsRemovedAndACommittedOneIsComplete) {
  std::string d = dir_for_test();
  {
    OutputFile f(d + "/a.txt");
    f.write("half");
  }
  EXPECT_FALSE(fs::exists(d + "/a.txt"));
  EXPECT_FALSE(fs::exists(d + "/a.txt.tmp"));
  OutputFile g(d + "/b.txt");
  g.write("all of it\n");
  g.commit();
  std::ifstream in(d + "/b.txt");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "all of it");
}

TEST(OutputNames, InsideTheRunFolderOnly) {
  EXPECT_EQ(output_name_problem("a.csv"), "");
  EXPECT_EQ(output_name_problem("sub/a.csv"), "");
  EXPECT_THAT(output_name_problem("../a.csv"), HasSubstr("leaves the run folder"));
  EXPECT_THAT(output_name_problem("a/../../b"), HasSubstr("leaves the run folder"));
  EXPECT_THAT(output_name_problem("/tmp/a.csv"), HasSubstr("absolute"));
  EXPECT_THAT(output_name_problem(""), HasSubstr("needs a name"));
}

TEST(RunLock, ASecondHolderIsRefusedWithTheFirstsPid) {
  std::string d = dir_for_test();
  {
    RunFolderLock first(d);
    try {
      RunFolderLock second(d);
      ADD_FAILURE() << "a second lock was granted";
    } catch (const RunError& e) {
      EXPECT_THAT(e.what(), HasSubstr("process " + std::to_string(::getpid())));
    }
  }
  RunFolderLock again(d);  // released with the first
}

TEST(RunLock, AStaleLockIsTakenOverWithANote) {
  std::string d = dir_for_test();
  std::ofstream(d + "/.lock") << "pid 2147480001\n";
  std::string note;
  RunFolderLock lock(d, &note);
  EXPECT_THAT(note, HasSubstr("process 2147480001, which is no longer running"));
}

TEST(CacheEntryLock, ASecondTakerWaitsForTheFirstAndThenSeesItsFile) {
  const std::string d = dir_for_test();
  const std::string entry = d + "/bed.bed";
  // The builder holds the lock until the second taker says it waits (no sleeps: a loaded
  // machine cannot reorder it); the minute is only a guard against a hang if it never says so.
  std::promise<void> taken, waiting;
  std::thread builder([&] {
    CacheEntryLock lock(entry + ".lock");
    taken.set_value();
    waiting.get_future().wait_for(std::chrono::minutes(1));
    std::ofstream(entry) << "built\n";
  });
  taken.get_future().wait();
  bool waited = false;
  {
    CacheEntryLock lock(entry + ".lock", [&] {
      waited = true;
      waiting.set_value();
    });
    EXPECT_TRUE(waited) << "the holder was building: the second taker is told it waits";
    EXPECT_TRUE(fs::exists(entry)) << "the lock is granted only after the first holder let go";
  }
  builder.join();
  bool waited_again = false;
  CacheEntryLock free_lock(entry + ".lock", [&] { waited_again = true; });
  EXPECT_FALSE(waited_again) << "a free lock is taken at once";
}

TEST(PrivateTempPath, DiffersBetweenThreadsAndKeepsThePath) {
  const std::string mine = private_temp_path("/c/bed.bed");
  std::string other;
  std::thread([&] { other = private_temp_path("/c/bed.bed"); }).join();
  EXPECT_EQ(mine.rfind("/c/bed.bed.tmp.", 0), 0u) << mine;
  EXPECT_NE(mine, other);
  EXPECT_EQ(mine, private_temp_path("/c/bed.bed")) << "stable within a thread";
}
