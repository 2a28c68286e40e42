// Failure angle of the protocol's tilted bed (issue 15, docs/dem.md "Failure angle at the
// seed's tilt rate"): build a bed with build_bed (the patch's own builder), then turn the
// acceleration from -z towards +x at a constant rate, as the protocol's tilt does, and record
// the fraction of grains displaced by more than `threshold` R since the tilt began.
//
//   failure_angle KEY=VALUE ...   (defaults in brackets)
//     contact=seed_table|<expected speed in m/s>  [seed_table]
//     box=<m> [4]  count=<grains> [1785]  seed=<n> [1]  g=<m/s^2> [1e-4]
//     floor=flat|rough [flat]   rough: the grains whose centre is below R_max are frozen
//     prep=poured|carved [poured]   pile=<grains of the rubble pile, carved only> [11000]
//     pileG=<the pile's G over Newton's, carved only> [1]   a faster collapse (docs/dem.md)
//     rate=<deg/h> [10] (the seed's 4 h to a 40 deg slope)   max=<deg> [50]
//     start=<deg> [0]  tilt to this slope at fast=<deg/h> [60] first, then at rate: skips
//       the quiet start of the tilt (nothing moves below ~25 deg), measured in docs/dem.md
//     threshold=<R> [0.5]   out=<csv to append the result row to> []
//     sleep=off|coarse|fine [off]   the active set of patch_validation's "active" (sleep below
//       1e-7 m/s and 5e-4 |g|, wake at 2e-3 |g|) or "active_fine" (1e-4, 4e-4) variants
//     cache=<folder for built beds> [out/failure_angle_beds]
//     trace=<csv> []  trace_every=<s> [10]   the energy account every trace_every s of the tilt
//       (what the engine's energy check compares, and the active set's tally); the trajectory
//       is the same as without it (the step grid does not depend on where advance_to stops)
//
// Prints a line per 0.5 deg (tilt, moved fraction, kinetic energy / (M g R_min)) and at the
// end the tilt at which the moved fraction first exceeded 2 %, 10 % and 50 %. Time per run
// on one core: ~5 min for the default (seed contact, 4 x 4 m), 5x that at contact=0.006.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "bench/active_set_variants.hpp"
#include "bench/bench_args.hpp"
#include "components/dem/patch/bed_builder.hpp"
#include "components/dem/engine/dem_system.hpp"
#include "framework/angles.hpp"
#include "framework/digest.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {

const char* const kTool = "failure_angle";

// KEY=VALUE arguments and their defaults.
const bench::Args kDefaults = {
    {"contact", "seed_table"}, {"box", "4"}, {"count", "1785"}, {"seed", "1"}, {"g", "1e-4"}, {"floor", "flat"},
    {"rate", "10"}, {"max", "50"}, {"threshold", "0.5"}, {"out", ""}, {"cache", "out/failure_angle_beds"},
    {"prep", "poured"}, {"pile", "11000"}, {"pileG", "1"}, {"start", "0"}, {"fast", "60"}, {"sleep", "off"},
    {"trace", ""}, {"trace_every", "10"}};

double number(const bench::Args& a, const std::string& key) { return bench::number(kTool, a, key); }

}  // namespace

int run(int argc, char** argv) {
  const auto a = bench::parse_args(kTool, argc, argv, kDefaults);
  DemParams p;
  p.Lx = p.Ly = number(a, "box");
  if (a.at("contact") == "seed_table") {
    p.contact_law = ContactLaw::seed_table;
  } else {
    p.expected_speed = number(a, "contact");
  }
  BedSpec spec;
  spec.count = static_cast<std::size_t>(number(a, "count"));
  const auto seed = static_cast<std::uint64_t>(number(a, "seed"));
  const double g = number(a, "g"), rate = deg_to_rad(number(a, "rate")) / 3600.0;
  const double max_rad = deg_to_rad(number(a, "max"));
  const double start_rad = deg_to_rad(number(a, "start"));
  const double fast = deg_to_rad(number(a, "fast")) / 3600.0;
  if (!(rate > 0) || !(fast > 0) || start_rad < 0 || start_rad >= max_rad) {
    std::fprintf(stderr, "failure_angle: need rate > 0, fast > 0 and 0 <= start < max\n");
    return 2;
  }
  // Tilt angle at time t and its inverse: fast up to start_rad, then the seed's rate.
  const double t_start = start_rad / fast;
  const auto tilt_at = [=](double t) {
    return std::min(t <= t_start ? fast * t : start_rad + rate * (t - t_start), max_rad);
  };
  const auto time_of = [=](double th) {
    return th <= start_rad ? th / fast : t_start + (th - start_rad) / rate;
  };
  const double threshold = number(a, "threshold");
  const bool rough = a.at("floor") == "rough";
  if (!rough && a.at("floor") != "flat") {
    std::fprintf(stderr, "failure_angle: floor=%s: use flat or rough\n", a.at("floor").c_str());
    return 2;
  }
  if (a.at("sleep") != "off" && a.at("sleep") != "coarse" && a.at("sleep") != "fine") {
    std::fprintf(stderr, "failure_angle: sleep=%s: use off, coarse or fine\n", a.at("sleep").c_str());
    return 2;
  }
  // The trace file is checked and opened before the bed is built (minutes), not after.
  std::FILE* trace = nullptr;
  const double trace_every = number(a, "trace_every");
  if (!a.at("trace").empty()) {
    if (!(trace_every > 0)) {
      std::fprintf(stderr, "failure_angle: trace_every=%g: need > 0 s\n", trace_every);
      return 2;
    }
    trace = std::fopen(a.at("trace").c_str(), "w");
    if (!trace) {
      std::fprintf(stderr, "failure_angle: trace=%s: cannot write\n", a.at("trace").c_str());
      return 2;
    }
    std::fprintf(trace, "t_s,deg,asleep,sleeps,touch_wakes,drive_wakes,slept_KE_J,"
                        "wake_kick_J,kinetic_J,elastic_J,work_J,work_total_J,growth_J,scale_J,growth_rel\n");
  }
  spec.stage_gravity.back() = g;
  try {
    spec.preparation = parse_bed_preparation(a.at("prep"));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "failure_angle: prep: %s\n", e.what());
    return 2;
  }
  spec.pile.count = static_cast<std::size_t>(number(a, "pile"));
  const double pile_g_scale = number(a, "pileG");
  if (!(pile_g_scale >= 1 && pile_g_scale <= 1e4)) {
    std::fprintf(stderr, "failure_angle: pileG=%g: need a scale of Newton's G in [1, 1e4]\n", pile_g_scale);
    return 2;
  }
  spec.pile.G *= pile_g_scale;

  // Beds are cached by what shapes them (build_bed is deterministic from these).
  Digest d;
  for (double v : {p.Lx, p.expected_speed, g}) d.add_value(v);
  d.add(a.at("contact"));
  d.add("contact law " + std::to_string(kContactLawRevision));
  d.add_value(static_cast<std::uint64_t>(spec.count));
  d.add_value(seed);
  if (spec.preparation == BedPreparation::carved) {  // poured beds keep their cache names
    d.add(a.at("prep"));
    d.add_value(static_cast<std::uint64_t>(spec.pile.count));
    d.add_value(pile_g_scale);
    d.add_value(spec.pile.settle_max_time);
  }
  const std::string cache = a.at("cache");
  std::filesystem::create_directories(cache);
  const std::string bed_path = cache + "/bed_" + d.hex() + ".bin";
  const auto t0 = std::chrono::steady_clock::now();
  DemSystem s = [&]() {
    if (std::filesystem::exists(bed_path)) return DemSystem::load(bed_path);
    BedReport rep;
    BedCheckpoint cp;  // a killed build resumes; a carved bed keeps its rubble pile (.build.pile)
    cp.path = bed_path + ".build";
    // A carved bed's pile collapse is long: its progress goes to the log.
    const BedProgressFn progress = [](const std::string& m) { std::printf("# %s\n", m.c_str()); std::fflush(stdout); };
    DemSystem b = build_bed(p, spec, seed, &rep, spec.preparation == BedPreparation::carved ? progress : BedProgressFn{}, cp);
    std::printf("%s", rep.stages.c_str());
    std::printf("# bed built: %zu grains, porosity %.3f, bulk %.0f kg/m^3, depth %.3f m, "
                "coordination %.2f, %s\n",
                b.size(), rep.porosity, rep.bulk_density, rep.depth, rep.coordination,
                rep.at_rest() ? "at rest" : "NOT at rest");
    b.save(bed_path);
    return b;
  }();
  std::printf("# bed file %s (its depth profile: bed_profile)\n", bed_path.c_str());
  const BedReport bed = measure_bed(s);
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t frozen = 0;
  if (rough) frozen = s.freeze_below(s.constants().r_max);
  std::printf("# %s, box %.2f m, %zu grains (%zu frozen as the floor), seed %llu, g %.3g, "
              "k_n %.4g N/m, dt %.4g s, depth %.3f m, porosity %.3f\n",
              a.at("contact").c_str(), p.Lx, s.size(), frozen,
              static_cast<unsigned long long>(seed), g, s.k_n(), s.dt(), bed.depth, bed.porosity);

  s.set_threads(1);
  s.reset_clock(0.0);
  s.mark_reference();
  if (a.at("sleep") != "off") {
    const ActiveSet act = a.at("sleep") == "coarse" ? bench::sleeping_coarse() : bench::sleeping_fine();
    s.set_active_set(act);
  }
  s.set_acceleration([=](double t) {
    const double th = tilt_at(t);
    return Vec3(g * std::sin(th), 0.0, -g * std::cos(th));
  });
  double M = 0;
  std::size_t mobile = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    M += s.mass(i);
    mobile += s.particles().frozen[i] ? 0 : 1;
  }
  const double levels[3] = {0.02, 0.10, 0.50};
  double crossed[3] = {NAN, NAN, NAN};
  const double step_rad = deg_to_rad(0.5);
  std::printf("# deg moved_frac KE_over_MgRmin\n");
  std::string stopped;
  // Steps to `t`, writing a trace row every trace_every s on the way.
  auto advance = [&](double t) {
    if (!trace) return s.advance_to(t);
    for (double next = (std::floor(s.time() / trace_every + 1e-9) + 1) * trace_every; ; next += trace_every) {
      s.advance_to(std::min(next, t));
      const auto& y = s.active_set().tally;
      const double gr = s.energy_growth(), sc = s.energy_account().scale();
      std::fprintf(trace, "%.2f,%.4f,%zu,%lld,%lld,%lld,%.4e,%.4e,%.6e,%.6e,%.6e,%.6e,%.4e,%.6e,%.5f\n", s.time(),
                   rad_to_deg(tilt_at(s.time())), s.active_set().asleep_count(), static_cast<long long>(y.sleeps),
                   static_cast<long long>(y.touch_wakes), static_cast<long long>(y.drive_wakes),
                   y.slept_kinetic_energy, y.wake_kick_energy,
                   s.kinetic_energy(), s.elastic_energy(), s.energy_account().work, s.energy_account().work_total, gr, sc, gr / sc);
      std::fflush(trace);
      if (next >= t) break;
    }
  };
  try {
    for (double th = step_rad; th <= max_rad + 1e-12; th += step_rad) {
      advance(time_of(th));
      std::size_t moved = 0;
      for (std::size_t i = 0; i < s.size(); ++i)
        if (!s.particles().frozen[i] && s.displacement(i).norm() > threshold * s.radius(i)) ++moved;
      const double f = static_cast<double>(moved) / static_cast<double>(mobile);
      const double deg = rad_to_deg(th);
      for (int k = 0; k < 3; ++k)
        if (std::isnan(crossed[k]) && f > levels[k]) crossed[k] = deg;
      std::printf("%.2f %.4f %.3e\n", deg, f, s.kinetic_energy() / (M * g * s.constants().r_min));
      std::fflush(stdout);
      if (!std::isnan(crossed[2])) break;  // the bed has failed: the rest is the slide
    }
  } catch (const DemStabilityError& e) {
    stopped = e.what();
    std::printf("# stopped: %s\n", e.what());
  }
  if (trace) std::fclose(trace);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("# failure angle (moved > %.2g R): 2 %% at %.2f deg, 10 %% at %.2f deg, 50 %% at %.2f deg; "
              "%.0f s wall (bed %.0f s)\n",
              threshold, crossed[0], crossed[1], crossed[2], wall, build_s);
  if (!a.at("out").empty()) {
    const bool carved = spec.preparation == BedPreparation::carved;
    char row[512];
    std::snprintf(row, sizeof row, "%s,%.3g,%zu,%s,%llu,%.3g,%.3g,%.4f,%.4f,%.3f,%.5g,%.5g,%.2f,%.2f,%.2f,%.0f,%d,%s,%.3g,%s,%d,%s,%s\n",
                  a.at("contact").c_str(), p.Lx, s.size(), a.at("floor").c_str(),
                  static_cast<unsigned long long>(seed), g, number(a, "rate"), bed.depth,
                  bed.porosity, bed.coordination, s.k_n(), s.dt(), crossed[0], crossed[1],
                  crossed[2], wall, stopped.empty() ? 0 : 1, a.at("prep").c_str(), number(a, "start"),
                  a.at("sleep").c_str(), kContactLawRevision,
                  carved ? a.at("pile").c_str() : "", carved ? a.at("pileG").c_str() : "");
    bench::append_csv_row(a.at("out"),
                          "contact,box_m,grains,floor,seed,g,rate_deg_per_h,depth_m,porosity,coordination,"
                          "k_n,dt_s,deg_2pct,deg_10pct,deg_50pct,wall_s,stopped,prep,start_deg,sleep,law,pile_grains,pile_g_scale\n",
                          row);
  }
  return 0;
}

// A bed the builder or the engine refuses (a pile too small to carve, a box too narrow) is a
// message and exit code 2, not an abort.
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", kTool, e.what());
    return 2;
  }
}
