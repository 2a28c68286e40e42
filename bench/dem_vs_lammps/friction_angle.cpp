// Friction (failure) angle of a settled bed: rotate g from -z towards +x at a constant slow
// rate and record, per degree, the kinetic energy and the fraction of grains displaced by more
// than half their radius since the tilt began. (Kept beside the LAMMPS tools because it is
// built the same way, with g++ by hand; see docs/dem.md for the command and results.)
//   friction_angle [--settle=S] BED.bin G DEG_PER_S MAX_DEG [HOLD_DEG HOLD_S]
// With HOLD_DEG the tilt stops there and the bed is held for HOLD_S seconds. --settle=S first
// lets the bed relax untilted for S seconds at G (after its contact parameters were changed
// with bench/friction/set_param.py, say). At the end, the displacement per starting layer.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "components/dem/engine/dem_system.hpp"
#include "framework/angles.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

int main(int argc, char** argv) {
  double settle_s = 0.0;
  if (argc > 1 && std::strncmp(argv[1], "--settle=", 9) == 0) {
    settle_s = std::atof(argv[1] + 9);
    --argc;
    ++argv;
  }
  if (argc < 5) {
    std::fprintf(stderr, "usage: friction_angle [--settle=S] BED.bin G DEG_PER_S MAX_DEG [HOLD_DEG HOLD_S]\n");
    return 2;
  }
  DemSystem s = DemSystem::load(argv[1]);
  const double G = std::atof(argv[2]), rate = deg_to_rad(std::atof(argv[3]));
  const double max_deg = std::atof(argv[4]);
  const double hold = argc > 6 ? deg_to_rad(std::atof(argv[5])) : 1e9;
  const double hold_s = argc > 6 ? std::atof(argv[6]) : 0.0;
  if (settle_s > 0) {
    const double G0 = std::atof(argv[2]);
    s.set_acceleration([=](double) { return Vec3(0.0, 0.0, -G0); });
    s.advance_to(s.time() + settle_s);
    std::printf("# settled %.1f s untilted: KE %.4e J\n", settle_s, s.kinetic_energy());
  }
  s.reset_clock(0.0);
  s.set_acceleration([=](double t) {
    const double a = std::min(rate * t, hold);
    return Vec3(G * std::sin(a), 0.0, -G * std::cos(a));
  });
  s.mark_reference();
  double M = 0;
  for (std::size_t i = 0; i < s.size(); ++i) M += s.mass(i);
  std::printf("# deg t_s KE_J KE_over_MgR moved_frac mean_dx_m\n");
  const double t_end = std::min(deg_to_rad(max_deg), hold) / rate + hold_s;
  const double dt_out = hold_s > 0 ? 5.0 : deg_to_rad(1.0) / rate;
  try {
    while (s.time() < t_end - 1e-9) {
      s.advance_to(s.time() + dt_out);
      std::size_t moved = 0;
      double dx = 0;
      for (std::size_t i = 0; i < s.size(); ++i) {
        const Vec3 d = s.displacement(i);
        if (d.norm() > 0.5 * s.radius(i)) ++moved;
        dx += d.x() / static_cast<double>(s.size());
      }
      const double a = rad_to_deg(std::min(rate * s.time(), hold));
      const double ke = s.kinetic_energy();
      std::printf("%.2f %.1f %.4e %.4e %.4f %.4e\n", a, s.time(), ke,
                  ke / (M * G * s.constants().r_min), static_cast<double>(moved) / s.size(), dx);
      std::fflush(stdout);
    }
  } catch (const DemStabilityError& e) {
    std::printf("# stopped: %s\n", e.what());
  }
  // Where the bed failed: displacement since the tilt began against the grain's starting
  // height, in layers one mean diameter thick (floor-locked base vs surface failure).
  double rsum = 0, ztop = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    rsum += s.radius(i);
    ztop = std::max(ztop, s.position(i).z() - s.displacement(i).z());
  }
  const double layer = 2.0 * rsum / static_cast<double>(s.size());
  std::printf("# layer z0_lo_m z0_hi_m n moved_frac mean_dx_m\n");
  for (int k = 0; k * layer <= ztop; ++k) {
    std::size_t n = 0, moved = 0;
    double dx = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Vec3 d = s.displacement(i);
      const double z0 = s.position(i).z() - d.z();
      if (z0 < k * layer || z0 >= (k + 1) * layer) continue;
      ++n;
      if (d.norm() > 0.5 * s.radius(i)) ++moved;
      dx += d.x();
    }
    if (n == 0) continue;
    std::printf("# layer %.3f %.3f %zu %.4f %.4e\n", k * layer, (k + 1) * layer, n,
                static_cast<double>(moved) / n, dx / n);
  }
  return 0;
}
