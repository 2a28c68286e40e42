// Degrees <-> radians, defined once. Every angle inside tidesurf is in radians (scenario values
// are converted by their declared unit); degrees appear only in files, logs and bins.
#pragma once

#include "framework/math.hpp"

namespace tidesurf {

/// Degrees to radians, evaluated as deg * pi / 180 (multiply first: the order the hand-written
/// conversions used, so replacing them changed no result).
constexpr double deg_to_rad(double deg) { return deg * constants::pi / 180.0; }

/// Radians to degrees, evaluated as rad * 180 / pi.
constexpr double rad_to_deg(double rad) { return rad * 180.0 / constants::pi; }

}  // namespace tidesurf
