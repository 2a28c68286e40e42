// Error and saving of one DEM shortcut on one reduced patch under a synthetic encounter that
// drives the slope through the bed's failure range (the real x-orientation drives of Apophis
// reach at most 40.3 deg, where the reduced beds barely move: a comparison of zeros says
// nothing). Prints one CSV row:
//   case,variant,seed,initial_slope_deg,slope_rise_deg,moved,max_displacement_m,steps,skipped_s,frozen,wall_s,
//   expected_speed_m_s,tilt_h,settle_h,dt_s,k_n,prep_wall_s,bed_steps,encounter_steps
// (the columns after wall_s were added for the stiffness study, bench/shortcuts/stiffness.sh; they
// come last so CSV files with the older 11-column header still read: csv.DictReader files the
// extra values under the None key). steps is the system's step counter as before: the bed
// build (bed_steps) plus the tilt, settle and encounter; encounter_steps = steps - bed_steps -
// (tilt + settle) / dt (exact to a step per minute of preparation: the stages advance in 60 s
// chunks). wall_s is the whole run_patch call,
// prep_wall_s its part before the encounter (near 0 when the tilted bed came from the cache).
// Env:
//   SEED (default 1): the bed realisation, to set the shortcut's error against the spread
//     between equally valid beds.
//   EXPECTED_SPEED (m/s, default 0.002 as in scenarios/apophis_patch.yaml): the contact
//     stiffness by the overlap rule, k_n ~ v^2, dt ~ 1/v. The bed is always the one built at
//     0.002 m/s (the same grains at the same places for every stiffness); for another speed it
//     is switched to the stiffer contact with DemSystem::set_stiffness (as build_bed itself
//     switches between its stages) and settled again under the bed's last-stage gravity
//     (ensure_switched_bed below says why), before the tilt. The bed cache key contains the speed, so
//     a switched bed is saved under the stiff key, in CACHE_DIR/switched_from_v0.002_rest300/ (its
//     tilted beds too): a bed built at the stiff contact (other grain positions) never shares
//     a file with it.
//   TILT_HOURS, SETTLE_HOURS (defaults 4 and 2): the preparation stages.
//   ENCOUNTER_HOURS (default 6): stop the encounter this many hours in. The drive is the same
//     function of time (its peak stays at 3 h), so a stopped run is the first part of the
//     whole one, step for step; it costs less where the whole encounter would be integrated
//     (no skip), e.g. to check a skipped run against the full computation up to and past the
//     peak. The name gains _stop<h>.
// With any of the first three off its default, the case name gains _v<speed>_tilt<h>_settle<h>
// (and so does the work directory); default runs keep the names run.sh skips finished rows by.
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
// speed 0.002 m/s), the full protocol lengths (4 h tilt, 2 h settle, 6 h encounter) unless the
// env says otherwise, |g| = 2.5e-5 m/s^2 constant, the slope rising by RISE_DEG as a Gaussian of
// 30 min sigma centred in the window, downslope direction fixed (+x).
// CMake target shortcut_error (bench/CMakeLists.txt; bench/shortcuts/run.sh builds it).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "components/dem/patch/patch_protocol.hpp"
#include "framework/angles.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {
constexpr double kDeg = deg_to_rad(1.0);  // radians per degree
constexpr double kG = 2.5e-5;          // m/s^2, about Apophis' surface value
constexpr double kWindow = 6 * 3600.0; // s
constexpr double kSigma = 1800.0;      // s
constexpr double kBedSpeed = 0.002;    // m/s, the contact every bed is built at (the reduced scenarios')

std::function<Vec3(double)> drive(double slope_deg, double rise_deg) {
  return [=](double t) {
    const double u = (t - 0.5 * kWindow) / kSigma;
    const double s = (slope_deg + rise_deg * std::exp(-0.5 * u * u)) * kDeg;
    return Vec3(kG * std::sin(s), 0.0, -kG * std::cos(s));
  };
}

double env_or(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atof(v) : fallback;
}

PatchProtocol reduced_protocol(const std::string& cache) {
  PatchProtocol P;  // as patch_protocol_from() makes it for scenarios/apophis_patch.yaml
  P.params.Lx = P.params.Ly = 2.0;
  P.params.contact_law = ContactLaw::constant_stiffness;
  P.params.expected_speed = kBedSpeed;
  P.bed.count = 300;
  P.seed = std::getenv("SEED") ? std::strtoull(std::getenv("SEED"), nullptr, 10) : 1;  // bed realisation
  P.record_interval = 60.0;
  P.checkpoint_minutes = 0.0;
  P.cache_dir = cache;
  P.threads = 1;
  P.active_set = ActiveSet{};  // the shortcuts here are measured against the full computation
  return P;
}

// Makes sure P's cache holds, under P's own bed key, the 0.002 m/s bed of the same seed switched
// to P's stiffness. run_patch finds beds only by key, and the key contains expected_speed: this
// is how a stiffer run starts from the very grains and positions of the soft one instead of a
// bed built at the stiff contact (another packing: build_bed's later stages run at the final
// stiffness). `soft` is the protocol with the bed's speed and the parent cache.
// The soft bed's overlaps are ~100 times what the stiff springs take at rest, so the switch
// alone pops the bed (measured on seed 1 at 0.02 m/s: KE 5e-5 J and 4 mm of travel within
// 9 s); the switched bed therefore settles again under build_bed's last-stage gravity and
// rest test (KE < rest_ke M g R_min, 2 to 60 s), as if that stage had run at the stiff contact.
void ensure_switched_bed(const PatchProtocol& soft, const PatchProtocol& P, const std::string& work) {
  const std::string path = P.cache_dir + "/bed_" + bed_key(P) + ".bed";
  if (std::filesystem::exists(path)) return;
  std::filesystem::create_directories(P.cache_dir);
  DemSystem s = DemSystem::load(ensure_bed(soft, work));
  const ContactConstants c0 = s.constants();  // a copy: set_stiffness replaces them
  // The same derivation build_bed applies for its final stage, on the same extreme grains.
  const ContactConstants c = derive_constants(P.params, c0.r_min, c0.r_max, c0.m_min, c0.m_max);
  const double ke0 = s.kinetic_energy();
  s.set_stiffness(c.k_n, c.dt);
  s.set_threads(1);
  const double g = P.bed.stage_gravity.back();
  double mass = 0;
  for (std::size_t k = 0; k < s.size(); ++k) mass += s.mass(k);
  const double ke_rest = P.bed.rest_ke * mass * g * c0.r_min;
  s.set_acceleration([g](double) { return Vec3(0, 0, -g); });
  s.reset_clock(0.0);
  s.mark_reference();
  while (true) {
    s.advance_to(s.time() + 0.25);
    // As long as build_bed's last stage may run (300 s): with the former 60 s limit all four
    // 0.02 m/s switched beds of docs/dem.md were still at 50-163x the rest level, and one of
    // them slid in an encounter that the same bed, resettled to rest, survived.
    if ((s.time() >= P.bed.stage_min_time && s.kinetic_energy() < ke_rest) ||
        s.time() >= P.bed.last_stage_max_time)
      break;
  }
  double shift = 0;
  for (std::size_t k = 0; k < s.size(); ++k) shift = std::max(shift, s.displacement(k).norm());
  std::fprintf(stderr, "switched bed %s: k_n %.4g -> %.4g N/m, dt %.4g -> %.4g s, resettled %.2f s at %g m/s^2; "
               "largest shift %.3g m; KE %.3g -> %.3g J (rest < %.3g J)\n",
               path.c_str(), c0.k_n, c.k_n, c0.dt, c.dt, s.time(), g, shift, ke0, s.kinetic_energy(), ke_rest);
  s.reset_clock(0.0);
  s.mark_reference();
  s.save(path);
}

// Shortest decimal spelling of a number for names ("0.02", "1", "0.5").
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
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
  const double speed = env_or("EXPECTED_SPEED", kBedSpeed);
  const double tilt_h = env_or("TILT_HOURS", 4.0), settle_h = env_or("SETTLE_HOURS", 2.0);
  const double stop_h = env_or("ENCOUNTER_HOURS", kWindow / 3600.0);
  if (!(speed > 0) || !(tilt_h >= 0) || !(settle_h >= 0) || !(stop_h > 0 && stop_h <= kWindow / 3600.0)) {
    std::fprintf(stderr, "EXPECTED_SPEED must be > 0, TILT_HOURS and SETTLE_HOURS >= 0, ENCOUNTER_HOURS in (0, 6]\n");
    return 2;
  }
  const double t_end = stop_h * 3600.0;
  // Default runs keep their old names (run.sh skips finished rows by them).
  const bool defaults = speed == kBedSpeed && tilt_h == 4.0 && settle_h == 2.0;
  const std::string suffix = (defaults ? "" : "_v" + num(speed) + "_tilt" + num(tilt_h) + "_settle" + num(settle_h)) +
                             (t_end < kWindow ? "_stop" + num(stop_h) : "");
  const std::string case_name = variant + "_" + num(slope) + "_" + num(rise) + "_seed" + seed + suffix;
  const std::string work = (argc > 5 ? std::string(argv[5]) : std::string("out/shortcuts/work")) + "/" + variant +
                           "_" + argv[2] + "_" + (argc > 3 ? argv[3] : "1.5") + "_seed" + seed + suffix;
  const PatchProtocol soft = reduced_protocol(cache);
  PatchProtocol P = soft;
  P.tilt_time = tilt_h * 3600.0;
  P.settle_time = settle_h * 3600.0;
  if (speed != kBedSpeed) {
    P.params.expected_speed = speed;
    // "_rest300": resettled for up to 300 s (the beds of the 60 s limit are in the old folder).
    P.cache_dir = cache + "/switched_from_v" + num(kBedSpeed) + "_rest300";
  }
  if (variant == "bed") {  // only build (or find) the cached bed (and its switched copy)
    if (speed != kBedSpeed) ensure_switched_bed(soft, P, work);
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
  } else if (variant != "full") {
    std::fprintf(stderr, "unknown variant '%s' (full, skip, skip_all, skip_fine, skip_coarse, freeze, tilt_reuse, slab, direct, bed)\n", variant.c_str());
    return 2;
  }
  if (speed != kBedSpeed) ensure_switched_bed(soft, P, work);
  // Steps of the bed build (in the bed file's step counter), not part of this run's cost.
  const std::int64_t bed_steps = DemSystem::load(ensure_bed(P, work)).steps_taken();
  if (variant == "tilt_reuse") {
    const double donor = slope - 0.9;
    if (std::round(donor / 2) != std::round(slope / 2)) {
      std::fprintf(stderr, "tilt_reuse: %g and its donor %g fall in different 2 deg bins; pick another slope\n",
                   slope, donor);
      return 2;
    }
    run_patch(P, drive(donor, rise), 0.0, kWindow, work + "_donor");  // leaves the tilted bed in the cache
  }
  const auto t0 = std::chrono::steady_clock::now();
  double prep_wall = -1;
  PatchCallbacks cb;
  // Progress on stderr (the run's log), one line per simulated hour, and the wall time at the
  // first encounter report (60 s into it): the cost of the preparation.
  cb.progress = [&, last = -1](double fraction, const std::string& stage) mutable {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stage == "encounter" && prep_wall < 0) prep_wall = wall;
    const int hour = static_cast<int>(fraction * (P.tilt_time + P.settle_time + t_end) / 3600.0 + 1e-9);
    if (hour != last) {
      std::fprintf(stderr, "%s: %s, %d h of %.1f h simulated, %.0f s wall\n", case_name.c_str(), stage.c_str(), hour,
                   (P.tilt_time + P.settle_time + t_end) / 3600.0, wall);
      last = hour;
    }
  };
  // The moved count once per simulated hour of the encounter: a run that slides shows it early
  // (a sliding bed is never skipped, so it costs the whole encounter's steps).
  cb.snapshot = [&, next = 0.0](double t, const DemSystem& s, const std::vector<Vec3>&) mutable {
    if (t + 1e-9 < next) return;
    next = t + 3600.0;
    long moved = 0;
    double dmax = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double d = s.displacement(i).norm();
      moved += d > P.threshold * s.radius(i);
      dmax = std::max(dmax, d);
    }
    std::fprintf(stderr, "%s: encounter t = %.2f h: %ld moved, max displacement %.3g m, %.0f s skipped\n",
                 case_name.c_str(), t / 3600.0, moved, dmax, s.quiescent_skip().skipped_time);
  };
  cb.log = [&](const std::string& s) { std::fprintf(stderr, "%s: %s\n", case_name.c_str(), s.c_str()); };
  PatchRun run = run_patch(P, drive(slope, rise), 0.0, t_end, work, cb);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const MovedRow& end = run.rows.back();
  write_moved_csv(work + "/moved.csv", run.rows);  // the history, to see when grains moved
  const long long steps = static_cast<long long>(run.steps);
  const long long enc_steps = steps - bed_steps - std::llround((P.tilt_time + P.settle_time) / run.dt);
  std::fprintf(stderr, "%s: %s; dt = %.4g s, k_n = %.4g N/m, settled KE %.3g J\n", case_name.c_str(), run.notes.c_str(),
               run.dt, run.k_n, run.settled_kinetic_energy);
  std::printf("%s,%s,%s,%g,%g,%ld,%.4g,%lld,%.0f,%zu,%.1f,%g,%g,%g,%.4g,%.4g,%.1f,%lld,%lld\n", case_name.c_str(),
              variant.c_str(), seed.c_str(), slope, rise, end.moved, end.max_displacement, steps, run.skipped_time,
              run.frozen, wall, speed, tilt_h, settle_h, run.dt, run.k_n, std::max(0.0, prep_wall), static_cast<long long>(bed_steps), enc_steps);
  return 0;
}
