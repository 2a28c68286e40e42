// Issue 5's checkpoint claim through the command line: a dem.patch run killed with SIGKILL and
// run again ends with exactly the moved-grain history and resurfaced area of an uninterrupted run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/types.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/integration/cli_helpers.hpp"

using namespace tidesurf::testing_cli;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

std::string patch_scenario(const std::string& dir, const std::string& name, const std::string& checkpoint,
                           const std::string& tilt = "0.003 h", const std::string& beds = "beds") {
  return write(dir + "/" + name + ".yaml",
               "time: {start: 0 s, stop: 0 s}\n"
               "components:\n"
               "  patch:\n    type: dem.patch\n    tape: " + dir + "/dyn/tape.bin\n    facet: -1\n"
               "    particles: 60\n    box: 1.2 m\n    contact_law: constant_stiffness\n    expected_speed: 0.001 m/s\n"
               "    tilt_time: " + tilt + "\n    settle_time: 0.003 h\n    record_interval: 60 s\n"
               "    checkpoint_minutes: " + checkpoint + "\n    cache_dir: " + dir + "/" + beds + "\n");
}

/// A checkpoint whose file name starts with `prefix` in `work` ("" for any).
bool has_checkpoint(const std::string& work, const std::string& prefix) {
  if (!fs::exists(work)) return false;
  for (const auto& e : fs::directory_iterator(work))
    if (e.path().extension() == ".ckpt" && e.path().filename().string().rfind(prefix, 0) == 0) return true;
  return false;
}

/// The cheapest dynamics that still has a tide (point-mass gravity, 20 min window): the tape.
Result tape_for(const std::string& dir) {
  write(dir + "/dyn.yaml",
        "time: {start: -0.2 h, stop: 0.1 h, sync: 60 s}\n"
        "components:\n"
        "  body: {type: body.shape, file: " + source("data/shapes/apophis_brozovic2018.obj") + "}\n"
        "  gravity: {type: gravity.point_mass}\n"
        "  earth: {type: ephemeris.hyperbola, perigee_radius: 3 R_earth}\n"
        "  spin: {type: spin.cvode, orientation: {earth_axis: x}}\n"
        "  surface: {type: surface.acceleration}\n"
        "  tape: {type: output.tape}\n");
  return run("run " + dir + "/dyn.yaml --out " + dir + "/dyn --quiet");
}

/// Runs `scenario`, which dies by SIGKILL right after writing its first checkpoint `name`
/// (prepare, encounter; TIDESURF_TEST_KILL_AT_CHECKPOINT, framework/test_hooks.hpp), and
/// returns the unit folder ("" when the run did not die there; the test then fails).
/// `*finished` is set when the run ended normally instead.
std::string kill_at_checkpoint(const std::string&, const std::string& scenario, const std::string& out,
                               const std::string& name, bool* finished) {
  const Result r = run_command("TIDESURF_TEST_KILL_AT_CHECKPOINT=" + name + " " + std::string(TIDESURF_BINARY) +
                               " run " + scenario + " --out " + out + " --quiet");
  std::string unit;
  if (fs::exists(out))
    for (const auto& e : fs::directory_iterator(out))
      if (e.path().filename().string().rfind("patch_", 0) == 0) unit = e.path().string();
  *finished = r.exit_code == 0;
  const bool checkpointed = !unit.empty() && has_checkpoint(unit + "/work", name + "_");
  return !*finished && checkpointed ? unit : "";
}

/// The fields of result.json that must match between a resumed and an uninterrupted run.
void expect_same_result(const std::string& unit, const std::string& whole_unit) {
  EXPECT_EQ(read(unit + "/moved.csv"), read(whole_unit + "/moved.csv"));
  std::string a = read(unit + "/result.json"), b = read(whole_unit + "/result.json");
  EXPECT_THAT(a, HasSubstr("resumed from"));
  auto field = [](const std::string& s, const std::string& key) {
    size_t p = s.find("\"" + key + "\"");
    return s.substr(p, s.find('\n', p) - p);
  };
  for (const char* key : {"resurfaced_pct", "moved_count", "final_kinetic_energy_J", "steps", "settled_kinetic_energy_J"})
    EXPECT_EQ(field(a, key), field(b, key)) << key;
}

/// An integer field of a result.json ("key": 123).
long json_integer(const std::string& json, const std::string& key) {
  const size_t p = json.find("\"" + key + "\"");
  if (p == std::string::npos) return -1;
  return std::atol(json.c_str() + json.find(':', p) + 1);
}

/// The same unit of another run of the test: <dir>/killed/patch_N -> <dir>/<other>/patch_N.
std::string sibling_unit(const std::string& killed_unit, const std::string& other) {
  std::string u = killed_unit;
  return u.replace(u.find("/killed/"), 8, "/" + other + "/");
}

/// Runs the killed scenario again (it resumes) and compares its unit with the same unit of the
/// uninterrupted run in the sibling folder "whole".
void rerun_and_expect_the_uninterrupted_result(const std::string& killed, const std::string& out,
                                               const std::string& unit) {
  Result r = run("run " + killed + " --out " + out + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_same_result(unit, sibling_unit(unit, "whole"));
}

/// The setting of the encounter-resume tests in `dir`: the tape, an uninterrupted run into
/// "whole" and the same patch with a checkpoint at every record, SIGKILLed into "killed" as
/// soon as its first encounter checkpoint exists. Returns the killed unit's folder ("" when no
/// checkpoint appeared) and sets *killed to the killed run's scenario.
std::string killed_in_the_encounter(const std::string& dir, std::string* killed, bool* finished) {
  Result r = tape_for(dir);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = run("run " + patch_scenario(dir, "whole", "0 min") + " --out " + dir + "/whole --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  if (r.exit_code != 0) return "";
  *killed = patch_scenario(dir, "killed", "0.0001 min");
  return kill_at_checkpoint(dir, *killed, dir + "/killed", "encounter", finished);
}

}  // namespace

TEST(PatchResume, KilledRunResumesToTheUninterruptedResult) {
  std::string dir = temp_dir("patch_resume");
  std::string killed, out = dir + "/killed";
  bool finished = false;
  std::string unit = killed_in_the_encounter(dir, &killed, &finished);
  ASSERT_FALSE(unit.empty()) << "no encounter checkpoint appeared";
  ASSERT_FALSE(finished) << "the run was not killed at its checkpoint";

  rerun_and_expect_the_uninterrupted_result(killed, out, unit);

  // "steps" counts the bed's history (the same for all three runs); "steps_this_run" the work
  // of the run: all of the protocol for the whole run (not the bed build), less for the one
  // that resumed, and only the encounter for a run that finds the tilted bed in the cache.
  Result r = run("run " + dir + "/whole.yaml --out " + dir + "/again --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string whole = read(sibling_unit(unit, "whole") + "/result.json"),
                    resumed = read(unit + "/result.json"), again = read(sibling_unit(unit, "again") + "/result.json");
  const long total = json_integer(whole, "steps"), whole_run = json_integer(whole, "steps_this_run");
  EXPECT_EQ(json_integer(resumed, "steps"), total);
  EXPECT_EQ(json_integer(again, "steps"), total);
  EXPECT_GT(whole_run, 0);
  EXPECT_LT(whole_run, total);  // the bed build is not this run's protocol work
  EXPECT_LT(json_integer(resumed, "steps_this_run"), whole_run);
  EXPECT_GT(json_integer(again, "steps_this_run"), 0);
  EXPECT_LT(json_integer(again, "steps_this_run"), whole_run);
}

// A kill between the encounter checkpoint's two files leaves rows that run past the saved
// state (the rows are written first). The resumed run drops them and records them again, so
// its history has neither a gap nor a repeat. Simulated here: a bogus row appended after the
// killed run's last record.
TEST(PatchResume, RowsPastTheCheckpointedStateAreDroppedOnResume) {
  std::string dir = temp_dir("patch_resume_rows");
  std::string killed, out = dir + "/killed";
  bool finished = false;
  std::string unit = killed_in_the_encounter(dir, &killed, &finished);
  ASSERT_FALSE(unit.empty()) << "no encounter checkpoint appeared";
  ASSERT_FALSE(finished) << "the run was not killed at its checkpoint";
  std::string rows;  // encounter_<key>.rows.csv, the only .csv in the work folder
  for (const auto& e : fs::directory_iterator(unit + "/work"))
    if (e.path().extension() == ".csv") rows = e.path().string();
  ASSERT_FALSE(rows.empty()) << "the checkpoint has no rows file";
  const std::string text = read(rows);
  const size_t last = text.rfind('\n', text.size() - 2);
  const double t_last = std::atof(text.c_str() + (last == std::string::npos ? 0 : last + 1));
  std::ofstream(rows, std::ios::app) << t_last + 60.0 << ",999,9.99,9.99\n";

  rerun_and_expect_the_uninterrupted_result(killed, out, unit);
  EXPECT_THAT(read(unit + "/moved.csv"), ::testing::Not(HasSubstr(",999,")));
}

// The tilt of a full-size bed takes hours, so it checkpoints too: a run killed in the middle of
// its tilt resumes there (not from the untilted bed) and ends as the uninterrupted run does.
TEST(PatchResume, RunKilledInTheTiltResumesThereToTheUninterruptedResult) {
  std::string dir = temp_dir("patch_resume_tilt");
  Result r = tape_for(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // 0.05 h of tilt: three 60 s chunks, so the checkpoint after the first lands mid-tilt.
  r = run("run " + patch_scenario(dir, "whole", "0 min", "0.05 h") + " --out " + dir + "/whole --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;

  // Its own cache holding only the bed, so that it has to tilt (not reuse the tilted bed).
  fs::create_directories(dir + "/beds_killed");
  for (const auto& e : fs::directory_iterator(dir + "/beds"))
    if (e.path().filename().string().rfind("bed_", 0) == 0)
      fs::copy_file(e.path(), dir + "/beds_killed/" + e.path().filename().string(), fs::copy_options::overwrite_existing);
  std::string killed = patch_scenario(dir, "killed", "0.0001 min", "0.05 h", "beds_killed");
  std::string out = dir + "/killed";
  bool finished = false;
  std::string unit = kill_at_checkpoint(dir, killed, out, "prepare", &finished);
  ASSERT_FALSE(unit.empty()) << "no checkpoint of the tilt appeared";
  ASSERT_FALSE(finished) << "the run was not killed at its checkpoint";

  rerun_and_expect_the_uninterrupted_result(killed, out, unit);
  // The preparation checkpoint is gone once the tilted bed exists.
  EXPECT_FALSE(has_checkpoint(unit + "/work", "prepare_"));
}

// A finished patch is skipped on a rerun only when its inputs are the same: a changed
// parameter recomputes it instead of handing back the old result (it once did: the threshold
// changed from 0.5 to 0.1 and the rerun said "finished earlier").
TEST(PatchResume, FinishedResultIsReusedOnlyForTheSameInputs) {
  std::string dir = temp_dir("patch_rerun");
  Result r = tape_for(dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string scenario = patch_scenario(dir, "whole", "0 min");
  r = run("run " + scenario + " --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("(computed"));
  r = run("run " + scenario + " --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("(finished earlier"));
  r = run("run " + scenario + " --out " + dir + "/out --set components.patch.threshold=0.1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("computed for other inputs"));
  EXPECT_THAT(r.output, HasSubstr("(computed"));
  EXPECT_THAT(r.output, ::testing::Not(HasSubstr("(finished earlier")));
}
