// The ports every ephemeris component writes, so that swapping `type:` changes nothing else.
#pragma once

#include <vector>

#include "framework/component.hpp"
#include "framework/math.hpp"
#include "framework/parameters.hpp"
#include "framework/units.hpp"

namespace tidesurf {

/// The `gm` parameter of every ephemeris, its default Earth's GM of framework/math.hpp (the one
/// definition; 15 digits print it exactly as 398600.435436 km^3/s^2).
inline void declare_earth_gm(ParameterSet& p) {
  p.real("gm", "km^3/s^2", format_quantity(constants::GM_earth, "km^3/s^2", 15),
         "Earth's GM (DE430), published on earth.gm for the tide and the torque.")
      .above(0);
}

inline std::vector<Port> ephemeris_outputs() {
  return {
      {"earth.position", "Vec3", "m", "Earth's centre relative to the asteroid's centre, inertial frame", false,
       {"x_m", "y_m", "z_m"}},
      {"earth.velocity", "Vec3", "m/s", "Earth's velocity relative to the asteroid, inertial frame", false,
       {"vx_mps", "vy_mps", "vz_mps"}},
      {"earth.distance", "Scalar", "m", "|earth.position|", false, {"distance_m"}},
      {"earth.gm", "Scalar", "m^3/s^2", "Earth's GM (constant), for the tide and the torque", false, {"gm_m3ps2"}},
  };
}

}  // namespace tidesurf
