// `tidesurf validate` on a study prints the cost of its response table before anything runs
// (issue 14 item 4): units, beds, core-hours, wall on K ranks; the estimate follows the contact
// law. The numbers themselves are checked by hand in tests/unit/resurfacing/test_study_cost.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

#include "cli_helpers.hpp"

using namespace tidesurf::testing_cli;
using ::testing::HasSubstr;

namespace {

const std::string kStudy = std::string(TIDESURF_SOURCE_DIR) + "/scenarios/apophis_2029_study.yaml";

// Seconds of "<number> s|min|h" after `label` in the output (NaN when absent).
double seconds_after(const std::string& out, const std::string& label) {
  const std::regex re(label + "([0-9.]+) (s|min|h)\\b");
  std::smatch m;
  if (!std::regex_search(out, m, re)) return NAN;
  const double v = std::stod(m[1]);
  return m[2] == "h" ? v * 3600 : m[2] == "min" ? v * 60 : v;
}

double number_after(const std::string& out, const std::string& label) {
  const std::regex re(label + "([0-9.e+-]+)");
  std::smatch m;
  return std::regex_search(out, m, re) ? std::stod(m[1]) : NAN;
}

}  // namespace

TEST(StudyCostCli, ValidatePrintsUnitsBedsAndCoreHours) {
  const Result r = run("validate " + kStudy + " --ranks 256 --set components.study.contact_law=constant_stiffness");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("units: 655 patches of 7141 grains from the pooled facets of 33 orientations"));
  EXPECT_THAT(r.output, HasSubstr("pilot 197, then 458"));
  EXPECT_THAT(r.output, HasSubstr("tilted and settled beds: 655 (tilt_reuse 0"));
  EXPECT_THAT(r.output, HasSubstr("wall on 256 cores"));
  EXPECT_THAT(r.output, HasSubstr("scenario is valid; nothing was run"));
  // The table's core-hours are its 655 patches' (no tilted bed shared).
  const double patch = seconds_after(r.output, "per patch: ");
  const double total_h = number_after(r.output, "total: ");
  ASSERT_TRUE(patch > 0 && total_h > 0) << r.output;
  EXPECT_NEAR(total_h, 655 * patch / 3600, 0.01 * total_h) << r.output;
  // 256 ranks: the pilot's 197 in one wave, the other 458 in two: 3 patch times (+ the bed).
  const double wall = seconds_after(r.output, "wall on 256 cores \\(ranks x unit_threads\\): ");
  EXPECT_NEAR(wall, 3 * patch, 0.01 * wall) << r.output;

  // The seed's contact (dt ~7 ms against 0.43 ms): ~17x fewer steps, the same units.
  const Result s = run("validate " + kStudy + " --set components.study.contact_law=seed_table");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  EXPECT_THAT(s.output, HasSubstr("seed table: k_n"));
  const double seed_patch = seconds_after(s.output, "per patch: ");
  EXPECT_GT(patch / seed_patch, 10) << s.output;
  EXPECT_LT(patch / seed_patch, 25) << s.output;
}

TEST(StudyCostCli, RanksMustBeAWholeNumber) {
  for (const char* bad : {"0", "-3", "two", ""}) {
    const Result r = run("validate " + kStudy + " --ranks=" + bad);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr("--ranks")) << bad;
  }
}
