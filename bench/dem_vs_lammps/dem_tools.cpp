// Helper for the LAMMPS side-by-side (the CMake target dem_tools, built by run.sh):
//   dem_tools export BED.bin OUT.data   writes a LAMMPS atom_style sphere data file and prints
//                                       the contact constants as shell variables
//   dem_tools run BED.bin STEPS THREADS [as-is]
//                                       steps the bed under g = 1e-4 m/s^2 and prints the
//                                       wall time and particle-steps/s; the grains are first
//                                       renumbered in space (sort_spatially, as build_bed
//                                       delivers them) unless "as-is" is given; also prints
//                                       state=<hash> of every position, velocity and spin
//                                       after the run (FNV-1a of their bits): two builds that
//                                       print the same hash computed the same bits
//                                       DEM_TOOLS_SIDEWAYS=A (m/s^2) adds a drive along x that
//                                       makes the bed slide and caps the springs (the rare
//                                       branches of the contact law), for such comparisons
//   dem_tools run-seed BED.bin STEPS THREADS
//                                       the same with the seed's contact (k_n per pair, from
//                                       its damping table; dem.patch's default) put on the bed
//                                       first: LAMMPS takes one k_n, so only our side runs it
//   dem_tools orders BED.bin STEPS TRIALS [TILE]
//                                       one thread, the same bed in several particle orders,
//                                       alternated, median and best of TRIALS: the file's order,
//                                       a random shuffle, sorted in space, and with TILE (the
//                                       size of the bed's identical tiles: 794 for the tiled
//                                       bench bed) the same shuffle in every tile and another
//                                       shuffle in each. Why the tiled bench bed runs faster
//                                       than a poured one (docs/performance.md).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <vector>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "components/dem/engine/dem_system.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {
double rate_of(DemSystem s, long steps) {
  s.set_acceleration([](double) { return Vec3(0, 0, -1e-4); });
  s.set_threads(1);
  s.step(100);  // warm-up
  const auto t0 = std::chrono::steady_clock::now();
  s.step(steps);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(s.size()) * static_cast<double>(steps) / sec;
}

/// FNV-1a over the bits of every grain's position, velocity and spin.
std::uint64_t state_hash(const DemSystem& s) {
  const Particles& p = s.particles();
  std::uint64_t h = 1469598103934665603ull;
  for (const auto* a : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz})
    for (const double v : *a) {
      std::uint64_t b;
      std::memcpy(&b, &v, sizeof b);
      for (int k = 0; k < 8; ++k) h = (h ^ ((b >> (8 * k)) & 0xff)) * 1099511628211ull;
    }
  return h;
}

/// new index k = old index perm[k]: a random shuffle, within tiles of `tile` particles when
/// tile > 0 (the same shuffle in every tile when `alike`).
std::vector<std::size_t> shuffled(std::size_t n, std::size_t tile, bool alike) {
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937_64 rng(7);
  if (tile == 0) {
    std::shuffle(perm.begin(), perm.end(), rng);
    return perm;
  }
  std::vector<std::size_t> local(tile);
  std::iota(local.begin(), local.end(), 0);
  std::shuffle(local.begin(), local.end(), rng);
  for (std::size_t b = 0; b + tile <= n; b += tile) {
    if (!alike) std::shuffle(local.begin(), local.end(), rng);
    for (std::size_t k = 0; k < tile; ++k) perm[b + k] = b + local[k];
  }
  return perm;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: dem_tools export BED OUT.data | run BED STEPS THREADS [as-is] | run-seed BED STEPS THREADS | "
                 "orders BED STEPS TRIALS [TILE]\n");
    return 2;
  }
  const std::string cmd = argv[1];
  DemSystem s = DemSystem::load(argv[2]);
  const char* side = std::getenv("DEM_TOOLS_SIDEWAYS");
  char* end = nullptr;
  const double ax = side ? std::strtod(side, &end) : 0.0;
  if (side && (end == side || *end != '\0' || !std::isfinite(ax))) {
    std::fprintf(stderr, "dem_tools: DEM_TOOLS_SIDEWAYS='%s' is not a number (m/s^2, e.g. 2e-4)\n", side);
    return 2;
  }
  s.set_acceleration([ax](double) { return Vec3(ax, 0, -1e-4); });
  if (cmd == "export") {
    const Particles& p = s.particles();
    double zmax = 0, mean_mass = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      zmax = std::max(zmax, p.z[i] + p.radius[i]);
      mean_mass += p.mass[i] / static_cast<double>(s.size());
    }
    std::ofstream f(argv[3]);
    f.precision(17);
    f << "tidesurf DEM bed (" << s.size() << " spheres)\n\n" << s.size() << " atoms\n1 atom types\n\n"
      << "0 " << s.params().Lx << " xlo xhi\n0 " << s.params().Ly << " ylo yhi\n0 "
      << zmax + 1.0 << " zlo zhi\n\nAtoms # sphere\n\n";
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double d = 2 * p.radius[i];
      const double rho = p.mass[i] / (constants::pi / 6 * d * d * d);
      // Positions wrapped strictly into the box (LAMMPS rejects atoms outside).
      const double x = std::fmod(std::fmod(p.x[i], s.params().Lx) + s.params().Lx, s.params().Lx);
      const double y = std::fmod(std::fmod(p.y[i], s.params().Ly) + s.params().Ly, s.params().Ly);
      f << i + 1 << " 1 " << d << " " << rho << " " << x << " " << y << " " << p.z[i] << "\n";
    }
    f << "\nVelocities\n\n";
    for (std::size_t i = 0; i < s.size(); ++i)
      f << i + 1 << " " << p.vx[i] << " " << p.vy[i] << " " << p.vz[i] << " " << p.wx[i] << " "
        << p.wy[i] << " " << p.wz[i] << "\n";
    const DemParams& q = s.params();
    // LAMMPS 'damping tsuji' turns the given e into alpha(e) sqrt(m_eff k_n) with Tsuji's
    // polynomial alpha; e' = 0.465933 gives alpha = 0.373885, the exact linear-spring value
    // -2 ln(0.55)/sqrt(pi^2 + ln^2 0.55) that tidesurf uses for eps_n = 0.55.
    const double beta = q.beta;
    const double cn_typ = s.constants().alpha_n * std::sqrt(s.k_n() * 0.5 * mean_mass);
    std::printf("N=%zu\nDT=%.17g\nKN=%.17g\nKT=%.17g\nXGAMMAT=%.6f\nMUS=%g\nKROLL=%.17g\n"
                "GAMMAROLL=%.17g\nMUROLL=%g\nZHI=%.6f\nCONTACTS=%zu\n",
                s.size(), s.dt(), s.k_n(), s.constants().k_t,
                s.constants().alpha_t * std::sqrt(s.constants().k_t) /
                    (s.constants().alpha_n * std::sqrt(s.k_n())),
                q.mu_s, s.k_n() * beta * beta, cn_typ * beta * beta, q.mu_r * beta, zmax + 1.0,
                s.contacts().touching_count());
    return 0;
  }
  if ((cmd == "run" || cmd == "run-seed") && argc >= 5) {
    const long steps = std::atol(argv[3]);
    const bool sorted = !(argc >= 6 && std::string(argv[5]) == "as-is");
    if (cmd == "run-seed") {  // the seed's law on this bed's grains (its sizes set the table)
      DemParams seed = seed_contact_params();
      seed.Lx = s.params().Lx;
      seed.Ly = s.params().Ly;
      const ContactConstants& c = s.constants();
      s.set_contact(derive_constants(seed, c.r_min, c.r_max, c.m_min, c.m_max));
      s.step(2000);  // the bed finds its overlaps under the softer law before it is timed
    }
    if (sorted) s.sort_spatially();
    s.set_threads(std::atoi(argv[4]));
    s.step(10);  // warm-up
    const auto t0 = std::chrono::steady_clock::now();
    s.step(steps);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("tidesurf threads=%s order=%s contact=%s steps=%ld wall=%.4f s rate=%.4g particle-steps/s "
                "contacts=%zu floor=%ld state=%016llx\n",
                argv[4], sorted ? "sorted" : "as-is", cmd == "run-seed" ? "seed_table" : "constant", steps, sec,
                static_cast<double>(s.size()) * steps / sec, s.contacts().touching_count(),
                static_cast<long>(std::count(s.contacts().floor_touch.begin(),
                                             s.contacts().floor_touch.end(), 1)),
                static_cast<unsigned long long>(state_hash(s)));
    return 0;
  }
  if (cmd == "orders" && argc >= 5) {
    const long steps = std::atol(argv[3]);
    const int trials = std::atoi(argv[4]);
    const std::size_t tile = argc >= 6 ? static_cast<std::size_t>(std::atol(argv[5])) : 0;
    std::vector<std::pair<std::string, DemSystem>> beds;
    beds.emplace_back("file order", s);
    DemSystem b = s;
    b.reorder(shuffled(s.size(), 0, false));
    beds.emplace_back("random shuffle", b);
    b = s;
    b.sort_spatially();
    beds.emplace_back("sorted in space", b);
    if (tile > 0) {
      b = s;
      b.reorder(shuffled(s.size(), tile, true));
      beds.emplace_back("same shuffle in every tile", b);
      b = s;
      b.reorder(shuffled(s.size(), tile, false));
      beds.emplace_back("own shuffle in each tile", b);
    }
    std::map<std::string, std::vector<double>> rates;
    for (int t = 0; t < trials; ++t)
      for (const auto& [name, bed] : beds) rates[name].push_back(rate_of(bed, steps));
    for (const auto& [name, bed] : beds) {
      std::vector<double>& r = rates[name];
      std::sort(r.begin(), r.end());
      std::printf("%-28s median %.3g  best %.3g particle-steps/s (%d trials of %ld steps)\n",
                  name.c_str(), r[r.size() / 2], r.back(), trials, steps);
    }
    return 0;
  }
  std::fprintf(stderr, "dem_tools: unknown command %s\n", cmd.c_str());
  return 2;
}
