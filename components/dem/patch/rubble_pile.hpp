// The seed's preparation (Kim et al. 2023, Sec. 2.2): "we settle just over 11,000 spherical
// particles in free space under the influence of only interparticle self gravity ... Once the
// initial cloud of particles has settled into a roughly spherical rubble pile, we carve out a
// region with periodic lateral boundaries". Here a cold cloud collapses under the radial
// (shell-theorem) field of self_gravity.hpp, a square column is carved from the pile's centre
// and laid on the plane (docs/dem.md "Carved beds" says where this departs from the text).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "components/dem/engine/dem_system.hpp"

namespace tidesurf::dem {

struct RubblePileSpec {
  std::size_t count = 11000;     ///< grains in the pile (the seed's "just over 11,000")
  double cloud_fraction = 0.15;  ///< solid fraction of the initial random spherical cloud
  /// m^3 kg^-1 s^-2: Newton's by default. A larger G collapses the pile sqrt(G/G_N) times
  /// sooner (PileReport::max_overlap reports how deep its impacts press); docs/dem.md "Carved
  /// beds" measures the carved bed's failure angle at 1, 10 and 100 times Newton's.
  double G = 6.67430e-11;
  /// The pile is at rest when KE < rest_ke M g R_min, g = G M / R^2 at its surface.
  double rest_ke = 1e-6;
  /// Simulated time limits, in free-fall times of the initial cloud (sqrt(3 pi/(32 G rho))).
  double min_free_fall_times = 3.0;
  double max_free_fall_times = 12.0;
  /// s, the carved bed's settle on the plane at most: the column falls from its window's
  /// ragged floor and compacts, which at 1e-4 m/s^2 took more than 300 s on 6 of 7 beds.
  double settle_max_time = 1800.0;
};

struct PileReport {
  std::size_t grains = 0;
  double radius = 0;          ///< m, radius of the sphere holding 95 % of the mass
  double packing_fraction = 0;///< solid fraction inside half that radius
  double surface_gravity = 0; ///< m/s^2, G M / radius^2
  double free_fall_time = 0;  ///< s, of the initial cloud
  double simulated_time = 0;  ///< s
  double rest_ratio = 0;      ///< final KE over the rest level (<= 1: at rest)
  double max_overlap = 0;     ///< largest overlap / smaller radius seen at the progress samples
  std::int64_t steps = 0;
  bool at_rest() const { return rest_ratio <= 1.0; }
};

/// Radii (m) of n grains drawn from the size distribution, deterministic from the seed.
using RadiusSampler = std::function<std::vector<double>(std::size_t n)>;

/// spec.count grains (radii from `sample`, grain density `grain_density`) placed at random
/// without overlap in a sphere, at rest, collapsed under their own radial field until at rest
/// or the time limit. The contact law and stiffness are `contact`'s (its box and floor are
/// ignored: the pile floats in a periodic box four cloud radii wide). Deterministic from
/// `seed` (and the sampler).
DemSystem build_rubble_pile(const DemParams& contact, const RadiusSampler& sample,
                            double grain_density, const RubblePileSpec& spec,
                            std::uint64_t seed, PileReport* report = nullptr,
                            const std::function<void(const std::string&)>& progress = {});

struct CarvedPatch {
  std::vector<double> radii;
  std::vector<Vec3> positions;  ///< in [0, side)^2 x [0, ...), lowest grain on z = 0
  std::size_t dropped = 0;      ///< grains removed because they overlapped through a side
  double depth = 0;             ///< m, height of the carved window
};

/// The `count` grains nearest the pile's mid-plane among those whose centres lie in the
/// square column of side `side` about the pile's centre of mass, laid on z = 0 in the
/// periodic box [0, side)^2; a grain that overlaps another through a periodic side by more
/// than 1 % of the smaller radius is dropped (the smaller of the two). Throws
/// std::invalid_argument when the column's corners reach beyond the pile (too few grains).
CarvedPatch carve_patch(const DemSystem& pile, double side, std::size_t count);

}  // namespace tidesurf::dem
