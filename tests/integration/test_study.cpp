// Issue 6 through the command line, at a tiny size (same code paths as the full study): the
// threaded run and `mpirun -np 2` give the same bins and summary; a rerun after losing a unit
// recomputes only that unit and ends with the same results.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <filesystem>

#include "framework/json.hpp"
#include "tests/integration/cli_helpers.hpp"

using namespace tidesurf::testing_cli;
using ::testing::HasSubstr;

namespace {

std::string tiny_study(const std::string& dir) {
  return write(dir + "/tiny.yaml",
               "time: {start: -0.15 h, stop: 0 h, sync: 60 s}\n"
               "components:\n"
               "  body:\n    type: body.shape\n    file: " + source("data/shapes/apophis_brozovic2018.obj") + "\n"
               "  gravity:\n    type: gravity.point_mass\n"   // the cheapest field: this test is about the study
               "  earth:\n    type: ephemeris.hyperbola\n    perigee_radius: 3 R_earth\n"
               "  spin:\n    type: spin.cvode\n    orientation: {earth_axis: x}\n"
               "  surface:\n    type: surface.acceleration\n"
               "  study:\n    type: study.resurfacing\n    patches: 3\n    particles: 50\n    box: 1.2 m\n"
               "    tilt_time: 0.003 h\n    settle_time: 0.003 h\n    expected_speed: 0.001 m/s\n"
               "    record_interval: 120 s\n    cache_dir: " + dir + "/beds\n"
               "outputs: [study]\n");
}

bool have_result(const std::string& patches_dir) {
  if (!std::filesystem::exists(patches_dir)) return false;
  for (const auto& e : std::filesystem::directory_iterator(patches_dir))
    if (std::filesystem::exists(e.path() / "result.json")) return true;
  return false;
}

bool have_mpirun() { return std::system("command -v mpirun >/dev/null 2>&1") == 0; }

}  // namespace

TEST(Study, ThreadedAndMpiRunsAgreeAndAKilledStudyResumes) {
  std::string dir = temp_dir("study");
  std::string scenario = tiny_study(dir);
  Result r = run("run " + scenario + " --out " + dir + "/threads");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("global expected resurfaced fraction"));
  for (const char* f : {"bins.csv", "summary.json", "patches.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/threads/" + f)) << f;
  EXPECT_THAT(read(dir + "/threads/bins.csv"), HasSubstr("slope_lo_deg,slope_hi_deg,dslope_lo_deg,dslope_hi_deg,count,mean_pct,std_pct"));
  const std::string bins = read(dir + "/threads/bins.csv");
  const std::string patches = read(dir + "/threads/patches.csv");

  // Lose one finished unit (as a kill mid-study would): the rerun computes only that one.
  auto units = std::filesystem::directory_iterator(dir + "/threads/patches");
  std::string victim;
  for (const auto& e : units)
    if (e.path().filename().string().rfind("patch_", 0) == 0) victim = e.path().string();
  ASSERT_FALSE(victim.empty());
  std::filesystem::remove(victim + "/result.json");
  r = run("run " + scenario + " --out " + dir + "/threads");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("3 patches, 2 finished earlier or on other ranks, 1 to run here"));
  EXPECT_EQ(read(dir + "/threads/bins.csv"), bins);
  EXPECT_EQ(read(dir + "/threads/patches.csv"), patches);

  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed (scripts/setup installs openmpi-bin)";
  r = run_command("mpirun --allow-run-as-root --oversubscribe -np 2 " + std::string(TIDESURF_BINARY) + " run " +
                  scenario + " --out " + dir + "/mpi");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read(dir + "/mpi/bins.csv"), bins);
  EXPECT_EQ(read(dir + "/mpi/patches.csv"), patches);
  // The summaries agree but for the bookkeeping of who computed what and the folder name.
  auto figures = [](const std::string& path) {
    tidesurf::Json j = tidesurf::read_json_file(path);
    j.erase("patches_computed_in_this_run");
    j.erase("orientation");
    return j;
  };
  EXPECT_EQ(figures(dir + "/threads/summary.json"), figures(dir + "/mpi/summary.json"));
}

TEST(Study, KilledMidwayResumesRecomputingOnlyUnfinishedUnits) {
  std::string dir = temp_dir("study_kill");
  std::string scenario = tiny_study(dir);
  Result r = run("run " + scenario + " --out " + dir + "/whole --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // One unit at a time, so that the kill lands between units.
  std::string out = dir + "/killed", pidfile = dir + "/pid";
  std::system((std::string(TIDESURF_BINARY) + " run " + scenario + " --out " + out +
               " --set components.study.unit_threads=1 --quiet >/dev/null 2>&1 & echo $! > " + pidfile).c_str());
  int pid = 0;
  std::ifstream(pidfile) >> pid;
  ASSERT_GT(pid, 0);
  for (int i = 0; i < 12000 && !have_result(out + "/patches"); ++i) usleep(10000);
  ::kill(pid, SIGKILL);
  std::system(("while kill -0 " + std::to_string(pid) + " 2>/dev/null; do sleep 0.05; done").c_str());
  ASSERT_TRUE(have_result(out + "/patches")) << "no unit finished before the time limit";
  if (std::filesystem::exists(out + "/bins.csv")) GTEST_SKIP() << "the study finished before the kill landed";
  r = run("run " + scenario + " --out " + out + " --set components.study.unit_threads=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::ContainsRegex("3 patches, [12] finished earlier or on other ranks, [12] to run here"));
  EXPECT_EQ(read(out + "/bins.csv"), read(dir + "/whole/bins.csv"));
  EXPECT_EQ(read(out + "/patches.csv"), read(dir + "/whole/patches.csv"));
}
