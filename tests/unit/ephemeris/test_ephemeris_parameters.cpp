// Both ephemerides declare Earth's GM from the one constant (framework/math.hpp).
#include <gtest/gtest.h>

#include "components/ephemeris/hyperbola_component.hpp"
#include "components/ephemeris/table_component.hpp"
#include "framework/units.hpp"

using namespace tidesurf;

TEST(EphemerisParameters, EarthGmDefaultIsTheConstantToTheBit) {
  for (const ComponentInfo& info : {HyperbolaEphemeris::info(), TableEphemeris::info()}) {
    const ParamSpec* gm = info.parameters.find("gm");
    ASSERT_NE(gm, nullptr) << info.type;
    EXPECT_EQ(gm->default_text, "398600.435436 km^3/s^2") << info.type;
    EXPECT_EQ(parse_quantity(gm->default_text).si, constants::GM_earth) << info.type;
  }
}
