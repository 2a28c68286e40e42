// The Roche limit a flyby is checked against (issue 18, class 6): the classical fluid Roche
// limit of a strengthless, self-gravitating body of uniform bulk density rho_b passing a planet,
//   d = 2.44 R_p (rho_p / rho_b)^(1/3) = 2.44 (3 GM_p / (4 pi G rho_b))^(1/3),
// written with the planet's GM so that no planet radius or density is needed. It is the seed
// paper's "canonical Roche limit (~3.4 Earth radii, given a bulk density of ~2 g cm^-3)"
// (Kim et al. 2023, Sec. 1): 2.44 (5.51 / 2.0)^(1/3) = 3.42. A rubble pile has little strength,
// so the fluid limit (not the rigid-body 1.26) is the one at which its surface and shape are no
// longer held: inside it a whole-body model with a fixed shape does not describe the flyby.
#pragma once

namespace tidesurf {

/// Roche's coefficient for a fluid satellite.
constexpr double kFluidRocheCoefficient = 2.44;

/// m; gm_planet in m^3/s^2, bulk_density in kg/m^3 (both > 0).
double fluid_roche_limit(double gm_planet, double bulk_density);

}  // namespace tidesurf
