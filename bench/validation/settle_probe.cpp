// Is a bed the builder reports "NOT at rest" still settling, or is one grain still moving?
// (docs/dem.md, the seed-5 validation beds.) Builds the bed as patch_validation does (poured,
// seed_table contact), prints where its kinetic energy sits at the builder's end, then runs on
// at the last stage's g and prints KE over the rest level every 25 s.
//   settle_probe [SEED=5] [BOX_M=4] [MORE_S=2700]     (4 m: 1785 grains; otherwise 7141)
// CMake target settle_probe (bench/CMakeLists.txt).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <numeric>

#include "components/dem/patch/bed_builder.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {
/// Total KE over the rest level, the share of the most energetic grains, and the top three.
void where_the_energy_is(const DemSystem& s, double rest) {
  std::vector<double> ke(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double I = 0.4 * s.mass(i) * s.radius(i) * s.radius(i);
    ke[i] = 0.5 * s.mass(i) * s.velocity(i).squaredNorm() + 0.5 * I * s.spin(i).squaredNorm();
  }
  std::vector<std::size_t> order(s.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ke[a] > ke[b]; });
  const double total = std::accumulate(ke.begin(), ke.end(), 0.0);
  double top = 0;
  std::printf("  KE %.3g x rest; share of the top grains:", total / rest);
  for (int k = 0; k < 10; ++k) {
    top += ke[order[k]];
    if (k == 0 || k == 2 || k == 9) std::printf(" top %d %.1f %%", k + 1, 100 * top / total);
  }
  std::printf("\n  top 3:");
  for (int k = 0; k < 3; ++k) {
    const std::size_t i = order[k];
    std::printf(" [z %.3f m, R %.3f m, v %.2e m/s, w %.2e rad/s]", s.position(i).z(), s.radius(i),
                s.velocity(i).norm(), s.spin(i).norm());
  }
  std::printf("\n");
}
}  // namespace

int main(int argc, char** argv) {
  const int seed = argc > 1 ? std::atoi(argv[1]) : 5;
  const double box = argc > 2 ? std::atof(argv[2]) : 4, more = argc > 3 ? std::atof(argv[3]) : 2700;
  DemParams p;
  p.Lx = p.Ly = box;
  p.contact_law = ContactLaw::seed_table;
  BedSpec b;
  b.count = box == 4 ? 1785 : 7141;
  BedReport r;
  DemSystem s = build_bed(p, b, static_cast<std::uint64_t>(seed), &r);
  std::printf("%s", r.stages.c_str());
  double mass = 0;
  for (std::size_t i = 0; i < s.size(); ++i) mass += s.mass(i);
  const double g = b.stage_gravity.back();
  const double rest = b.rest_ke * mass * g * s.constants().r_min;  // the builder's rest level
  s.set_acceleration([g](double) { return Vec3(0, 0, -g); });
  where_the_energy_is(s, rest);
  for (double t = 25; t <= more; t += 25) {
    s.advance_to(s.time() + 25);
    std::printf("t + %.0f s: KE %.3g x rest\n", t, s.kinetic_energy() / rest);
    if (static_cast<long>(t) % 300 == 0) where_the_energy_is(s, rest);
    std::fflush(stdout);
  }
}
