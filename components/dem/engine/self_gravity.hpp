// Optional self-gravity of the DEM patch: the part of the grains' own gravity that the
// facet's tape does not already hold.
//
// Why a difference: the tape's g(t) is the whole asteroid's polyhedron gravity evaluated at
// the surface, so it already contains the mean field of the regolith layer at its top
// surface: a laterally infinite layer of surface density sigma_total pulls a point on top of
// it by -2 pi G sigma_total z_hat. Grain i really feels the other grains: the layers below
// pull it down and those above pull it up, -2 pi G (sigma_below - sigma_above) z_hat, where
// grains at exactly its height (and itself) pull it only sideways. What the tape misses is
//
//     g_extra_i = -2 pi G (sigma_below - sigma_above) + 2 pi G sigma_total
//               = 2 pi G (2 sigma_above + sigma_same)  z_hat,
//
// sigma_same = (m_i + mass of the others at exactly z_i) / (Lx Ly). In a bed with distinct
// heights sigma_same = m_i/(Lx Ly), 1/N of sigma_total, and this is the familiar
// 4 pi G sigma_above: ~0 at the top of the bed, ~4 pi G sigma_total at the floor (the layer
// above pulls up, and the tape's pull of the layer below is not there). The sigma_same term
// is the tape's pull of the grain's own share of the layer, which the grain does not feel;
// keeping it makes the slab exactly the horizontal mean of the direct sum (for coplanar
// lattices it is half a layer's worth, not 1/N).
//
// Modes:
//  - none:   all zero (the default; the tape alone).
//  - slab:   the formula above, sigma_above(z_i) = (mass of the particles whose centre is
//            strictly higher than z_i) / (Lx Ly). x, y components zero. O(N log N).
//  - direct: the minimum-image pairwise Newtonian field, plus the uniform-sheet field of the
//            periodic layer outside the minimum-image square (the far field that truncation
//            misses), plus +2 pi G sigma_total z_hat (the tape's copy of the mean field,
//            removed). For a wide uniform layer its horizontal mean equals `slab`; it adds the
//            grain-scale lateral and vertical fluctuations. O(N^2). See self_gravity.cpp for
//            the derivation and error of the far-field term.
//
// Lofted particles (Particles::lofted) get zero and exert nothing, and do not count in sigma.
// Results are deterministic and independent of the thread count.
//
// Measured on build/dem_bench_bed.bin (7146 grains, 8 x 8 m, sigma = 1303 kg/m^2; bench_dem
// BM_SelfGravity, Release, EPYC 2.1 GHz, idle): slab 0.44 ms per evaluation (the sort), direct
// 108 ms on 1 thread and 54.5 ms on 2; one DEM step of that bed takes ~0.9 ms, so neither should run
// every step: the field changes only as the grains rearrange. Size relative to |g| = 3e-5
// m/s^2: at most 4 pi G sigma = 3.6 % (floor), mean +1.06 % (upward) over the top 3 R_max;
// direct's lateral part is at most 0.24 %, and its band means differ from the slab's by at most
// 0.2 % of |g| (the floor layer, where near-coplanar neighbours pull mostly sideways).
#pragma once

#include <string>
#include <vector>

#include "components/dem/engine/particles.hpp"
#include "framework/math.hpp"

namespace tidesurf::dem {

/// radial: the shell theorem about the centre of mass (a grain feels the mass closer to the
/// centre as a point there, and nothing of the mass farther out), less its net force (which
/// Newton's field does not have): the field of a free, nearly spherical rubble pile
/// (rubble_pile.hpp), not of a patch.
enum class SelfGravityMode { none, slab, direct, radial };

/// "none", "slab" or "direct". Throws std::invalid_argument naming the valid choices.
SelfGravityMode parse_self_gravity_mode(const std::string& name);
/// The name parse_self_gravity_mode accepts for `mode`.
const char* to_string(SelfGravityMode mode);

struct SelfGravityOptions {
  SelfGravityMode mode = SelfGravityMode::none;
  double G = 6.67430e-11;  ///< m^3 kg^-1 s^-2
  /// direct: the pair distance is floored at softening_fraction (R_i + R_j), so touching or
  /// slightly overlapping grains stay finite. 1 keeps the exact point-mass field of two
  /// uniform spheres for every non-overlapping pair. Must be > 0.
  double softening_fraction = 1.0;
  /// direct: add the field of the periodic layer outside the minimum-image square (treated
  /// as uniform sheets). Off gives the bare minimum-image sum (for tests).
  bool far_field = true;
  /// direct: remove the layer's mean surface field that the tape already holds
  /// (+2 pi G sigma_total z_hat). Off gives the bare Newtonian field, which conserves
  /// momentum (for tests).
  bool subtract_tape_field = true;
};

/// Per-particle extra acceleration (m/s^2, patch frame) of the patch's own gravity minus the
/// mean field of the layer at its top surface (which the tape already holds). ax, ay, az are
/// resized to p.size(). Lx, Ly: the periodic box (m). threads: OpenMP threads, 0 = OpenMP's
/// default; the results do not depend on it. Throws std::invalid_argument on a bad box,
/// options or inconsistent particle arrays.
void self_gravity_acceleration(const Particles& p, double Lx, double Ly,
                               const SelfGravityOptions& options, std::vector<double>& ax,
                               std::vector<double>& ay, std::vector<double>& az, int threads);

/// The field as a DemSystem holds it (DemSystem::set_self_gravity): the options and the extra
/// acceleration per grain, computed from the positions of the last neighbour-list rebuild (the
/// field changes only as grains rearrange). Not in files: a loaded system has none until set.
struct SelfGravityField {
  SelfGravityOptions options;   ///< mode none (the default): no field
  std::vector<double> x, y, z;  ///< m/s^2 per grain, patch frame; empty without a field

  bool on() const { return !x.empty(); }
  /// The extra acceleration of grain i (m/s^2), zero without a field.
  Vec3 acceleration(std::size_t i) const { return on() ? Vec3(x[i], y[i], z[i]) : Vec3::Zero(); }
  /// Recomputes the field of `options` for the positions in `at` (box Lx x Ly).
  void update(const Particles& at, double Lx, double Ly, int threads) {
    self_gravity_acceleration(at, Lx, Ly, options, x, y, z, threads);
  }
  void clear() {
    x.clear();
    y.clear();
    z.clear();
  }
};

}  // namespace tidesurf::dem
