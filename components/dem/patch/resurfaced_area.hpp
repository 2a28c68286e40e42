// Resurfaced area of a DEM patch: how much fresh (unweathered) surface the grain motion of one
// encounter exposes, measured in map view (projected onto the patch plane x-y, z = facet
// outward normal). Plain functions on plain arrays; the resurfacing component wraps them.
//
// docs/design.md "Resurfacing observer". For every counted particle i (moved significantly AND in
// the top layer at the encounter start), with d_i = |displacement| and R_i its radius:
//   A_sph,i = pi/2 R_i^2 (1 - cos phi_i),  phi_i = min(d_i / R_i, pi)
//             (the map-view area of the part of the sphere that was facing down and now faces
//             up after rolling by phi: the disc minus the half-ellipse of semi-axes R, R cos phi)
//   A_u,i   = pi R_i^2 min(1, d_i / (2 R_i))
//             (the uncovered area of the surface below the grain's initial footprint; linear
//             in d, an approximation of the exact pi R^2 - lens(R, R, d))
//   C_i     = min(A_u,i, sum_{j counted, j != i} lens(I_i, F_j))
//             (re-covering: the parts of i's initial footprint disc I_i that another counted
//             particle's final footprint disc F_j covers again; periodic images in x, y)
//   A_total = sum_i (A_sph,i + A_u,i - C_i),   percent = 100 A_total / (Lx Ly).
// docs/resurfacing.md states which approximations this makes and why.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "framework/math.hpp"

namespace tidesurf {

/// The patch box in the patch plane: lateral sizes (m) and whether x, y are periodic.
struct PatchBox {
  double lx = 8.0;  ///< m (the seed's 8 m)
  double ly = 8.0;  ///< m
  bool periodic = true;
  double area() const { return lx * ly; }  ///< m^2, the denominator of the patch percentage
};

/// Area (m^2) of the intersection ("lens") of two discs of radii r1, r2 whose centres are s
/// apart: 0 when disjoint, pi min(r1, r2)^2 when one contains the other.
double disc_overlap_area(double r1, double r2, double s);

/// A disc in the patch plane (centre x, y and radius r, m).
struct Disc {
  double x = 0, y = 0, r = 0;
};

/// Area (m^2) of disc `a` covered by the union of `others` (exact: the boundary of the
/// intersection, arcs of circles, integrated by Green's theorem; no periodic images, the
/// caller places the discs). Identical discs count once.
double disc_area_covered_by_union(const Disc& a, const std::vector<Disc>& others);

/// A_sph: map-view area of a sphere's newly exposed surface after it moved distance d (m^2).
double revealed_sphere_area(double radius, double distance);
/// A_u: uncovered area of the underlying surface after a grain moved distance d (m^2).
double uncovered_area(double radius, double distance);

/// Which particles lie in the top layer of the bed at the encounter start.
struct TopLayerOptions {
  double depth_factor = 3.0;  ///< the layer is depth_factor * R_max deep (the seed's 3 R_max)
  /// R_max (m): <= 0 takes the largest radius present; set it to the size distribution's
  /// upper bound (BedSpec::r_max) to use the nominal value instead of the sample's.
  double r_max = 0.0;
  /// Local surface height: the patch is cut into square columns of this side (m) and the
  /// surface of a column is the highest sphere top (z + R) whose centre lies in it. <= 0 picks
  /// 4 R_max (about 0.7 m for the seed radii: a dozen surface grains per column).
  double column_size = 0.0;
  /// false: one surface height for the whole patch, max(z + R) over all particles.
  bool per_column = true;
};

/// 1 for each particle whose centre lies within depth_factor * R_max below the local bed
/// surface height (z_i >= h(column of i) - depth), else 0. z is the height above the floor.
std::vector<std::uint8_t> top_layer_flags(const std::vector<double>& radius,
                                          const std::vector<Vec3>& initial_position,
                                          const PatchBox& box, const TopLayerOptions& opt = {});

/// 1 for each particle with |d_i| > threshold * R_i (docs/design.md: threshold 0.5 by default).
std::vector<std::uint8_t> moved_flags(const std::vector<double>& radius,
                                      const std::vector<Vec3>& displacement,
                                      double threshold = 0.5);

/// Displacements final - initial. With `wrapped` (positions folded into the periodic box),
/// x and y take the minimum image, which is right only while |d_x| < Lx/2 and |d_y| < Ly/2;
/// prefer the DEM's unwrapped displacements (DemSystem::displacement) when available.
std::vector<Vec3> displacements(const std::vector<Vec3>& initial, const std::vector<Vec3>& final_,
                                const PatchBox& box, bool wrapped);

struct ResurfacedArea {
  double sphere_m2 = 0.0;     ///< sum of A_sph over counted particles
  double uncovered_m2 = 0.0;  ///< sum of A_u
  double recovered_m2 = 0.0;  ///< sum of C_i (re-covered by others' final footprints)
  double total_m2 = 0.0;      ///< sphere + uncovered - recovered
  double patch_area_m2 = 0.0;
  double percent = 0.0;       ///< 100 total / patch area (not capped: may exceed 100)
  /// Exact map-view geometry of the seed's assumption 3 (docs/resurfacing.md "Exact
  /// footprints"): the area that the initial footprints of counted grains covered and no
  /// counted grain's final footprint covers, each point once (the union of the initial discs
  /// minus the union of the final ones, periodic images in x, y). Not the seed's formula:
  /// uncovered_m2 - recovered_m2 is the seed's linear approximation of it, summed per grain.
  double bare_union_m2 = 0.0;
  double total_union_m2 = 0.0;  ///< sphere_m2 + bare_union_m2
  std::size_t n_top = 0;      ///< particles in the top layer
  std::size_t n_moved = 0;    ///< particles that moved significantly (any depth)
  std::size_t n_counted = 0;  ///< both
  /// Net contribution A_sph + A_u - C of each particle (0 for particles not counted), m^2:
  /// for particle point data in the VTK output.
  std::vector<double> per_particle_m2;
};

/// The patch's resurfaced area. All arrays have one entry per particle; positions and
/// displacements in the patch frame (m). Throws RunError on inconsistent sizes or non-finite
/// or non-positive values, and (periodic box) when 4 R_max exceeds min(Lx, Ly), where the
/// minimum image would miss overlaps.
ResurfacedArea resurfaced_area(const std::vector<double>& radius,
                               const std::vector<Vec3>& initial_position,
                               const std::vector<Vec3>& displacement,
                               const std::vector<std::uint8_t>& in_top_layer,
                               const std::vector<std::uint8_t>& moved, const PatchBox& box);

/// Time series: frames[0] are the positions at the encounter start, frames[k] later ones.
/// The top layer is fixed at frame 0; "moved" is re-evaluated for each frame from the
/// displacement since frame 0, so a grain that came back stops counting. Returns one result
/// per frame (frame 0 gives 0). `wrapped`: see displacements().
std::vector<ResurfacedArea> resurfaced_area_series(const std::vector<double>& radius,
                                                   const std::vector<std::vector<Vec3>>& frames,
                                                   const std::vector<std::uint8_t>& in_top_layer,
                                                   const PatchBox& box, double threshold = 0.5,
                                                   bool wrapped = false);

}  // namespace tidesurf
