// Poured-pile angle of repose: a column of spheres (seed size distribution) released from a
// narrow source at x = Lx/2 in a periodic box long in x and narrow in y (quasi-2-D heap) is
// poured (see below) onto the rigid frictional floor; once the heap is at rest (kinetic
// energy criterion) the slope of its free surface is fitted on both flanks. Compare with the tilted-bed failure
// angle of bench/dem_vs_lammps/friction_angle.cpp (docs/dem.md "Friction angle").
//   angle_of_repose [N=600] [mu_r=1.05] [g=1e-3] [Lx=10] [src_w=1.0] [seed=1] [out.bin]
// CMake target angle_of_repose (bench/CMakeLists.txt): cmake --build build/release --target angle_of_repose
// Surface: highest grain top (z + R) per x-bin of width R_max; flank = bins between the
// peak and the toe whose height lies in [0.2, 0.8] of the peak height (excludes the rounded
// top and the toe); least-squares line through those (x, top) points; angle = atan|slope|.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "components/dem/patch/bed_builder.hpp"
#include "components/dem/engine/dem_system.hpp"
#include "framework/angles.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {

struct Fit {
  double slope = 0, angle_deg = 0;
  int n = 0;
};

Fit fit_line(const std::vector<double>& x, const std::vector<double>& z) {
  Fit f;
  f.n = static_cast<int>(x.size());
  if (f.n < 2) return f;
  double mx = 0, mz = 0;
  for (int i = 0; i < f.n; ++i) { mx += x[i]; mz += z[i]; }
  mx /= f.n; mz /= f.n;
  double sxx = 0, sxz = 0;
  for (int i = 0; i < f.n; ++i) { sxx += (x[i] - mx) * (x[i] - mx); sxz += (x[i] - mx) * (z[i] - mz); }
  f.slope = sxz / sxx;
  f.angle_deg = rad_to_deg(std::atan(std::fabs(f.slope)));
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t N = argc > 1 ? std::atoi(argv[1]) : 600;
  const double mu_r = argc > 2 ? std::atof(argv[2]) : 1.05;
  const double G = argc > 3 ? std::atof(argv[3]) : 1e-3;
  const double Lx = argc > 4 ? std::atof(argv[4]) : 10.0;
  const double src_w = argc > 5 ? std::atof(argv[5]) : 1.0;
  const unsigned seed = argc > 6 ? std::atoi(argv[6]) : 1;

  BedSpec spec;  // seed-study size distribution and grain density
  spec.count = N;
  DemParams p;
  p.Lx = Lx;
  p.Ly = 3.0 * (2.0 * spec.r_max + p.skin) * 1.005;  // narrowest box the cell list allows
  p.mu_r = mu_r;
  const double rho = spec.bulk_density / spec.packing_fraction;

  const std::vector<double> radii = sample_radii(spec, seed);
  double H = 0;
  std::vector<Vec3> pos = place_in_column(radii, src_w, p.Ly, 0.33, seed, &H);
  for (auto& c : pos) c.x() += 0.5 * (Lx - src_w);
  // Pour, not column collapse: the column is lowered as a rigid hopper at v_pour (its grains'
  // velocities are reset to (0, 0, -v_pour) every 0.5 s, spins to zero; g drifts them by only
  // g (0.5 s)^2 / 2 ~ 1e-4 m in between) and each grain is released once its centre is below
  // the heap's current peak + 0.4 m (peak of the grains that have landed), so it lands at ~sqrt(2 g 0.4) + v_pour ~ 0.05 m/s and the
  // flanks form by surface avalanches (angle of repose), not by the runout of a collapsing
  // column. Overlap rule with f = 3% at 0.06 m/s (softer than the 1% default, to keep dt
  // affordable; the slope is set by the friction coefficients, not by k_n, while overlaps
  // stay below a percent, which the log shows) and stop at 10%.
  const double v_pour = 0.02, drop = 0.4, chunk = 0.5;
  p.expected_speed = 0.06;
  p.max_overlap_fraction = 0.03;
  p.overlap_stop_fraction = 0.10;
  DemSystem s(p, radii, pos, rho);
  s.set_threads(1);
  s.set_acceleration([=](double) { return Vec3(0.0, 0.0, -G); });
  double M = 0;
  for (std::size_t i = 0; i < s.size(); ++i) M += s.mass(i);
  const double ke_unit = M * G * s.constants().r_min;
  std::printf("# N %zu mu_r %.3f g %.2e Lx %.2f Ly %.4f src_w %.2f column H %.2f m, k_n %.3e dt %.3e, v_pour %.3f drop %.2f\n",
              N, mu_r, G, Lx, p.Ly, src_w, H, s.k_n(), s.dt(), v_pour, drop);
  std::printf("# t_s KE/(M g R_min) max_overlap released peak_m\n");
  std::vector<std::uint8_t> held(s.size(), 1);
  // The peak is taken over grains released more than t_land ago (fall time of `drop` plus
  // margin), so grains still falling do not raise the release level (which would cascade).
  std::vector<double> t_rel(s.size(), 0.0);
  const double t_land = 1.5 * std::sqrt(2.0 * drop / G);
  std::size_t nrel = 0;
  double peak = 0;
  // Rest: all released and KE < 1e-6 M g R_min (bed builder's criterion) at two successive
  // 10 s checks, or 3000 s.
  int calm = 0;
  double next_print = 10.0;
  try {
    while (s.time() < 3000.0) {
      if (nrel < s.size()) {
        peak = 0;
        for (std::size_t i = 0; i < s.size(); ++i)
          if (!held[i] && s.time() - t_rel[i] > t_land)
            peak = std::max(peak, s.position(i).z() + s.radius(i));
        for (std::size_t i = 0; i < s.size(); ++i) {
          if (!held[i]) continue;
          if (s.position(i).z() < peak + drop) {
            held[i] = 0;
            t_rel[i] = s.time();
            ++nrel;
            continue;
          }
          s.set_velocity(i, Vec3(0.0, 0.0, -v_pour));
          s.set_spin(i, Vec3::Zero());
        }
      }
      s.advance_to(s.time() + chunk);
      if (s.time() < next_print - 1e-9) continue;
      next_print += 10.0;
      const double ke = s.kinetic_energy() / ke_unit;
      std::printf("%.0f %.3e %.4f %zu %.3f\n", s.time(), ke, s.max_overlap_ratio(), nrel, peak);
      std::fflush(stdout);
      if (nrel == s.size() && ke < 1e-6) { if (++calm >= 2) break; } else calm = 0;
    }
  } catch (const DemStabilityError& e) {
    std::printf("# stopped: %s\n", e.what());
    return 1;
  }
  if (argc > 7) s.save(argv[7]);

  // Free surface: highest grain top per x-bin.
  const double bw = spec.r_max;
  const int nb = static_cast<int>(Lx / bw);
  std::vector<double> top(nb, 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    double x = std::fmod(s.position(i).x(), Lx);
    if (x < 0) x += Lx;
    const int b = std::min(nb - 1, static_cast<int>(x / bw));
    top[b] = std::max(top[b], s.position(i).z() + s.radius(i));
  }
  int ipk = 0;
  for (int b = 0; b < nb; ++b) if (top[b] > top[ipk]) ipk = b;
  const double hpk = top[ipk];
  std::printf("# profile: x_bin_centre_m top_m\n");
  for (int b = 0; b < nb; ++b) std::printf("# %.3f %.3f\n", (b + 0.5) * bw, top[b]);
  Fit fits[2];
  for (int side = 0; side < 2; ++side) {
    std::vector<double> xs, zs;
    const int dir = side == 0 ? -1 : 1;
    for (int b = ipk; b >= 0 && b < nb; b += dir) {
      if (top[b] <= 0.0) break;  // reached bare floor: toe passed
      if (top[b] >= 0.2 * hpk && top[b] <= 0.8 * hpk) {
        xs.push_back((b + 0.5) * bw);
        zs.push_back(top[b]);
      }
    }
    fits[side] = fit_line(xs, zs);
  }
  int toe_l = ipk, toe_r = ipk;
  while (toe_l > 0 && top[toe_l - 1] > 0) --toe_l;
  while (toe_r < nb - 1 && top[toe_r + 1] > 0) ++toe_r;
  std::printf("peak %.3f m at x %.2f m; heap extent x %.2f..%.2f m (box 0..%.2f); KE %.3e M g R_min at t %.0f s\n",
              hpk, (ipk + 0.5) * bw, toe_l * bw, (toe_r + 1) * bw, Lx, s.kinetic_energy() / ke_unit, s.time());
  std::printf("left flank: %.1f deg (%d bins); right flank: %.1f deg (%d bins); mean %.1f deg\n",
              fits[0].angle_deg, fits[0].n, fits[1].angle_deg, fits[1].n,
              0.5 * (fits[0].angle_deg + fits[1].angle_deg));
  return 0;
}
