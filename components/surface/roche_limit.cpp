#include "components/surface/roche_limit.hpp"

#include <cmath>

#include "framework/math.hpp"

namespace tidesurf {

double fluid_roche_limit(double gm_planet, double bulk_density) {
  return kFluidRocheCoefficient * std::cbrt(3.0 * gm_planet / (4.0 * constants::pi * constants::G * bulk_density));
}

}  // namespace tidesurf
