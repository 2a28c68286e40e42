// Small builders shared by the DEM unit tests.
#pragma once

#include <vector>

#include "components/dem/patch/bed_builder.hpp"
#include "components/dem/engine/dem_system.hpp"

namespace tidesurf::dem::testing {

/// Frictionless-free-space defaults: a 4 x 4 m box (wide enough for 3 neighbour cells), no
/// floor unless asked, seed-study friction.
inline DemParams free_space_params(double eps = 0.55, double v = 0.1) {
  DemParams p;
  p.Lx = 4.0;
  p.Ly = 4.0;
  p.floor = false;
  p.eps_n = eps;
  p.eps_t = eps;
  p.expected_speed = v;
  p.skin = 0.005;
  return p;
}

/// `n` spheres of 5-8 cm (density 3000 kg/m^3) placed at random, without overlap, in a column
/// of solid fraction 0.35 over the floor of a 1.2 m periodic box, at rest; contacts stiff enough
/// for impacts at `expected_speed` with 3 % overlap. No drive is set.
inline DemSystem random_column(std::size_t n, std::uint64_t seed, double expected_speed) {
  DemParams p;
  p.Lx = p.Ly = 1.2;
  p.expected_speed = expected_speed;
  p.max_overlap_fraction = 0.03;
  BedSpec spec;
  spec.count = n;
  spec.r_min = 0.05;
  spec.r_max = 0.08;
  const auto radii = sample_radii(spec, seed);
  double H = 0;
  const auto pos = place_in_column(radii, p.Lx, p.Ly, 0.35, seed, &H);
  return DemSystem(p, radii, pos, 3000.0);
}

/// Runs until particles a and b have stopped touching (after having touched) or max_steps.
inline void run_through_contact(DemSystem& s, std::size_t a, std::size_t b, long max_steps) {
  bool touched = false;
  for (long k = 0; k < max_steps; ++k) {
    s.step();
    const bool now = s.contacts().history(a, b) != nullptr;
    if (now) touched = true;
    if (touched && !now) return;
  }
}

}  // namespace tidesurf::dem::testing
