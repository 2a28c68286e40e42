// Issue 18, class 6: when a fixed step is coarse (components/spin/step_rule.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "components/spin/step_rule.hpp"

using namespace tidesurf;

// Apophis 2029 by hand: P = 30.6 h = 110,160 s, tau_spin = P / 2 pi = 17,532.6 s; perigee
// q = 38,011.5 km at v_q = sqrt(v_inf^2 + 2 GM/q) = sqrt(5.8414^2 + 2 x 398,600.4 / 38,011.5)
// = 7.4226 km/s, tau_encounter = q / v_q = 5,121.07 s. The encounter is the shorter: limit 51.21 s.
TEST(StepRule, ApophisLimitIsAHundredthOfTheEncounterTime) {
  const double P = 30.6 * 3600;
  const double v_q = std::sqrt(5.8414 * 5.8414 + 2 * 398600.435436 / 38011.5);
  const double tau_enc = 38011.5 / v_q;
  EXPECT_NEAR(tau_enc, 5121.07, 0.01);
  const StepCheck ok = check_fixed_step(10.0, P, tau_enc, "step");  // spin.rk4's default
  EXPECT_FALSE(ok.coarse);
  EXPECT_TRUE(ok.warning.empty());
  EXPECT_NEAR(ok.tau_spin, 17532.6, 0.1);
  EXPECT_NEAR(ok.limit, 51.2107, 1e-4);
  EXPECT_FALSE(check_fixed_step(51.2, P, tau_enc, "step").coarse);
  const StepCheck bad = check_fixed_step(51.22, P, tau_enc, "step");
  EXPECT_TRUE(bad.coarse);
  EXPECT_NE(bad.warning.find("against the encounter"), std::string::npos) << bad.warning;
  EXPECT_NE(bad.warning.find("lower step to 51.21 s"), std::string::npos) << bad.warning;
}

// Without the torque there is no encounter time scale: only the spin's, P / (2 pi) / 100.
TEST(StepRule, WithoutTheEncounterTheSpinPeriodSetsTheLimit) {
  const double inf = std::numeric_limits<double>::infinity();
  const double P = 2 * 3.14159265358979323846 * 1000.0;  // tau_spin = 1000 s
  EXPECT_NEAR(check_fixed_step(1.0, P, inf, "step").limit, 10.0, 1e-12);
  EXPECT_FALSE(check_fixed_step(9.99, P, inf, "step").coarse);
  const StepCheck bad = check_fixed_step(10.5, P, inf, "step");
  EXPECT_TRUE(bad.coarse);
  EXPECT_NE(bad.warning.find("against the spin"), std::string::npos) << bad.warning;
  // A fast spinner against a slow encounter: the spin wins.
  EXPECT_NE(check_fixed_step(10.5, P, 1e6, "step").warning.find("against the spin"), std::string::npos);
}
