// framework/angles.hpp: the one degree/radian conversion.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "framework/angles.hpp"
#include "framework/units.hpp"

using namespace tidesurf;

static_assert(deg_to_rad(180.0) == constants::pi, "usable in constant expressions");

TEST(Angles, ExactAtTheCardinalAngles) {
  EXPECT_EQ(deg_to_rad(0.0), 0.0);
  EXPECT_EQ(deg_to_rad(180.0), constants::pi);
  EXPECT_EQ(rad_to_deg(constants::pi), 180.0);
  EXPECT_EQ(deg_to_rad(-90.0), -constants::pi / 2);
  EXPECT_EQ(rad_to_deg(constants::pi / 2), 90.0);
}

TEST(Angles, RoundTripToRounding) {
  // Each conversion rounds twice (a product and a quotient), so a round trip may be off by a
  // few ulps: 4 eps relative is the bound, not a fit.
  const double eps = std::numeric_limits<double>::epsilon();
  for (double d = -360.0; d <= 360.0; d += 0.37) {
    EXPECT_LE(std::fabs(rad_to_deg(deg_to_rad(d)) - d), 4 * eps * std::fabs(d)) << d;
  }
}

TEST(Angles, ScenarioDegreesAreTheSameConversion) {
  // "35 deg" in a scenario and deg_to_rad(35) in code give the same radians.
  EXPECT_EQ(parse_quantity("1 deg").si, deg_to_rad(1.0));
  EXPECT_NEAR(parse_quantity("35 deg").si, deg_to_rad(35.0), 1e-16);
}
