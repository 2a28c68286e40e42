// Error and saving of one DEM shortcut on one reduced patch under a synthetic encounter that
// drives the slope through the bed's failure range (the real x-orientation drives of Apophis
// reach at most 40.3 deg, where the reduced beds barely move: a comparison of zeros says
// nothing). Prints one CSV row:
//   case,variant,seed,initial_slope_deg,slope_rise_deg,moved,max_displacement_m,steps,skipped_s,frozen,wall_s
// Env SEED (default 1): the bed realisation, to set the shortcut's error against the spread
// between equally valid beds.
//
//   shortcut_error VARIANT SLOPE_DEG [RISE_DEG=1.5] [CACHE_DIR=out/bed_cache] [WORK=out/shortcuts/work]
// VARIANT: full | skip | skip_all | skip_fine | skip_coarse | freeze | tilt_reuse | slab | direct  (or bed: build the cached bed only)
//   skip         quiescent_skip 1e-3 (rest_acceleration 1e-4) in the encounter; the tilt and
//                settle in full (so it reuses the full variant's cached tilted bed)
//   skip_all     the same in every stage (quiescent_all_stages)
//   skip_fine    quiescent_skip 1e-4, rest_acceleration 2e-5, in the encounter
//   skip_coarse  quiescent_skip 3e-3, rest_acceleration 1e-3, in the encounter
//   slab, direct the optional patch self-gravity (its effect and cost, not a shortcut)
//   freeze       grains deeper than 0.2 m below the surface frozen (the bed is ~0.44 m deep)
//   tilt_reuse   the bed tilted and settled for SLOPE - 0.9 deg (a donor facet of the same
//                2 deg bin) is reused; the encounter then starts at SLOPE
// The patch: the reduced bed of scenarios/apophis_patch.yaml (300 spheres, 2 m box, expected
// speed 0.002 m/s), the full protocol lengths (4 h tilt, 2 h settle, 6 h encounter), |g| =
// 2.5e-5 m/s^2 constant, the slope rising by RISE_DEG as a Gaussian of 30 min sigma centred in
// the window, downslope direction fixed (+x).
// Build by hand like the other DEM tools (bench/shortcuts/run.sh does it):
//   g++ -O3 -DNDEBUG -std=c++17 -fopenmp -I. -I/usr/include/eigen3 bench/shortcuts/shortcut_error.cpp
//     components/dem/{dem_params,dem_system,dem_shortcuts,dem_io,neighbor_list,bed_builder,patch_protocol,self_gravity}.cpp
//     framework/digest.cpp -lz -o shortcut_error
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "components/dem/patch_protocol.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kG = 2.5e-5;          // m/s^2, about Apophis' surface value
constexpr double kWindow = 6 * 3600.0; // s
constexpr double kSigma = 1800.0;      // s

std::function<Vec3(double)> drive(double slope_deg, double rise_deg) {
  return [=](double t) {
    const double u = (t - 0.5 * kWindow) / kSigma;
    const double s = (slope_deg + rise_deg * std::exp(-0.5 * u * u)) * kDeg;
    return Vec3(kG * std::sin(s), 0.0, -kG * std::cos(s));
  };
}

PatchProtocol reduced_protocol(const std::string& cache) {
  PatchProtocol P;  // as patch_protocol_from() makes it for scenarios/apophis_patch.yaml
  P.params.Lx = P.params.Ly = 2.0;
  P.params.expected_speed = 0.002;
  P.bed.count = 300;
  P.seed = std::getenv("SEED") ? std::strtoull(std::getenv("SEED"), nullptr, 10) : 1;  // bed realisation
  P.record_interval = 60.0;
  P.checkpoint_minutes = 0.0;
  P.cache_dir = cache;
  P.threads = 1;
  return P;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: shortcut_error VARIANT SLOPE_DEG [RISE_DEG] [CACHE_DIR] [WORK_DIR]\n");
    return 2;
  }
  const std::string variant = argv[1];
  const double slope = std::atof(argv[2]);
  const double rise = argc > 3 ? std::atof(argv[3]) : 1.5;
  const std::string cache = argc > 4 ? argv[4] : "out/bed_cache";
  const std::string seed = std::getenv("SEED") ? std::getenv("SEED") : "1";
  const std::string work = (argc > 5 ? std::string(argv[5]) : std::string("out/shortcuts/work")) + "/" + variant +
                           "_" + argv[2] + "_" + (argc > 3 ? argv[3] : "1.5") + "_seed" + seed;
  PatchProtocol P = reduced_protocol(cache);
  if (variant == "bed") {  // only build (or find) the cached bed
    std::printf("%s\n", ensure_bed(P, work).c_str());
    return 0;
  }
  if (variant == "skip" || variant == "skip_all") {
    P.quiescent.wake_change = 1e-3;
    P.quiescent.rest_acceleration = 1e-4;
    P.quiescent_all_stages = variant == "skip_all";
  } else if (variant == "skip_fine") {
    P.quiescent.wake_change = 1e-4;
    P.quiescent.rest_acceleration = 2e-5;
  } else if (variant == "skip_coarse") {
    P.quiescent.wake_change = 3e-3;
    P.quiescent.rest_acceleration = 1e-3;
  } else if (variant == "slab" || variant == "direct") {  // not shortcuts: the optional self-gravity's effect
    P.self_gravity.mode = parse_self_gravity_mode(variant);
  } else if (variant == "freeze") {
    P.freeze_depth = 0.2;
  } else if (variant == "tilt_reuse") {
    P.tilt_reuse_deg = 2.0;
    const double donor = slope - 0.9;
    if (std::round(donor / 2) != std::round(slope / 2)) {
      std::fprintf(stderr, "tilt_reuse: %g and its donor %g fall in different 2 deg bins; pick another slope\n",
                   slope, donor);
      return 2;
    }
    run_patch(P, drive(donor, rise), 0.0, kWindow, work + "_donor");  // leaves the tilted bed in the cache
  } else if (variant != "full") {
    std::fprintf(stderr, "unknown variant '%s' (full, skip, skip_all, skip_fine, skip_coarse, freeze, tilt_reuse, slab, direct, bed)\n", variant.c_str());
    return 2;
  }
  const auto t0 = std::chrono::steady_clock::now();
  PatchRun run = run_patch(P, drive(slope, rise), 0.0, kWindow, work);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const MovedRow& end = run.rows.back();
  write_moved_csv(work + "/moved.csv", run.rows);  // the history, to see when grains moved
  std::printf("%s_%g_%g_seed%s,%s,%s,%g,%g,%ld,%.4g,%lld,%.0f,%zu,%.1f\n", variant.c_str(), slope, rise, seed.c_str(),
              variant.c_str(), seed.c_str(), slope, rise, end.moved, end.max_displacement, static_cast<long long>(run.steps), run.skipped_time, run.frozen,
              wall);
  return 0;
}
