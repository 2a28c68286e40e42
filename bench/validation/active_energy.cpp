// Energy bookkeeping of the active set through a near-failure tilt (issue 20): a cached bed
// is tilted to `slope` over `tilt` s as run_patch tilts it, with island sleeping on, and the
// engine's energy growth (E_mech - E_ref - W_ext, as its energy check sees it) is printed
// every `every` s with the sleepers and the wakes since the last line.
//   active_energy bed=<file> [slope=38.5] [tilt=14400] [every=100] [rest=1e-4] [wake=4e-4]
#include <cmath>
#include <cstdio>

#include "bench/active_set_variants.hpp"
#include "bench/bench_args.hpp"
#include "components/dem/engine/dem_system.hpp"
#include "framework/angles.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

int main(int argc, char** argv) {
  const char* tool = "active_energy";
  const auto a = bench::parse_args(tool, argc, argv,
                                   {{"bed", ""}, {"slope", "38.5"}, {"tilt", "14400"}, {"every", "100"},
                                    {"rest", "1e-4"}, {"wake", "4e-4"}, {"g", "2.5e-5"}, {"speed", "1e-7"}});
  DemSystem s = DemSystem::load(a.at("bed"));
  s.set_threads(1);
  const double slope = deg_to_rad(bench::number(tool, a, "slope")), T = bench::number(tool, a, "tilt");
  const double g = bench::number(tool, a, "g"), every = bench::number(tool, a, "every");
  s.reset_clock(0.0);
  s.set_acceleration([=](double t) {
    const double th = slope * std::min(1.0, t / T);
    return Vec3(g * std::sin(th), 0.0, -g * std::cos(th));
  });
  const ActiveSet act = bench::sleeping(bench::number(tool, a, "rest"), bench::number(tool, a, "wake"),
                                        bench::number(tool, a, "speed"));
  s.set_active_set(act);
  std::printf("t_s,asleep,kinetic_J,elastic_J,growth_J,scale_J,growth_rel\n");
  try {
    for (double t = every; t <= T + 1e-9; t += every) {
      s.advance_to(t);
      const double gr = s.energy_growth(), sc = s.energy_account().scale();
      std::printf("%.0f,%zu,%.4e,%.4e,%.4e,%.4e,%.4f\n", s.time(), s.active_set().asleep_count(), s.kinetic_energy(),
                  s.elastic_energy(), gr, sc, gr / sc);
      std::fflush(stdout);
    }
  } catch (const DemStabilityError& e) {
    std::printf("stopped: %s\n", e.what());
    return 1;
  }
  return 0;
}
