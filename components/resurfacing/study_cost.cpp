#include "components/resurfacing/study_cost.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "components/dem/patch/bed_builder.hpp"
#include "framework/math.hpp"
#include "framework/units.hpp"

namespace tidesurf {

namespace {

// The active set's measured share of the every-step time (patch wall / estimate; see
// table_cost_lines).
constexpr double kActiveQuietRatio = 0.24, kActiveNearFailureRatio = 0.55;

// Steps of advance_to over `t` s at `dt` (it stops at the first step reaching t - 1e-9 dt).
double steps_over(double t, double dt) { return t > 0 ? std::ceil(t / dt - 1e-9) : 0.0; }

StageSteps stage(const std::string& name, double t, double dt) { return {name, t, dt, steps_over(t, dt)}; }

// A building stage runs in 0.25 s chunks until at rest after its minimum time, or its limit.
double chunked(double t) { return std::max(0.25, std::ceil(t / 0.25 - 1e-9) * 0.25); }

std::string fmt(const char* f, double v) { return format_number(f, v); }

// "1.2e+08" -> "1.2e8"
std::string sci(double v) {
  std::string s = fmt("%.3g", v);
  const auto e = s.find("e+");
  if (e != std::string::npos) {
    s.erase(e + 1, 1);
    while (s.size() > e + 2 && s[e + 1] == '0') s.erase(e + 1, 1);
  }
  return s;
}

std::string hours(double s) {
  const double h = s / 3600.0;
  if (h >= 100) return fmt("%.0f", h);
  if (h >= 10) return fmt("%.1f", h);
  return fmt("%.3g", h);
}

std::string duration(double s) {
  if (s < 10) return fmt("%.2g s", s);
  if (s < 120) return fmt("%.0f s", s);
  if (s < 2 * 3600) return fmt("%.1f min", s / 60);
  return hours(s) + " h";
}

std::string range(double lo, double hi, std::string (*f)(double)) {
  const std::string a = f(lo), b = f(hi);
  return a == b ? a : a + "-" + b;
}

std::string count(std::size_t lo, std::size_t hi) {
  return lo == hi ? std::to_string(lo) : std::to_string(lo) + "-" + std::to_string(hi);
}

}  // namespace

double PatchCost::bed_steps(bool longest) const {
  double n = 0;
  for (const auto& s : longest ? bed_max : bed_min) n += s.steps;
  return n;
}

PatchCost estimate_patch_cost(const dem::PatchProtocol& P, double window_s, const EngineRate& rate) {
  PatchCost c;
  c.rate = rate;
  c.particles = P.bed.count;
  // The grains the bed will have (build_bed and the rubble pile draw them this way), so the
  // extremes, hence k_n and dt, are the run's.
  const std::vector<double> radii = dem::sample_radii(P.bed, P.seed);
  const double rho = P.bed.grain_density > 0 ? P.bed.grain_density : P.bed.bulk_density / P.bed.packing_fraction;
  const auto [lo, hi] = std::minmax_element(radii.begin(), radii.end());
  const double r_min = *lo, r_max = *hi;
  auto mass = [rho](double r) { return rho * 4.0 / 3.0 * constants::pi * r * r * r; };
  const dem::ContactConstants fin = dem::derive_constants(P.params, r_min, r_max, mass(r_min), mass(r_max));
  c.dt_s = fin.dt;
  c.k_n = fin.k_n;
  c.dt_rule = fin.rule;
  // run_patch: the tilt then the settle on one clock from 0, the encounter on the tape's clock.
  c.tilt = stage("tilt", P.tilt_time, fin.dt);
  c.settle = stage("settle", P.settle_time, fin.dt);
  c.settle.steps = steps_over(P.tilt_time + P.settle_time, fin.dt) - c.tilt.steps;
  c.encounter = stage("encounter", window_s, fin.dt);
  c.quiescent_skip = P.quiescent.wake_change > 0;
  c.active_set = P.active_set.enabled();

  if (P.bed.preparation == dem::BedPreparation::poured && !P.bed.stage_gravity.empty()) {
    // build_bed: the first stage with a constant stiffness for the fall from the column top
    // (place_in_column's first height), the others at the caller's contact when that is softer.
    double vol = 0;
    for (double r : radii) vol += 4.0 / 3.0 * constants::pi * r * r * r;
    const double H = vol / (P.params.Lx * P.params.Ly * P.bed.column_fraction) + 2.0 * r_max;
    dem::DemParams build = P.params;
    build.contact_law = dem::ContactLaw::constant_stiffness;
    build.k_n = 0;
    build.dt = 0;
    build.expected_speed = std::max(P.params.expected_speed, std::sqrt(2.0 * P.bed.stage_gravity.front() * H));
    build.max_overlap_fraction = P.bed.settle_overlap_fraction;
    const dem::ContactConstants first = dem::derive_constants(build, r_min, r_max, mass(r_min), mass(r_max));
    const bool switch_law = fin.mu_ref != first.mu_ref || fin.k_n < first.k_n;
    const std::size_t n = P.bed.stage_gravity.size();
    for (std::size_t st = 0; st < n; ++st) {
      const double dt = st >= 1 && switch_law ? fin.dt : first.dt;
      const double limit = st + 1 == n ? P.bed.last_stage_max_time : P.bed.stage_max_time;
      const std::string name = "bed stage " + std::to_string(st + 1);
      c.bed_min.push_back(stage(name, chunked(std::min(P.bed.stage_min_time, limit)), dt));
      c.bed_max.push_back(stage(name, chunked(limit), dt));
    }
    c.bed_estimated = true;
  }
  return c;
}

double TableCost::units_core_s(bool most_tilted) const {
  const double tilted = static_cast<double>(most_tilted ? tilted_max : tilted_min);
  return static_cast<double>(units) * patch.encounter_core_s() + tilted * patch.prepare_core_s();
}

double TableCost::units_wall_s(int cores, bool most_tilted) const {
  const double k = std::max(1, cores);
  auto waves = [k](double n) { return n > 0 ? std::ceil(n / k) : 0.0; };
  const double full = patch.patch_core_s(), enc = patch.encounter_core_s();
  double worst = 0;
  for (std::size_t p = pilot_min; p <= pilot_max; ++p) {
    const double rest = static_cast<double>(units - p);
    double w;
    if (!(tilt_reuse_deg > 0)) {
      w = (waves(static_cast<double>(p)) + waves(rest)) * full;  // one batch per round, every unit tilts
    } else if (most_tilted) {
      w = (waves(static_cast<double>(p)) + waves(rest)) * full;  // no two patches share a group
    } else {
      // Fewest tilted beds, all built in the pilot's first batch; the others reuse them.
      const double g = static_cast<double>(std::min(tilted_min, p));
      w = waves(g) * full + waves(static_cast<double>(p) - g) * enc + waves(rest) * enc;
    }
    worst = std::max(worst, w);
  }
  return worst;
}

TableCost estimate_table_cost(const dem::PatchProtocol& P, double window_s, const TablePlan& plan,
                              const EngineRate& rate) {
  TableCost t;
  t.patch = estimate_patch_cost(P, window_s, rate);
  t.units = plan.budget;
  t.orientations = plan.orientations;
  t.base_beds = std::max<std::size_t>(1, plan.base_beds);
  const std::size_t share = static_cast<std::size_t>(std::ceil(plan.pilot_fraction * static_cast<double>(plan.budget)));
  t.pilot_min = std::min(plan.budget, std::max<std::size_t>(share, 1));
  t.pilot_max = std::min(plan.budget, std::max<std::size_t>({share, 2 * plan.bins, 1}));
  t.tilt_reuse_deg = P.tilt_reuse_deg;
  t.tilted_max = t.units;
  if (P.tilt_reuse_deg > 0) {
    // Slopes in [0, friction angle) rounded to the step (run_patch's tilted-bed key).
    const double top = std::nextafter(plan.friction_angle_deg, 0.0);
    const std::size_t steps = static_cast<std::size_t>(std::lround(top / P.tilt_reuse_deg)) + 1;
    t.tilted_min = std::min(t.units, steps);
  } else {
    t.tilted_min = t.units;
  }
  return t;
}

std::vector<std::string> table_cost_lines(const TableCost& t, const std::vector<int>& cores,
                                          std::size_t beds_cached) {
  beds_cached = std::min(beds_cached, t.base_beds);
  const bool bed_cached = beds_cached == t.base_beds;  // nothing to build
  const PatchCost& p = t.patch;
  std::vector<std::string> out;
  const double n = static_cast<double>(p.particles);
  out.push_back("cost estimate (projected from the engine's measured rate, not a measurement of this scenario):");
  out.push_back("  units: " + std::to_string(t.units) + " patches of " + std::to_string(p.particles) +
                " grains from the pooled facets of " + std::to_string(t.orientations) + " orientation" +
                (t.orientations == 1 ? "" : "s (the sweep's cases, each mapped onto the one table)") +
                ", run as work units in two rounds (pilot " + count(t.pilot_min, t.pilot_max) + ", then " +
                count(t.units - t.pilot_max, t.units - t.pilot_min) + "), one per core");
  const std::string base =
      t.base_beds == 1 ? "1 base bed (" + std::string(bed_cached ? "already in the cache: not built" : "to build") + ")"
                       : std::to_string(t.base_beds) + " base beds (bed_seeds; " + std::to_string(beds_cached) +
                             " already in the cache)";
  std::string beds = "  beds: " + base + "; tilted and settled beds: ";
  if (t.tilt_reuse_deg > 0)
    beds += count(t.tilted_min, t.tilted_max) + " (tilt_reuse " + fmt("%.3g", t.tilt_reuse_deg) +
            " deg: one per slope step and 1 % |a0| bin of the drawn patches, known once the facets are pooled; "
            "the first patch of each builds it)";
  else
    beds += std::to_string(t.tilted_max) + " (tilt_reuse 0: every patch tilts and settles its own)";
  out.push_back(beds);
  out.push_back("  time step: dt = " + sci(p.dt_s) + " s (" + p.dt_rule + ")");
  out.push_back("  one patch: tilt " + duration(p.tilt.simulated_s) + " = " + sci(p.tilt.steps) + " steps, settle " +
                duration(p.settle.simulated_s) + " = " + sci(p.settle.steps) + " steps, encounter " +
                duration(p.encounter.simulated_s) + " = " + sci(p.encounter.steps) + " steps; " +
                sci(p.patch_steps()) + " steps = " + sci(p.patch_steps() * n) + " particle-steps");
  out.push_back("  rate: " + fmt("%.3g", p.rate.particle_steps_per_s(n) / 1e6) + " M particle-steps/s per core at " +
                std::to_string(p.particles) + " grains (model: " + fmt("%.3g", p.rate.particle_step_s * 1e9) +
                " ns per particle-step, the 7141-grain bed's 4.6-6.3 M/s on one thread of this host (12-21), plus " +
                fmt("%.2g", p.rate.step_s * 1e6) + " us per step, from the 300-grain patch; docs/performance.md)");
  out.push_back("  per patch: " + duration(p.patch_core_s()) + " of one core (tilt and settle " +
                duration(p.prepare_core_s()) + ", encounter " + duration(p.encounter_core_s()) + ")");
  if (p.bed_estimated)
    out.push_back("  base bed build: " + sci(p.bed_steps(false)) + "-" + sci(p.bed_steps(true)) + " steps, " +
                  duration(p.bed_core_s(false)) + " to " + duration(p.bed_core_s(true)) +
                  " of one core (stages at rest at their minimum time, or at their time limit)" +
                  (bed_cached ? "; every base bed is in the cache, so none is built" : ""));
  else
    out.push_back("  base bed build: not estimated (carved: the rubble pile's collapse)");
  const double bed = !p.bed_estimated ? 0.0 : static_cast<double>(t.base_beds - beds_cached) * p.bed_core_s(true);
  const double lo = t.units_core_s(false), hi = t.units_core_s(true);
  out.push_back("  total: " + range(lo, hi, hours) + " core-hours for the patches" +
                (bed > 0 ? " + " + hours(bed) +
                               (t.base_beds - beds_cached == 1 ? std::string(" for the base bed")
                                                               : " for " + std::to_string(t.base_beds - beds_cached) + " base beds") +
                               " (at most; one rank builds each, the others wait for it)"
                         : ""));
  if (p.active_set) {
    // Measured patch walls over this model's every-step time, on this host (docs/performance.md
    // "The active set near failure"): 0.24 on a quiet 8 x 8 m patch, 0.31-0.55 on five 4 x 4 m
    // near-failure ones. A projection from those ratios, not a bound.
    out.push_back("  with the active set, at the measured ratio of patch wall to this estimate (0.24 on a quiet "
                  "8 x 8 m patch, 0.31-0.55 on five near-failure 4 x 4 m ones): about " +
                  range(kActiveQuietRatio * lo, kActiveNearFailureRatio * hi, hours) + " core-hours");
  }
  std::vector<int> ks{1};
  for (int k : cores)
    if (k > 1 && std::find(ks.begin(), ks.end(), k) == ks.end()) ks.push_back(k);
  for (int k : ks) {
    const double wlo = t.units_wall_s(k, false) + bed, whi = t.units_wall_s(k, true) + bed;
    out.push_back("  wall on " + std::to_string(k) + (k == 1 ? " core: " : " cores (ranks x unit_threads): ") +
                  range(wlo, whi, duration) +
                  (k > 1 ? " (rounds and batches end at a barrier: ceil(units/cores) patch times each)" : ""));
  }
  out.push_back(std::string("  assumes: every step integrated (") +
                (p.quiescent_skip ? "the quiescent skip is on and can only shorten the encounter; it is assumed never to engage"
                                  : "the quiescent skip is off") +
                (p.active_set ? "; the active set is on and is assumed never to put a grain to sleep: near failure it "
                                "slept 64-67 % of the grain-steps, docs/accuracy-vs-speed.md, so this is an upper bound"
                              : "") +
                "), one unit per core at the measured per-core rate, every patch of a batch as long as the others; "
                "dynamics, maps and figures not counted; finished units and tables found by a rerun are skipped (not "
                "subtracted)");
  return out;
}

UnitTimeGuess guess_unit_time(const PatchCost& cost, double model_s, const std::vector<double>& batch_walls,
                              const std::vector<double>& earlier_walls) {
  auto mean_of = [](const std::vector<double>& walls, double& mean) {
    double sum = 0;
    std::size_t n = 0;
    for (double w : walls)
      if (w > 0) sum += w, ++n;
    mean = n ? sum / static_cast<double>(n) : 0.0;
    return n;
  };
  UnitTimeGuess g;
  if (const std::size_t n = mean_of(batch_walls, g.seconds)) {
    g.basis = "mean of " + std::to_string(n) + " finished earlier";
  } else if (const std::size_t m = mean_of(earlier_walls, g.seconds)) {
    g.basis = "mean of the " + std::to_string(m) + " patches of the earlier round";
  } else {
    g.seconds = model_s;
    g.basis = cost.active_set || cost.quiescent_skip
                  ? "estimated with every step integrated: an upper bound, the shortcuts shorten it"
                  : "estimated";
  }
  return g;
}

}  // namespace tidesurf
