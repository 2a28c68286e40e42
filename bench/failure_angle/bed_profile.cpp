// Depth profile of built beds (issue 15 item 2, docs/dem.md "Carved beds"): for each bed file,
// the solid fraction and the mean coordination number in horizontal slabs from the floor up,
// and the bed's porosity, bulk density and coordination as measure_bed gives them. Compares a
// poured bed with a carved one on the same grains.
//
//   bed_profile [slab=<m>] BED_FILE...     slab thickness [0.1]
//
// Solid fraction: the exact volume of every sphere inside the slab over the slab's volume.
// Coordination: pairs closer than the sum of their radii (periodic in x and y), counted for the
// slab holding each grain's centre; floor contacts are not counted.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "components/dem/engine/dem_system.hpp"
#include "components/dem/patch/bed_builder.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {

void profile(const std::string& path, double slab) {
  const DemSystem s = DemSystem::load(path);
  const Particles& p = s.particles();
  const double Lx = s.params().Lx, Ly = s.params().Ly;
  double top = 0;
  for (std::size_t k = 0; k < p.size(); ++k) top = std::max(top, p.z[k] + p.radius[k]);
  const std::size_t nslab = static_cast<std::size_t>(std::ceil(top / slab));
  std::vector<double> solid(nslab, 0.0), contacts(nslab, 0.0), grains(nslab, 0.0);
  for (std::size_t k = 0; k < p.size(); ++k)
    for (std::size_t j = 0; j < nslab; ++j) solid[j] += slab_volume(p.z[k], p.radius[k], j * slab, (j + 1) * slab);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t si = std::min(nslab - 1, static_cast<std::size_t>(std::max(0.0, p.z[i]) / slab));
    grains[si] += 1;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (j == i) continue;
      double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
      dx -= Lx * std::round(dx / Lx);
      dy -= Ly * std::round(dy / Ly);
      const double dz = p.z[j] - p.z[i], reach = p.radius[i] + p.radius[j];
      if (dx * dx + dy * dy + dz * dz < reach * reach) contacts[si] += 1;
    }
  }
  const BedReport r = measure_bed(s);
  std::printf("# %s: %zu grains, %.2f x %.2f m, porosity %.3f, bulk %.0f kg/m^3 (grains %.0f), depth %.3f m, "
              "coordination %.2f, floor contacts %zu\n",
              path.c_str(), p.size(), Lx, Ly, r.porosity, r.bulk_density, r.grain_density, r.depth, r.coordination,
              r.floor_contacts);
  std::printf("# z_low_m z_high_m solid_fraction grains coordination\n");
  for (std::size_t j = 0; j < nslab; ++j)
    std::printf("%.2f %.2f %.3f %.0f %.2f\n", j * slab, (j + 1) * slab, solid[j] / (Lx * Ly * slab), grains[j],
                grains[j] > 0 ? contacts[j] / grains[j] : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  double slab = 0.1;
  int first = 1;
  if (argc > 1 && std::string(argv[1]).rfind("slab=", 0) == 0) {
    slab = std::atof(argv[1] + 5);
    first = 2;
  }
  if (!(slab > 0) || first >= argc) {
    std::fprintf(stderr, "usage: bed_profile [slab=<m, > 0>] BED_FILE...\n");
    return 2;
  }
  try {
    for (int a = first; a < argc; ++a) profile(argv[a], slab);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bed_profile: %s\n", e.what());
    return 2;
  }
  return 0;
}
