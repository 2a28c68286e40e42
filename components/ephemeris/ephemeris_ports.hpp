// The ports every ephemeris component writes, so that swapping `type:` changes nothing else.
#pragma once

#include <vector>

#include "components/channels/shared_channels.hpp"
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
  return {Port::writes(channels::earth_position), Port::writes(channels::earth_velocity),
          Port::writes(channels::earth_distance), Port::writes(channels::earth_gm)};
}

}  // namespace tidesurf
