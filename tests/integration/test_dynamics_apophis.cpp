// The shipped Apophis scenario (scenarios/apophis_2029_x.yaml) end to end, reduced to a 600 s
// sync and without the VTK series and figures: documented files and columns, Earth on body +x
// at perigee, and a tape whose patch frames agree with the slopes of facets.csv.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "components/surface/tape_format.hpp"
#include "framework/angles.hpp"
#include "framework/json.hpp"
#include "tests/integration/test_dynamics_helpers.hpp"

using namespace tidesurf;
using namespace tidesurf::testing_cli;
using namespace tidesurf::testing_dyn;
using ::testing::HasSubstr;

TEST(DynamicsApophis, XScenarioWritesTapeSpinAndFacetsConsistently) {
  const std::string dir = temp_dir("apophis_x");
  Result r = run("run " + source("scenarios/apophis_2029_x.yaml") + " --out " + dir +
                 " --set time.sync=600s --set outputs=[tape,facets,spin_csv]");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("met by shooting in"));

  std::string header;
  auto spin = read_csv(dir + "/spin.csv", &header);
  EXPECT_EQ(header, "t_s,q0,q1,q2,q3,wx_radps,wy_radps,wz_radps,period_h");
  ASSERT_EQ(spin.size(), 37u);  // 6 h at 600 s, both ends
  EXPECT_NEAR(spin.front()[8], 30.6, 1e-6 * 30.6);  // hours (units: [..., h] in the scenario)

  // tape.json: Earth's direction in the body frame at perigee is +x (shooting to 1e-10 rad).
  const std::string meta = read(dir + "/tape.json");
  EXPECT_THAT(meta, HasSubstr("\"format_version\": 1"));
  EXPECT_THAT(meta, HasSubstr("\"facet_count\": 3996"));
  EXPECT_THAT(meta, HasSubstr("apophis_brozovic2018.obj"));
  const auto earth = tidesurf::read_json_file(dir + "/tape.json").at("orientation").at("earth_direction_body_t0").get<std::vector<double>>();
  ASSERT_EQ(earth.size(), 3u);
  EXPECT_NEAR(earth[0], 1.0, 1e-12);
  EXPECT_NEAR(std::hypot(earth[1], earth[2]), 0.0, 1e-9);

  const Tape tape = Tape::read(dir + "/tape.bin");
  ASSERT_EQ(tape.facet_count(), 3996u);
  ASSERT_EQ(tape.sample_count(), 37u);
  EXPECT_DOUBLE_EQ(tape.times().front(), -10800.0);
  EXPECT_DOUBLE_EQ(tape.times().back(), 10800.0);
  const auto initial = csv_column(dir + "/facets.csv", "initial_slope_deg");
  ASSERT_EQ(initial.size(), 3996u);
  double worst = 0.0;
  for (std::size_t i = 0; i < tape.facet_count(); ++i) {
    const Vec3 a = tape.sample(i, 0);
    // At the window start the patch x axis is the downslope direction: a_y = 0, a_x >= 0.
    EXPECT_LE(std::abs(a.y()), 1e-12 * a.norm()) << i;
    EXPECT_GE(a.x(), 0.0) << i;
    // ... and the slope from the patch components is the slope of facets.csv (9 digits there).
    const double slope = rad_to_deg(patch_slope(a));
    worst = std::max(worst, std::abs(slope - initial[i]));
  }
  EXPECT_LT(worst, 1e-6);
}
