#include "components/ephemeris/hyperbola_component.hpp"

#include <cmath>

#include "components/ephemeris/ephemeris_ports.hpp"
#include "framework/registry.hpp"
#include "framework/units.hpp"

namespace tidesurf {

ComponentInfo HyperbolaEphemeris::info() {
  ComponentInfo i;
  i.type = "ephemeris.hyperbola";
  i.summary = "Earth relative to the asteroid on a two-body hyperbola (defaults: Apophis, 13 April 2029).";
  i.description =
      "Solves the hyperbolic Kepler equation in universal variables, accurate at |t| of days and as v_inf -> 0 "
      "(v_inf = 0 is the parabola). The asteroid's mass is neglected (1e-14 of Earth's). Orientation: the "
      "perifocal frame (x to perigee, z along the orbit's angular momentum) is rotated to the inertial frame by "
      "node, inclination and argument of perigee (3-1-3); all zero puts perigee on +x and the orbit in the x-y "
      "plane. Defaults from JPL close-approach data (orbit solution 220).";
  auto& p = i.parameters;
  p.real("perigee_radius", "km", "38011.5 km", "Perigee distance q from the asteroid's centre to Earth's (5.96 R_earth).")
      .above(0);
  p.real("v_inf", "km/s", "5.8414 km/s", "Hyperbolic excess speed (0 gives the parabola).").at_least(0);
  declare_earth_gm(p);
  p.epoch("perigee_epoch", "2029-04-13T21:46:12.746 TDB", "Epoch of perigee (TDB).");
  p.real("inclination", "deg", "0 deg", "Inclination of the orbit plane to the inertial x-y plane.").range(0, 180);
  p.real("node", "deg", "0 deg", "Longitude of the ascending node.").range(-360, 360);
  p.real("arg_perigee", "deg", "0 deg", "Argument of perigee.").range(-360, 360);
  p.real("planet_radius", "km", "6378.137 km",
         "Radius of the planet (Earth's equatorial radius, WGS-84); a perigee_radius inside it is refused.")
      .above(0);
  i.outputs = ephemeris_outputs();
  return i;
}

namespace {
HyperbolaParams to_orbit(const Parameters& p) {
  HyperbolaParams h;
  h.perigee_radius = p.real("perigee_radius");
  h.v_inf = p.real("v_inf");
  h.gm = p.real("gm");
  h.inclination = p.real("inclination");
  h.node = p.real("node");
  h.arg_perigee = p.real("arg_perigee");
  return h;
}
}  // namespace

HyperbolaEphemeris::HyperbolaEphemeris(const Parameters& params, const RunContext& ctx)
    : Component(params, ctx), orbit_(to_orbit(params)) {
  // Physical sanity: a perigee inside the planet is a collision, not a flyby, and a two-body
  // Newtonian orbit faster than light is no orbit at all.
  const HyperbolaParams& h = orbit_.params();
  if (!(h.perigee_radius > params.real("planet_radius")))
    params.fail("perigee_radius", "perigee_radius " + format_quantity(h.perigee_radius, "km") +
                                      " is inside the planet (planet_radius " +
                                      format_quantity(params.real("planet_radius"), "km") +
                                      "): the body would hit it; a flyby needs a larger perigee_radius");
  constexpr double kLightSpeed = 299792458.0;  // m/s
  const double v_perigee = std::sqrt(h.v_inf * h.v_inf + 2 * h.gm / h.perigee_radius);
  if (!(v_perigee < kLightSpeed))
    params.fail(h.v_inf >= kLightSpeed ? "v_inf" : "perigee_radius",
                "the speed at perigee would be " + format_quantity(v_perigee, "km/s") +
                    ", not below the speed of light (299792.458 km/s); this Newtonian orbit is impossible");
  offset_ = ctx.epoch_tdb - params.epoch("perigee_epoch");
}

void HyperbolaEphemeris::connect(Bus& bus) {
  auto state = [this](double t) {
    try {
      return orbit_.state(t + offset_);
    } catch (const EphemerisError& e) {
      throw RunError(name() + ": " + e.what());
    }
  };
  earth_.publish(bus, *this, state, orbit_.params().gm);
}

void HyperbolaEphemeris::initialize(double) {
  // A closed-form orbit has "produced" every time at once: consumers that must look ahead
  // (shooting for the attitude at perigee) may. A numerical producer would publish only what
  // it has integrated.
  const double inf = std::numeric_limits<double>::infinity();
  earth_.produced(-inf, inf);
}

TIDESURF_REGISTER(HyperbolaEphemeris)

}  // namespace tidesurf
