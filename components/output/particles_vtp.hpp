// Particles as VTK XML PolyData points, for ParaView (dem.patch's particles.pvd snapshots).
// The writer takes plain arrays, not the DEM's types: the DEM family (components/dem/patch)
// calls it, so output must not include dem (the family graph would have the cycle
// dem -> output -> dem), and the DEM keeps no VTK header of its own.
#pragma once

#include <string>
#include <vector>

#include "framework/math.hpp"

namespace tidesurf {

/// One snapshot, a value per particle in every array (the same length).
struct ParticleSnapshot {
  std::vector<Vec3> position;      ///< m
  std::vector<double> radius;      ///< m
  std::vector<Vec3> velocity;      ///< m/s
  std::vector<Vec3> displacement;  ///< m, from the start of the encounter
  std::vector<int> moved;          ///< 1: moved significantly, else 0
};

/// Write `snapshot` to `path`: points with vertex cells and the point arrays radius_m,
/// velocity_mps, displacement_m and moved (binary, zlib-compressed, inline). Throws
/// std::invalid_argument when the arrays differ in length, std::runtime_error when VTK cannot
/// write the file.
void write_particles_vtp(const std::string& path, const ParticleSnapshot& snapshot);

}  // namespace tidesurf
