// Extremes of the dynamics stage (issue 4, "Must show"), each a whole CLI run on a small
// ellipsoid (320 facets, Apophis-like semi-axes) so that each takes well under a second:
// perigee at 2 and 1.2 Earth radii (lofting reported, nothing NaN), a 2.3 h spin near breakup,
// a slow flyby (v_inf 0.3 km/s), and CVODE forced to fail (exit 1, clear message, no hang).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "components/spin/attitude.hpp"
#include "components/surface/tape_format.hpp"
#include "tests/integration/test_dynamics_helpers.hpp"

using namespace tidesurf;
using namespace tidesurf::testing_cli;
using namespace tidesurf::testing_dyn;
using ::testing::HasSubstr;

namespace {

struct CaseRun {
  Result result;
  std::string dir;
};

CaseRun run_case(const std::string& name, DynamicsCase c) {
  CaseRun r;
  r.dir = temp_dir("dyn_" + name);
  if (c.shape.empty()) c.shape = write_ellipsoid(r.dir + "/ellipsoid.obj", 0.21, 0.17, 0.15);
  const std::string yaml = write(r.dir + "/s.yaml", scenario_text(c));
  r.result = run("run " + yaml + " --out " + r.dir + "/out");  // not --quiet: the summary is checked
  return r;
}

// Every tape sample finite; returns the number of facet samples with a_z > 0 (lofting).
std::size_t check_tape_finite(const std::string& path) {
  const Tape t = Tape::read(path);
  std::size_t lofting = 0;
  for (std::size_t k = 0; k < t.sample_count(); ++k)
    for (std::size_t i = 0; i < t.facet_count(); ++i) {
      const Vec3 a = t.sample(i, k);
      EXPECT_TRUE(a.allFinite()) << "facet " << i << " sample " << k;
      if (a.z() > 0) ++lofting;
    }
  return lofting;
}

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

}  // namespace

TEST(DynamicsExtremes, PerigeeAtTwoEarthRadiiRunsClean) {
  DynamicsCase c;
  c.perigee = "2 R_earth";
  CaseRun r = run_case("2re", c);
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  EXPECT_THAT(r.result.output, HasSubstr("lofting"));  // the count is reported, whatever it is
  check_tape_finite(r.dir + "/out/tape.bin");
  for (double v : csv_column(r.dir + "/out/facets.csv", "max_slope_change_deg")) EXPECT_TRUE(std::isfinite(v));
  // Tide grows as q^-3: at 2 R_E the slope changes far exceed those at 5.96 R_E (~1.5 deg),
  // by roughly (5.96/2)^3 = 26 for the part linear in the tide.
  const auto change = csv_column(r.dir + "/out/facets.csv", "max_slope_change_deg");
  double big = 0;
  for (double v : change) big = std::max(big, std::abs(v));
  EXPECT_GT(big, 5.0);
}

TEST(DynamicsExtremes, PerigeeAtOnePointTwoEarthRadiiReportsLoftingWithoutNaN) {
  DynamicsCase c;
  c.perigee = "1.2 R_earth";
  CaseRun r = run_case("1p2re", c);
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  // At 1.2 R_E the tide at the tips (2 GM_E r/q^3 ~ 2.8e-4 m/s^2 at 210 m) exceeds self-gravity
  // (~1e-4 m/s^2): grains are lifted, and the run must say so rather than produce NaN slopes.
  EXPECT_GT(check_tape_finite(r.dir + "/out/tape.bin"), 0u);
  EXPECT_GT(sum(csv_column(r.dir + "/out/facets.csv", "lofting")), 0.0);
  EXPECT_THAT(r.result.output, ::testing::Not(HasSubstr(" 0 lofting facets")));
  for (double v : csv_column(r.dir + "/out/spin.csv", "wz_radps")) EXPECT_TRUE(std::isfinite(v));
}

TEST(DynamicsExtremes, SpinNearBreakupPeriod) {
  // 2.3 h is about the breakup period sqrt(3 pi/(G rho)) = 2.33 h of a 2000 kg/m^3 sphere: the
  // elongated body's tips loft, centrifugal acceleration dominates, nothing becomes NaN.
  DynamicsCase c;
  c.period = "2.3 h";
  // Near breakup the run at rtol 1e-10 misses the 1e-10 rad shooting target (2.1e-9 rad),
  // which is exit 1; this test is about the spin, so the propagation is tightened.
  c.spin_extra = "    rtol: 1e-12\n";
  CaseRun r = run_case("breakup", c);
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  check_tape_finite(r.dir + "/out/tape.bin");
  const auto period = csv_column(r.dir + "/out/spin.csv", "period_s");
  ASSERT_FALSE(period.empty());
  EXPECT_NEAR(period.front(), 2.3 * 3600, 1e-6 * 2.3 * 3600);
  for (double p : period) EXPECT_TRUE(std::isfinite(p));
  EXPECT_GT(sum(csv_column(r.dir + "/out/facets.csv", "lofting")), 0.0);
}

TEST(DynamicsExtremes, SlowFlybyOfThreeHundredMetresPerSecond) {
  // v_inf 0.3 km/s: nearly parabolic, Earth lingers near perigee; the shooting still converges
  // and the window is integrated without failure.
  DynamicsCase c;
  c.v_inf = "0.3 km/s";
  CaseRun r = run_case("slow", c);
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  EXPECT_THAT(r.result.output, HasSubstr("met by shooting"));
  check_tape_finite(r.dir + "/out/tape.bin");
  for (double v : csv_column(r.dir + "/out/facets.csv", "max_slope_change_deg")) EXPECT_TRUE(std::isfinite(v));
}

TEST(DynamicsExtremes, CvodeFailureDuringShootingIsExitOneWithTheReason) {
  DynamicsCase c;
  c.spin_extra = "    rtol: 1e-10\n    max_step: 1 s\n    max_num_steps: 3\n";
  CaseRun r = run_case("cvode_fail_shoot", c);
  EXPECT_EQ(r.result.exit_code, 1) << r.result.output;
  EXPECT_THAT(r.result.output, HasSubstr("CV_TOO_MUCH_WORK"));
  EXPECT_THAT(r.result.output, HasSubstr("raise max_num_steps"));
  EXPECT_THAT(r.result.output, HasSubstr("shooting for Earth on body +x"));
  EXPECT_FALSE(std::filesystem::exists(r.dir + "/out/tape.bin"));  // no half-written tape
}

TEST(DynamicsExtremes, CvodeFailureWhileRunningIsExitOneWithTheReason) {
  // No shooting (start attitude given): the failure comes from the run's own advance.
  DynamicsCase c;
  c.orientation = "{quaternion: [1, 0, 0, 0]}";
  c.spin_extra = "    rtol: 1e-10\n    max_step: 1 s\n    max_num_steps: 3\n";
  CaseRun r = run_case("cvode_fail_run", c);
  EXPECT_EQ(r.result.exit_code, 1) << r.result.output;
  EXPECT_THAT(r.result.output, HasSubstr("spin (spin.cvode): propagation: spin.cvode: CV_TOO_MUCH_WORK"));
  EXPECT_FALSE(std::filesystem::exists(r.dir + "/out/tape.bin"));
}

TEST(DynamicsExtremes, Rk4AtTheSeedPapersStepAgreesWithTightCvodeAtPerigee) {
  // Same start attitude (no shooting, which would force both to the same target), Earth's torque
  // on: the attitude at perigee from RK4 at 0.1 s and CVODE at rtol 1e-12 agree to 1e-6 rad
  // (issue 4; measured in docs/spin.md: ~1e-12 rad).
  auto attitude_at_perigee = [&](const std::string& name, const std::string& type, const std::string& extra) {
    DynamicsCase c;
    c.spin_type = type;
    c.spin_extra = extra;
    c.orientation = "{quaternion: [0.8660254037844386, 0.1, 0.3, 0.3872983346207417]}";
    c.outputs = "[spin_csv]";
    CaseRun r = run_case(name, c);
    EXPECT_EQ(r.result.exit_code, 0) << r.result.output;
    auto rows = read_csv(r.dir + "/out/spin.csv");
    for (auto& row : rows)
      if (row[0] == 0.0) return Quat(row[1], row[2], row[3], row[4]);
    ADD_FAILURE() << "no row at t = 0";
    return Quat::Identity();
  };
  const Quat a = attitude_at_perigee("rk4", "spin.rk4", "    step: 0.1 s\n");
  const Quat b = attitude_at_perigee("cvode12", "spin.cvode", "    rtol: 1e-12\n    atol: 1e-14\n");
  // spin.csv prints 12 significant digits: 1e-11 is the reading floor, far below 1e-6.
  EXPECT_LT(attitude_angle(a, b), 1e-6);
}
