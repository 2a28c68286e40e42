// Validation of the patch's reductions and shortcuts on beds that move grains (issue 15 item 4,
// docs/accuracy-vs-speed.md "Near failure"): one patch through the real protocol (run_patch:
// bed, 4 h tilt, 2 h settle, 6 h encounter) under a synthetic drive that pushes the slope past
// the failure range, observed as dem.patch observes it (moved grains of the top layer and the
// resurfaced area). Appends one CSV row per run.
//
//   patch_validation KEY=VALUE ...   (defaults in brackets)
//     variant=full|tilt_reuse|skip_fine|short_prep|half_box|active|active_fine   [full]
//       or several joined by '+', e.g. active+short_prep (applied together)
//       tilt_reuse  the bed tilted for slope - 0.9 deg (a donor of the same 2 deg step) is reused
//       skip_fine   quiescent skip 1e-4 (rest_acceleration 2e-5) in the encounter
//       short_prep  tilt 1 h and settle 0.5 h instead of 4 h and 2 h
//       half_box    box/2 with count/4 grains (4 x 4 m for the full 8 x 8 m)
//     contact=seed_table|<expected speed m/s> [seed_table]  prep=poured|carved [poured]
//     box=<m> [8]  count=<grains> [7141]  seed=<n> [1]
//     slope=<deg> [38]  rise=<deg> [1.5]  g=<m/s^2> [2.5e-5]
//     out=<csv> []  cache=<bed cache> [out/validation/beds]  work=<folder> [out/validation/work]
//     threads=<n> [1]  DEM threads of the patch (results do not depend on it; the wall does)
// The drive: |g| constant, the slope rising by `rise` as a Gaussian of 30 min sigma centred in
// the 6 h window (as bench/shortcuts), downslope direction +x.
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
#include "components/dem/patch/patch_protocol.hpp"
#include "components/dem/patch/resurfaced_area.hpp"
#include "framework/angles.hpp"
#include "framework/runner.hpp"

using namespace tidesurf;
using namespace tidesurf::dem;

namespace {

constexpr double kDeg = deg_to_rad(1.0);  // radians per degree
constexpr double kWindow = 6 * 3600.0, kSigma = 1800.0;

const char* const kTool = "patch_validation";

const bench::Args kDefaults = {  // KEY=VALUE arguments and their defaults
    {"variant", "full"}, {"contact", "seed_table"}, {"prep", "poured"}, {"box", "8"}, {"count", "7141"},
    {"seed", "1"}, {"slope", "38"}, {"rise", "1.5"}, {"g", "2.5e-5"}, {"out", ""},
    {"cache", "out/validation/beds"}, {"work", "out/validation/work"}, {"threads", "1"}};

double number(const bench::Args& a, const std::string& key) { return bench::number(kTool, a, key); }

bool has_shortcut(const std::string& variant, const std::string& shortcut) {
  const std::string padded = "+" + variant + "+";
  return padded.find("+" + shortcut + "+") != std::string::npos;
}

/// One shortcut on top of P (the full computation). False for an unknown name.
bool apply_shortcut(const std::string& shortcut, PatchProtocol& P, double slope, double& donor_slope) {
  if (shortcut == "tilt_reuse") {
    donor_slope = slope - 0.9;
    P.tilt_reuse_deg = 2.0;
  } else if (shortcut == "skip_fine") {
    P.quiescent.wake_change = 1e-4;
    P.quiescent.rest_acceleration = 2e-5;
  } else if (shortcut == "short_prep") {
    P.tilt_time = 3600.0;
    P.settle_time = 1800.0;
  } else if (shortcut == "active") {
    // Island sleeping in every stage. A grain sleeps below 1e-7 m/s (a sleeper that would have
    // crept at that speed misses 2 mm in 6 h, against the 3 cm of "moved") and 5e-4 |g| of
    // imbalance; the drive wakes it after 2e-3 rad (0.11 deg) of change.
    P.active_set = bench::sleeping_coarse();
  } else if (shortcut == "active_fine") {
    // The same with a 5x finer rest test and drive wake (4e-4 rad, 0.023 deg): on the first
    // near-failure bed "active" moved 30 grains against the full run's 7, and a sleeper holding
    // its contact forces through 0.11 deg of drive change was the first suspect.
    P.active_set = bench::sleeping_fine();
  } else if (shortcut == "half_box") {
    P.params.Lx = P.params.Ly = 0.5 * P.params.Lx;
    P.bed.count = P.bed.count / 4;
  } else {
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const auto a = bench::parse_args(kTool, argc, argv, kDefaults);
  const std::string variant = a.at("variant");
  const double slope = number(a, "slope"), rise = number(a, "rise"), g = number(a, "g");
  PatchProtocol P;
  P.params.Lx = P.params.Ly = number(a, "box");
  P.bed.count = static_cast<std::size_t>(number(a, "count"));
  if (a.at("contact") == "seed_table") {
    P.params.contact_law = ContactLaw::seed_table;
  } else {
    P.params.contact_law = ContactLaw::constant_stiffness;
    P.params.expected_speed = number(a, "contact");
  }
  P.bed.preparation = parse_bed_preparation(a.at("prep"));
  P.seed = static_cast<std::uint64_t>(number(a, "seed"));
  P.checkpoint_minutes = 10.0;
  const double threads = number(a, "threads");
  if (threads < 1 || threads > 64 || threads != std::floor(threads)) {
    std::fprintf(stderr, "patch_validation: threads=%s: give a whole number of DEM threads from 1 to 64\n",
                 a.at("threads").c_str());
    return 2;
  }
  P.threads = static_cast<int>(threads);
  P.cache_dir = a.at("cache");
  P.active_set = ActiveSet{};  // the full computation; the variants below add their shortcut
  // A variant is one shortcut or several joined by '+' (active+short_prep: the combination
  // a default would run), each applied on top of the full computation.
  double donor_slope = slope;
  const bool reuses_tilt = has_shortcut(variant, "tilt_reuse");
  if (variant != "full") {
    std::size_t from = 0;
    while (from <= variant.size()) {
      const std::size_t plus = std::min(variant.find('+', from), variant.size());
      const std::string shortcut = variant.substr(from, plus - from);
      if (!apply_shortcut(shortcut, P, slope, donor_slope)) {
        std::fprintf(stderr,
                     "patch_validation: variant=%s: '%s' is not a shortcut; use full, or one or more of tilt_reuse, "
                     "skip_fine, short_prep, half_box, active, active_fine joined by '+'\n",
                     variant.c_str(), shortcut.c_str());
        return 2;
      }
      from = plus + 1;
    }
  }
  auto drive_for = [=](double s0) {
    return [=](double t) {
      const double u = (t - 0.5 * kWindow) / kSigma;
      const double s = (s0 + rise * std::exp(-0.5 * u * u)) * kDeg;
      return Vec3(g * std::sin(s), 0.0, -g * std::cos(s));
    };
  };
  char name[256];
  std::snprintf(name, sizeof name, "%s_%s_%s_%gm_%zu_s%llu_%g_%g", variant.c_str(), a.at("contact").c_str(),
                a.at("prep").c_str(), P.params.Lx, P.bed.count, static_cast<unsigned long long>(P.seed), slope, rise);
  const std::string work = a.at("work") + "/" + name;
  const auto t0 = std::chrono::steady_clock::now();
  PatchCallbacks cb;
  cb.log = [](const std::string& m) { std::fprintf(stderr, "%s\n", m.c_str()); };
  cb.progress = progress_every(5.0, name, cb.log);  // a line every 5 % with the time left
  if (reuses_tilt) {  // the donor patch tilts the shared bed first (its encounter is not run)
    PatchProtocol donor = P;
    run_patch(donor, drive_for(donor_slope), 0.0, 60.0, work + "_donor", cb);
    cb.progress = progress_every(5.0, name, cb.log);  // the patch's own count from 0
  }
  const double prep0 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string header =
      "variant,contact,prep,box_m,grains,seed,slope_deg,rise_deg,g,moved,counted,resurfaced_pct,"
      "peak_moving,skipped_s,steps,wall_s,porosity,depth_m,status,engine,law,threads\n";
  // contact_model.hpp's law revision, and the thread count the wall was measured on
  const std::string law = "," + std::to_string(kContactLawRevision) + "," + std::to_string(P.threads) + "\n";
  char lead[256];  // the row's inputs
  std::snprintf(lead, sizeof lead, "%s,%s,%s,%g,%zu,%llu,%g,%g,%g", variant.c_str(), a.at("contact").c_str(),
                a.at("prep").c_str(), P.params.Lx, P.bed.count, static_cast<unsigned long long>(P.seed), slope, rise, g);
  PatchRun run;
  try {
    run = run_patch(P, drive_for(slope), 0.0, kWindow, work, cb);
  } catch (const DemStabilityError& e) {
    // A run the engine's safety checks stopped is a result too: a row without outcomes.
    std::string why = e.what();
    for (char& c : why)
      if (c == ',' || c == '\n') c = ';';
    std::fprintf(stderr, "%s: stopped: %s\n", name, e.what());
    if (!a.at("out").empty())
      bench::append_csv_row(a.at("out"), header, std::string(lead) + ",,,,,,,,,,stopped: " + why + "," + git_revision() + law);
    return 1;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - prep0;
  PatchBox box{P.params.Lx, P.params.Ly, true};
  const auto in_top = top_layer_flags(run.radius, run.start_position, box, TopLayerOptions{});
  const auto moved = moved_flags(run.radius, run.displacement, P.threshold);
  const ResurfacedArea area = resurfaced_area(run.radius, run.start_position, run.displacement, in_top, moved, box);
  long peak_moving = 0;
  for (const MovedRow& r : run.rows) peak_moving = std::max(peak_moving, r.moving);
  const long moved_all = run.rows.empty() ? 0 : run.rows.back().moved;
  std::printf("%s: %ld grains moved (%zu in the top layer), %.3f %% resurfaced, peak %ld moving, %.0f s wall, "
              "porosity %.3f, depth %.3f m; grain-steps slept (active set) %lld of %.4g\n",
              name, moved_all, area.n_counted, area.percent, peak_moving, wall, run.bed.porosity, run.bed.depth,
              static_cast<long long>(run.slept_grain_steps),
              static_cast<double>(run.steps) * static_cast<double>(run.radius.size()));
  if (!a.at("out").empty()) {
    char row[512];
    std::snprintf(row, sizeof row, "%s,%ld,%zu,%.4f,%ld,%.0f,%lld,%.0f,%.4f,%.4f,ok,%s%s", lead, moved_all,
                  area.n_counted, area.percent, peak_moving, run.skipped_time,
                  static_cast<long long>(run.steps_this_run), wall, run.bed.porosity, run.bed.depth,
                  git_revision().c_str(), law.c_str());
    bench::append_csv_row(a.at("out"), header, row);
  }
  return 0;
}
