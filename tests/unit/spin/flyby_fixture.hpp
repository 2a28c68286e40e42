// Test-local two-body hyperbola for Earth relative to the asteroid (the real ephemeris
// component lives in components/ephemeris and is not linked by test_spin).
// Apophis 2029 defaults (docs/design.md, Ephemeris): perigee q = 38011.5 km, v_inf = 5.8414 km/s,
// GM_E = constants::GM_earth. Orbit in the inertial x-y plane, perigee at t = 0 with the
// asteroid on +x of Earth (so Earth is on -x of the asteroid), motion toward +y (h along +z).
#pragma once

#include <cmath>

#include "framework/math.hpp"

namespace tidesurf::test {

struct Hyperbola {
  double gm = constants::GM_earth;  // m^3/s^2
  double q = 38011.5e3;         // m
  double v_inf = 5.8414e3;      // m/s

  double a() const { return gm / (v_inf * v_inf); }  // |semi-major axis|
  double e() const { return 1.0 + q / a(); }
  double n() const { return std::sqrt(gm / (a() * a() * a())); }

  /// Asteroid relative to Earth, perifocal = inertial frame: position and velocity.
  void asteroid(double t, Vec3& r, Vec3& v) const {
    const double M = n() * t, ecc = e(), A = a();
    // Hyperbolic Kepler e sinh H - H = M by Newton from asinh(M/e) (monotone, converges fast).
    double H = std::asinh(M / ecc);
    for (int i = 0; i < 50; ++i) {
      const double dH = (ecc * std::sinh(H) - H - M) / (ecc * std::cosh(H) - 1.0);
      H -= dH;
      if (std::abs(dH) < 1e-15 * (1.0 + std::abs(H))) break;
    }
    const double b = A * std::sqrt(ecc * ecc - 1.0);
    r = Vec3(A * (ecc - std::cosh(H)), b * std::sinh(H), 0.0);
    const double Hdot = n() / (ecc * std::cosh(H) - 1.0);
    v = Vec3(-A * std::sinh(H) * Hdot, b * std::cosh(H) * Hdot, 0.0);
  }
  /// Earth relative to the asteroid (what the spin model needs).
  Vec3 earth(double t) const {
    Vec3 r, v;
    asteroid(t, r, v);
    return -r;
  }
  Vec3 earth_velocity(double t) const {
    Vec3 r, v;
    asteroid(t, r, v);
    return -v;
  }
};

}  // namespace tidesurf::test
