// Issue 18, classes 2-5: bounded work, checked writes, locked run folders, output names. Each
// test failed before (exit 0 with 1 row, a "wrote ... (361 rows)" on a full device, two runs
// interleaving rows, a manifest overwritten by an output) and passes now.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "framework/run_lock.hpp"
#include "framework/errors.hpp"
#include "tests/integration/cli_helpers.hpp"

using namespace tidesurf::testing_cli;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

const std::string kBase =
    "time: {start: -3 h, stop: 3 h, sync: 60 s}\n"
    "components:\n"
    "  earth: {type: ephemeris.hyperbola}\n"
    "  trajectory: {type: output.csv, file: trajectory.csv, channels: [earth.position, earth.velocity]}\n";

}  // namespace

// ---- 2. Unbounded work ------------------------------------------------------------------------

TEST(ReliabilityRuns, StepCountsAreBoundedAndCannotOverflow) {
  std::string dir = temp_dir("rel_steps");
  std::string s = write(dir + "/s.yaml", kBase);
  expect_both_refuse(s, "--out " + dir + "/a --set 'time.stop=1e18 h'", {"more than run.max_steps = 1000000"});
  expect_both_refuse(s, "--out " + dir + "/b --set 'time.sync=1e-9 s'", {"2.16e+13 sync intervals"});
  EXPECT_FALSE(fs::exists(dir + "/a/trajectory.csv"));
  // The limits are parameters: a deliberately long run raises them, and the output estimate
  // refuses next.
  Result r = run("validate " + s + " --set 'time.sync=1 ms' --set run.max_steps=100000000 --set run.max_output_mb=100");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("more than run.max_output_mb = 100"));
  EXPECT_THAT(r.output, HasSubstr("most from 'trajectory'"));
  r = run("validate " + s + " --set 'time.sync=1 s' --set run.max_steps=1000");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run("validate " + s);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("360 sync steps, outputs estimated at"));
}

// ---- 3. Every write checked -------------------------------------------------------------------

TEST(ReliabilityRuns, AWriteToAFullDeviceIsExit1AndLeavesNoFinalNamedFile) {
  std::string dir = temp_dir("rel_full");
  std::string s = write(dir + "/s.yaml", kBase);
  std::string out = dir + "/out";
  fs::create_directories(out);
  // The CSV's temporary is /dev/full: every flush fails with ENOSPC.
  fs::create_symlink("/dev/full", out + "/trajectory.csv.tmp");
  Result r = run("run " + s + " --out " + out);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("write failed on " + out + "/trajectory.csv"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("rows)")));
  EXPECT_FALSE(fs::exists(out + "/trajectory.csv"));
  EXPECT_FALSE(fs::is_symlink(out + "/trajectory.csv.tmp")) << "the temporary is removed";
  std::string manifest = read(out + "/manifest.json");
  EXPECT_THAT(manifest, HasSubstr("\"status\": \"failed\""));
  EXPECT_THAT(manifest, HasSubstr("write failed"));
}

TEST(ReliabilityRuns, AFileSizeLimitCutsNoFileUnderItsFinalName) {
  std::string dir = temp_dir("rel_fsize");
  std::string s = write(dir + "/s.yaml", kBase);
  std::string out = dir + "/out";
  // 16 kB per file: the 361-row CSV (about 50 kB) cannot be written; the manifest can. SIGXFSZ is
  // ignored so that the write fails with EFBIG instead of killing the process.
  Result r = run_command("bash -c \"trap '' XFSZ; ulimit -f 16; exec " + binary() + " run " + s + " --out " + out + "\"");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_FALSE(fs::exists(out + "/trajectory.csv")) << "a cut-off CSV must not get its final name";
  EXPECT_FALSE(fs::exists(out + "/trajectory.csv.tmp"));
  EXPECT_THAT(read(out + "/manifest.json"), HasSubstr("\"status\": \"failed\""));
  // Without the limit the same run writes everything.
  r = run("run " + s + " --out " + out + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_csv(out + "/trajectory.csv").size(), 361u);
}

// ---- 4. A run folder is locked ----------------------------------------------------------------

TEST(ReliabilityRuns, ASecondRunIntoALockedFolderRefusesNamingTheHolder) {
  std::string dir = temp_dir("rel_lock");
  std::string s = write(dir + "/s.yaml", kBase);
  std::string out = dir + "/out";
  {
    tidesurf::RunFolderLock held(out);  // this test process is "the first run"
    Result r = run("run " + s + " --out " + out);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_THAT(r.output, HasSubstr("is in use by another tidesurf run (process " + std::to_string(::getpid()) + ")"));
    EXPECT_FALSE(fs::exists(out + "/trajectory.csv"));
    EXPECT_FALSE(fs::exists(out + "/manifest.json")) << "the refused run must not write into the folder";
    // In one process too (flock is per open file).
    EXPECT_THROW(tidesurf::RunFolderLock second(out), tidesurf::RunError);
  }
  Result r = run("run " + s + " --out " + out + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(ReliabilityRuns, AStaleLockFromAKilledRunIsTakenOverWithANote) {
  std::string dir = temp_dir("rel_stale");
  std::string s = write(dir + "/s.yaml", kBase);
  std::string out = dir + "/out";
  fs::create_directories(out);
  // What a killed run leaves: its pid in the file, no flock (the kernel dropped it).
  write(out + "/.lock", "pid 2147480000\n");
  Result r = run("run " + s + " --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("was locked by process 2147480000, which is no longer running"));
  EXPECT_EQ(read_csv(out + "/trajectory.csv").size(), 361u);
}

// ---- 5. Output names checked at validate ------------------------------------------------------

TEST(ReliabilityRuns, OutputNamesCannotCollideOrLeaveTheRunFolder) {
  std::string dir = temp_dir("rel_names");
  auto with = [&](const std::string& name, const std::string& extra) {
    return write(dir + "/" + name + ".yaml", kBase + extra);
  };
  std::string manifest = with("manifest", "  m: {type: output.csv, file: manifest.json, channels: [earth.distance]}\n");
  std::string twice = with("twice", "  t2: {type: output.csv, file: trajectory.csv, channels: [earth.distance]}\n");
  std::string escape = with("escape", "  e: {type: output.csv, file: ../../x.csv, channels: [earth.distance]}\n");
  std::string absolute = with("absolute", "  a: {type: output.csv, file: " + dir + "/abs.csv, channels: [earth.distance]}\n");
  struct Case {
    std::string file, message;
  };
  for (const auto& c : {Case{manifest, "which the run itself writes"}, Case{twice, "would both write trajectory.csv"},
                        Case{escape, "leaves the run folder"}, Case{absolute, "is an absolute path"}}) {
    expect_both_refuse(c.file, "--out " + dir + "/out/x", {c.message, c.file + ":5:"});  // :5: the output's line
  }
  EXPECT_FALSE(fs::exists(dir + "/x.csv"));
  EXPECT_FALSE(fs::exists(dir + "/abs.csv"));
}
