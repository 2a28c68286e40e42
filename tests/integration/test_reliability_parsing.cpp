// Issue 18, class 1: scenario parsing cannot crash or explode. Each input here crashed, grew past
// several GB, or passed silently before the YAML limits (framework/yaml_guard.*), the sweep
// validation and the thread cap.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/integration/cli_helpers.hpp"

using namespace tidesurf::testing_cli;
using ::testing::HasSubstr;

namespace {

const std::string kBase =
    "time: {start: -1 h, stop: 1 h, sync: 600 s}\n"
    "components:\n"
    "  earth:\n"
    "    type: ephemeris.hyperbola\n"
    "    v_inf: 5.8414 km/s\n"
    "  out: {type: output.csv, channels: [earth.distance]}\n";

// Ten levels of ten aliases each: 10^10 values when expanded, 300 bytes as text.
std::string alias_bomb() {
  std::string s = "{l0: &l0 [x, x, x, x, x, x, x, x, x, x]";
  for (int i = 1; i < 10; ++i) {
    std::string prev = "*l" + std::to_string(i - 1);
    s += ", l" + std::to_string(i) + ": &l" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) s += (k ? ", " : "") + prev;
    s += "]";
  }
  return s + "}";
}

}  // namespace

TEST(ReliabilityParsing, SelfReferencingAliasInSetIsExit2NotACrash) {
  std::string dir = temp_dir("rel_alias_set");
  std::string s = write(dir + "/s.yaml", kBase);
  expect_both_refuse(s, "--out " + dir + "/out --set 'components.earth.v_inf=&a [*a]'", {"--set", "nests deeper than"});
}

TEST(ReliabilityParsing, AliasBombInSetIsExit2) {
  std::string dir = temp_dir("rel_bomb_set");
  std::string s = write(dir + "/s.yaml", kBase);
  Result r = run("validate " + s + " --set 'components.earth.v_inf=" + alias_bomb() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("expands to more than"));
}

TEST(ReliabilityParsing, AliasesInSweepCasesAreExit2AtTheirLine) {
  std::string dir = temp_dir("rel_alias_sweep");
  std::string self = write(dir + "/self.yaml", kBase + "sweep:\n  cases:\n    a: {components.earth.v_inf: &x [*x]}\n");
  std::string bomb = write(dir + "/bomb.yaml", kBase + "sweep:\n  cases:\n    a: {components.earth.v_inf: " +
                                                   alias_bomb() + "}\n");
  for (const auto& s : {self, bomb}) expect_both_refuse(s, "--out " + dir + "/out", {s + ":9:"});
}

TEST(ReliabilityParsing, DuplicateKeysAreExit2WithBothLines) {
  std::string dir = temp_dir("rel_dup");
  std::string s = write(dir + "/s.yaml", kBase + "time: {start: 0 h, stop: 1 h}\n");
  Result r = run("validate " + s);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(s + ":7:"));
  EXPECT_THAT(r.output, HasSubstr("duplicate key 'time': it is also at line 1"));
  std::string v = write(dir + "/v.yaml", "time: {start: -1 h, stop: 1 h, sync: 600 s}\ncomponents:\n  earth:\n"
                             "    type: ephemeris.hyperbola\n    v_inf: 5.8414 km/s\n    v_inf: 7 km/s\n"
                             "  out: {type: output.csv, channels: [earth.distance]}\n");
  r = run("validate " + v);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(v + ":6:"));
  EXPECT_THAT(r.output, HasSubstr("duplicate key 'v_inf': it is also at line 5"));
}

TEST(ReliabilityParsing, DeepNestingAndHugeFilesAreExit2) {
  std::string dir = temp_dir("rel_deep");
  std::string deep = write(dir + "/deep.yaml", kBase + "x: " + std::string(10000, '[') + std::string(10000, ']') + "\n");
  Result r = run("validate " + deep);
  EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 500);
  EXPECT_THAT(r.output, HasSubstr("nests brackets deeper than 64 levels"));
  r = run("validate " + deep + " --set 'x=" + std::string(5000, '[') + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 500);
  std::string huge = write(dir + "/huge.yaml", kBase + "# " + std::string(5u << 20, 'x') + "\n");
  r = run("validate " + huge);
  EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 500);
  EXPECT_THAT(r.output, HasSubstr("bytes, more than the 4194304"));
}

TEST(ReliabilityParsing, ValidateChecksEverySweepCaseAtItsLine) {
  std::string dir = temp_dir("rel_sweep_validate");
  std::string s = write(dir + "/s.yaml", kBase + "sweep:\n  cases:\n    good: {components.earth.v_inf: 6 km/s}\n"
                                                 "    bad: {components.earth.v_inf: 6 km}\n");
  Result r = run("validate " + s);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(s + ":10:"));
  EXPECT_THAT(r.output, HasSubstr("components.earth.v_inf"));
  EXPECT_THAT(r.output, HasSubstr("is a length but"));
  // The run refuses before the first case runs.
  r = run("run " + s + " --out " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(s + ":10:"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/good/out.csv")) << "no case may run before all are valid";
  std::string v = write(dir + "/v.yaml", kBase + "sweep:\n  key: components.earth.v_inf\n  values: [6 km/s, 7 kg]\n");
  r = run("validate " + v);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(v + ":9:"));
  std::string ok = write(dir + "/ok.yaml", kBase + "sweep:\n  key: components.earth.v_inf\n  values: [6 km/s, 7 km/s]\n");
  r = run("validate " + ok);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("sweep: 2 cases, each valid"));
}

TEST(ReliabilityParsing, EmptySweepsAndFolderEscapingCaseNamesAreExit2) {
  // Before: 'cases: {}' ran the scenario once as if there were no sweep (exit 0), and a case
  // named ../x wrote into the hidden folder .._x.
  std::string dir = temp_dir("rel_sweep_empty");
  struct Case {
    std::string sweep, line, expect;
  };
  for (const Case& c : {Case{"sweep:\n  cases: {}\n", ":8:", "'cases' is empty"},
                        Case{"sweep:\n  key: components.earth.v_inf\n  values: []\n", ":9:", "'values' is empty"},
                        Case{"sweep:\n  cases:\n    ../x: {components.earth.v_inf: 6 km/s}\n", ":9:",
                             "may not be empty or start with '.'"}}) {
    std::string s = write(dir + "/s.yaml", kBase + c.sweep);
    expect_both_refuse(s, "--out " + dir + "/out", {s + c.line, c.expect});
    EXPECT_FALSE(std::filesystem::exists(dir + "/out/out.csv")) << "nothing may run: " << c.sweep;
  }
}

TEST(ReliabilityParsing, SweepValuesOfTheWrongKindAreExit2AtTheirLine) {
  // Found by the scenario fuzz harness (12-21): 'count: sweep3' escaped yaml-cpp's conversion as
  // an uncaught exception (terminate); a list as the key, likewise. A 'from' near LONG_MAX made
  // from + i overflow.
  std::string dir = temp_dir("rel_sweep_kind");
  struct Case {
    std::string sweep, line, expect;
  };
  for (const Case& c :
       {Case{"sweep:\n  key: run.threads\n  range: {from: 0, count: sweep3}\n", ":9:",
             "'count' is a whole number from 1 to 100000; got 'sweep3'"},
        Case{"sweep:\n  key: run.threads\n  range: {from: 9223372036854775807, count: 3}\n", ":9:",
             "'from' is a whole number from -1000000000000 to 1000000000000"},
        Case{"sweep:\n  key: run.threads\n  range: {from: [1], count: 2}\n", ":9:", "'from' is a whole number"},
        Case{"sweep:\n  key: [run.threads]\n  values: [1, 2]\n", ":8:", "a value of the wrong kind"}}) {
    std::string s = write(dir + "/s.yaml", kBase + c.sweep);
    expect_both_refuse(s, "--out " + dir + "/out", {s + c.line, c.expect});
  }
}

TEST(ReliabilityParsing, SetInsideAListOrAScalarIsExit2) {
  // Found by the scenario fuzz harness (12-21): a --set key below a list or a scalar of the
  // file (here the output's channel list, and the ephemeris type) escaped yaml-cpp as
  // BadSubscript (terminate).
  std::string dir = temp_dir("rel_set_inside");
  std::string s = write(dir + "/s.yaml", kBase);
  expect_both_refuse(s, "--out " + dir + "/out --set components.out.channels.x=1",
                     {"--set", "'x' cannot be set inside 'channels', which is not a map"});
  expect_both_refuse(s, "--out " + dir + "/out --set components.earth.type.a.b=1",
                     {"--set", "'a' cannot be set inside 'type', which is not a map"});
}

TEST(ReliabilityParsing, ANulByteInTheFileIsExit2AtItsPlace) {
  // Before: yaml-cpp dropped the NUL, read the sync as 600 s and the run went on with exit 0.
  std::string dir = temp_dir("rel_nul");
  std::string text = kBase;
  text.replace(text.find("600 s"), 5, std::string("600") + '\0' + " s");
  std::string s = write(dir + "/s.yaml", text);
  expect_both_refuse(s, "--out " + dir + "/out", {s + ":1:41", "control character 0x00 (NUL)"});
}

TEST(ReliabilityParsing, AFolderGivenAsTheScenarioIsNamedAsAFolder) {
  // Before: "a scenario is a YAML map", as if the file were empty.
  std::string dir = temp_dir("rel_folder_scenario");
  std::filesystem::create_directories(dir + "/s.yaml");
  expect_both_refuse(dir + "/s.yaml", "--out " + dir + "/out", {"s.yaml' is a folder; give the scenario's .yaml file"});
}

TEST(ReliabilityParsing, ThreadCountsAreCappedWithAClearMessage) {
  std::string dir = temp_dir("rel_threads");
  std::string s = write(dir + "/s.yaml", kBase);
  expect_both_refuse(s, "--out " + dir + "/out --set run.threads=100000", {"run.threads = 100000 is more than 8 x the"});
  Result r = run("validate " + s + " --set run.threads=2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(ReliabilityParsing, ScenarioNameCannotLeaveTheOutputFolder) {
  std::string dir = temp_dir("rel_name");
  std::string s = write(dir + "/s.yaml", kBase);
  Result r = run("validate " + s + " --set scenario.name=../../x");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("must be a plain name"));
}
