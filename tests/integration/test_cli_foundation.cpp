// The command line of issue 2: run, validate, describe, reference, exit codes and messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "tests/integration/cli_helpers.hpp"

using namespace tidesurf::testing_cli;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {
const std::string kTrajectory = source("scenarios/apophis_2029_trajectory.yaml");

std::string scenario_with(const std::string& dir, const std::string& earth_block, const std::string& extra = "") {
  return write(dir + "/s.yaml", "time: {start: -3 h, stop: 3 h, sync: 600 s}\n"
                                "components:\n"
                                "  earth:\n" + earth_block +
                                "  out:\n"
                                "    type: output.csv\n"
                                "    channels: [earth.position, earth.velocity]\n" + extra);
}
}  // namespace

TEST(CliFoundation, TrajectoryScenarioWritesTheDocumentedColumns) {
  std::string dir = temp_dir("traj");
  Result r = run("run " + kTrajectory + " --out " + dir + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string header;
  auto rows = read_csv(dir + "/trajectory.csv", &header);
  EXPECT_EQ(header, "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,distance_m");
  ASSERT_EQ(rows.size(), 361u);  // 6 h at 60 s, both ends
  EXPECT_DOUBLE_EQ(rows.front()[0], -10800.0);
  EXPECT_DOUBLE_EQ(rows[180][0], 0.0);
  // Perigee: 38,011.5 km and 7.4225 km/s as printed by JPL (speed to its last digit: +-0.5e-4 km/s
  // plus the 1e-4 km/s of the inputs' rounding).
  EXPECT_NEAR(rows[180][7], 38011.5e3, 0.5);
  double v = std::sqrt(rows[180][4] * rows[180][4] + rows[180][5] * rows[180][5] + rows[180][6] * rows[180][6]);
  EXPECT_NEAR(v, 7422.5, 0.15);
  // Distances at -3 h and -1 h against the closed form (80,309 km and 44,933 km to 1 km).
  EXPECT_NEAR(rows[0][7], 80309e3, 1e3);
  EXPECT_NEAR(rows[120][7], 44933e3, 1e3);
  std::string manifest = read(dir + "/manifest.json");
  EXPECT_THAT(manifest, HasSubstr("\"perigee_radius\": \"38011.5 km\""));
  EXPECT_THAT(manifest, HasSubstr("\"git_revision\""));
}

TEST(CliFoundation, TheVersionNamesTheCommitTheBinaryWasBuiltFrom) {
  // The revision used to be read when cmake configured, so a binary built after later commits
  // named an older one in every manifest and result file. It is read at build time now.
  Result head = run_command("git -C " + std::string(TIDESURF_SOURCE_DIR) + " rev-parse --short=7 HEAD");
  if (head.exit_code != 0) GTEST_SKIP() << "the source tree is not a git checkout: the revision is 'unknown'";
  std::string commit = head.output.substr(0, head.output.find('\n'));
  Result v = run("--version");
  ASSERT_EQ(v.exit_code, 0) << v.output;
  EXPECT_THAT(v.output, ::testing::AnyOf(HasSubstr("(git " + commit + ")"), HasSubstr("(git " + commit + "-dirty)")))
      << "HEAD is " << commit << ": the binary is older than the checkout (rebuild) or its revision is stale";
}

TEST(CliFoundation, ValidatePrintsTheResolvedGraph) {
  Result r = run("validate " + kTrajectory);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("1. earth (ephemeris.hyperbola)"));
  EXPECT_THAT(r.output, HasSubstr("2. trajectory (output.csv)  [output]"));
  EXPECT_THAT(r.output, HasSubstr("reads  earth.position : *  <- earth"));
  EXPECT_THAT(r.output, HasSubstr("nothing was run"));
}

TEST(CliFoundation, DescribeListsEveryParameterWithUnitAndDefault) {
  Result r = run("describe ephemeris.hyperbola");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* row : {"perigee_radius  38011.5 km  [real, km]", "v_inf           5.8414 km/s  [real, km/s]",
                          "gm              398600.435436 km^3/s^2", "perigee_epoch   2029-04-13T21:46:12.746 TDB",
                          "inclination     0 deg  [real, deg]", "node", "arg_perigee"})
    EXPECT_THAT(r.output, HasSubstr(row));
  Result all = run("describe");
  EXPECT_THAT(all.output, HasSubstr("ephemeris.table"));
  EXPECT_THAT(all.output, HasSubstr("output.csv"));
  EXPECT_EQ(run("describe ephemeris.hyperbol").exit_code, 2);
}

TEST(CliFoundation, ReferenceDocIsCurrent) {
  Result r = run("reference");
  ASSERT_EQ(r.exit_code, 0);
  // Compared as a boolean: on failure the hint matters, not two copies of the whole file.
  EXPECT_TRUE(r.output == read(source("docs/scenario-reference.md")))
      << "docs/scenario-reference.md is stale: regenerate it with\n"
         "  build/release/tidesurf reference --out docs/scenario-reference.md";
}

TEST(CliFoundation, UnknownTypeIsExit2WithPlaceAndHint) {
  std::string dir = temp_dir("bad_type");
  expect_exit(2, "run " + scenario_with(dir, "    type: ephemeris.hyperbol\n") + " --out " + dir,
              {"s.yaml:4:11: key 'components.earth.type': unknown component type 'ephemeris.hyperbol'; did you mean 'ephemeris.hyperbola'?"});
}

TEST(CliFoundation, UnknownKeyIsExit2WithDidYouMean) {
  std::string dir = temp_dir("bad_key");
  expect_exit(2, "run " + scenario_with(dir, "    type: ephemeris.hyperbola\n    perigee_radus: 38000 km\n"),
              {"s.yaml:5:5: key 'components.earth.perigee_radus': unknown key 'perigee_radus'; did you mean 'perigee_radius'?"});
}

TEST(CliFoundation, ValueWithoutUnitOrWithWrongDimensionIsExit2) {
  std::string dir = temp_dir("bad_unit");
  expect_exit(2, "validate " + scenario_with(dir, "    type: ephemeris.hyperbola\n    perigee_radius: 38011.5\n"),
              {"s.yaml:5:5: key 'components.earth.perigee_radius': '38011.5' has no unit; perigee_radius is a length, e.g. '38011.5 km'"});
  expect_exit(2, "validate " + scenario_with(dir, "    type: ephemeris.hyperbola\n    v_inf: 5.8 km\n"),
              {"key 'components.earth.v_inf': '5.8 km' is a length but v_inf needs a length/time (e.g. in km/s)"});
  expect_exit(2, "validate " + kTrajectory + " --set components.earth.perigee_radius=5.96",
              {"--set: key 'components.earth.perigee_radius': '5.96' has no unit"});
}

TEST(CliFoundation, MissingFileIsExit2) {
  std::string dir = temp_dir("missing_file");
  expect_exit(2, "run " + scenario_with(dir, "    type: ephemeris.table\n    file: horizons_apophis.txt\n"),
              {"s.yaml:5:5: key 'components.earth.file': file not found: " + dir + "/horizons_apophis.txt"});
  expect_exit(2, "run " + dir + "/no_such_scenario.yaml",
              {"cannot read scenario file"});
}

TEST(CliFoundation, TwoProducersOfOneChannelIsExit2) {
  std::string dir = temp_dir("two_producers");
  expect_exit(2,
              "validate " + scenario_with(dir, "    type: ephemeris.hyperbola\n",
                                          "  earth2:\n    type: ephemeris.hyperbola\n    v_inf: 6 km/s\n"),
              {"s.yaml:8:3: key 'components.earth2': channel 'earth.position' is produced by both 'earth' (line 3) and 'earth2'"});
}

TEST(CliFoundation, MalformedYamlIsExit2WithLine) {
  std::string dir = temp_dir("malformed");
  expect_exit(2, "run " + write(dir + "/s.yaml", "components:\n  earth: {type: ephemeris.hyperbola\n"),
              {"s.yaml:3:1: malformed YAML"});
}

TEST(CliFoundation, TableSampledFromTheHyperbolaReproducesIt) {
  // Sample the hyperbola every 10 min to a CSV table, read it back with ephemeris.table at 60 s:
  // the interpolated track must match the hyperbola within 1 m over the window.
  std::string dir = temp_dir("table");
  Result r = run("run " + kTrajectory + " --out " + dir + "/h10 --quiet --set time.sync=600s --set time.start=-3.5h --set time.stop=3.5h");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string csv = read(dir + "/h10/trajectory.csv");
  // The written header t_s,x_m,...,distance_m is the table's CSV schema (extra columns ignored).
  write(dir + "/table.csv", csv);
  std::string table_scenario = write(dir + "/t.yaml",
                                     "time: {start: -3 h, stop: 3 h, sync: 60 s}\n"
                                     "components:\n"
                                     "  earth:\n    type: ephemeris.table\n    file: table.csv\n"
                                     "  trajectory:\n    type: output.csv\n    file: trajectory.csv\n"
                                     "    channels: [earth.position, earth.velocity, earth.distance]\n");
  r = run("run " + table_scenario + " --out " + dir + "/t --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run("run " + kTrajectory + " --out " + dir + "/h1 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto table = read_csv(dir + "/t/trajectory.csv");
  auto exact = read_csv(dir + "/h1/trajectory.csv");
  ASSERT_EQ(table.size(), exact.size());
  double worst = 0;
  for (size_t i = 0; i < table.size(); ++i)
    for (int k = 1; k <= 3; ++k) worst = std::max(worst, std::fabs(table[i][k] - exact[i][k]));
  EXPECT_LT(worst, 1.0) << "worst position difference " << worst << " m";
}

TEST(CliFoundation, TableReadOutsideItsSpanIsExit1) {
  std::string dir = temp_dir("table_span");
  Result r = run("run " + kTrajectory + " --out " + dir + "/h --quiet --set time.sync=600s --set time.stop=1h");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  write(dir + "/table.csv", read(dir + "/h/trajectory.csv"));
  std::string s = write(dir + "/t.yaml",
                        "time: {start: -3 h, stop: 3 h, sync: 60 s}\n"
                        "components:\n  earth:\n    type: ephemeris.table\n    file: table.csv\n"
                        "  out:\n    type: output.csv\n    channels: [earth.position]\n");
  r = run("run " + s + " --out " + dir + "/t");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("run failed"));
  EXPECT_THAT(r.output, HasSubstr("table.csv"));
  EXPECT_THAT(read(dir + "/t/manifest.json"), HasSubstr("\"status\": \"failed\""));
}

TEST(CliFoundation, UsageErrorsAreExit2) {
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("rnu x.yaml").exit_code, 2);
  EXPECT_THAT(run("rnu x.yaml").output, HasSubstr("did you mean 'run'?"));
  EXPECT_EQ(run("run " + kTrajectory + " --outt x").exit_code, 2);
  EXPECT_EQ(run("--help").exit_code, 0);
}

TEST(CliFoundation, SweepRunsEachCaseOnceAndTablesThem) {
  std::string dir = temp_dir("sweep");
  std::string s = write(dir + "/s.yaml",
                        "time: {start: -1 h, stop: 1 h, sync: 600 s}\n"
                        "components:\n  earth: {type: ephemeris.hyperbola}\n"
                        "  out: {type: output.csv, channels: [earth.distance]}\n"
                        "sweep:\n  key: components.earth.perigee_radius\n  values: [30000 km, 40000 km, 50000 km]\n  name: q\n");
  Result r = run("run " + s + " --out " + dir + "/out --set sweep.values=[30000km,40000km]");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string cases = read(dir + "/out/cases.csv");
  EXPECT_THAT(cases, HasSubstr("q_30000km"));
  EXPECT_THAT(cases, HasSubstr("q_40000km"));
  EXPECT_THAT(cases, Not(HasSubstr("q_50000"))) << "--set sweep.values must shorten the sweep";
  auto rows = read_csv(dir + "/out/q_30000km/out.csv");
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_NEAR(rows[6][1], 30000e3, 1e-3);  // perigee at t = 0
  // A rerun with the same inputs recomputes nothing.
  r = run("run " + s + " --out " + dir + "/out --set sweep.values=[30000km,40000km]");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("(2 cases, 0 run)"));
  EXPECT_THAT(r.output, HasSubstr("finished earlier with the same inputs, skipped"));
}
