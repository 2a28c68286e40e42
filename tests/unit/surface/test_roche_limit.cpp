// Issue 18, class 6: the Roche limit a flyby is checked against (components/surface/roche_limit.hpp).
#include <gtest/gtest.h>

#include "components/surface/roche_limit.hpp"
#include "framework/math.hpp"

using namespace tidesurf;

// By hand through Earth's radius and mean density instead of its GM: 2.44 x 6371.0 km x
// (5513 / 2000)^(1/3) = 21,796 km; the GM route must agree to the 4 digits of 5513 kg/m^3 and
// 6371.0 km (0.02 %, taken as 0.1 %). It is the seed paper's "~3.4 Earth radii at ~2 g cm^-3".
TEST(RocheLimit, FluidLimitAtTwoGramsPerCubicCentimetreByHand) {
  const double d = fluid_roche_limit(constants::GM_earth, 2000.0);
  EXPECT_NEAR(d, 21796e3, 0.001 * 21796e3);
  EXPECT_NEAR(d / constants::R_earth, 3.42, 0.005);
  // d ~ rho^(-1/3): eight times the density halves it.
  EXPECT_NEAR(fluid_roche_limit(constants::GM_earth, 16000.0), d / 2, 1e-6 * d);
  // Apophis's 2029 perigee, 38,011.5 km, is outside it (the seed paper's statement).
  EXPECT_LT(d, 38011.5e3);
}
