#include "components/dem/patch_component.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "components/dem/patch/patch_parameters.hpp"
#include "framework/angles.hpp"
#include "framework/progress.hpp"
#include "framework/registry.hpp"
#include "framework/units.hpp"

namespace tidesurf {

namespace {
// Slope of a tape sample, deg.
double slope_of(const Vec3& a_patch) { return rad_to_deg(patch_slope(a_patch)); }
}  // namespace

TapeFacetSlopes tape_facet_slopes(const Tape& tape, std::size_t f) {
  TapeFacetSlopes s;
  s.initial_slope_deg = slope_of(tape.sample(f, 0));
  for (std::size_t k = 1; k < tape.sample_count(); ++k) {
    const double c = slope_of(tape.sample(f, k)) - s.initial_slope_deg;
    s.max_slope_rise_deg = std::max(s.max_slope_rise_deg, c);
    if (std::fabs(c) > std::fabs(s.max_slope_change_deg)) s.max_slope_change_deg = c;
  }
  return s;
}

std::size_t pick_facet(const Tape& tape, double max_slope_deg) {
  std::size_t best = 0;
  double best_rise = -1e300;
  for (std::size_t f = 0; f < tape.facet_count(); ++f) {
    if (!(slope_of(tape.sample(f, 0)) < max_slope_deg) || tape.sample(f, 0).z() >= 0) continue;
    const double rise = tape_facet_slopes(tape, f).max_slope_rise_deg;
    if (rise > best_rise) best_rise = rise, best = f;
  }
  return best;
}

ComponentInfo DemPatch::info() {
  ComponentInfo i;
  i.type = "dem.patch";
  i.summary = "One soft-sphere DEM regolith patch driven by a facet's acceleration tape: tilt, settle, encounter.";
  i.description =
      "Builds (or reuses, cached by parameters and seed) a bed of polydisperse spheres in a periodic box on a "
      "rigid floor, turns the acceleration from the bed normal to the facet's initial direction over tilt_time, "
      "settles, then drives it with the facet's patch-frame history from the tape (z outward normal, x initial "
      "downslope). Contact model of docs/design.md (linear spring-dashpot with restitution-exact damping, tangential, "
      "rolling and twisting springs with caps). Writes DIR/patch_<facet>/moved.csv, particles.pvd, result.json "
      "(resurfaced area by the observer of docs/design.md). Checkpoints every checkpoint_minutes; a rerun resumes.";
  i.parameters.path("tape", "", "Tape of a dynamics run (DIR/tape.bin of an apophis_2029_* scenario).").existing();
  i.parameters.integer("facet", "-1", "Facet to simulate (-1: the one with the largest slope rise below the seed's friction angle, " +
                                          format_quantity(deg_to_rad(dem::kSeedFrictionAngleDeg), "deg") + ").")
      .at_least(-1);
  declare_patch_parameters(i.parameters);
  i.is_output = true;
  return i;
}

DemPatch::DemPatch(const Parameters& params, const RunContext& ctx) : Component(params, ctx) {}

void DemPatch::finalize() {
  Tape tape;
  try {
    tape = Tape::read(params_.string("tape"));
  } catch (const TapeError& e) {
    params_.fail("tape", e.what());
  }
  PatchUnitSpec spec;
  spec.protocol = patch_protocol_from(params_, ctx_.out_dir);
  long f = params_.integer("facet");
  if (f >= static_cast<long>(tape.facet_count()))
    params_.fail("facet", "the tape has " + std::to_string(tape.facet_count()) + " facets (0 .. " +
                              std::to_string(tape.facet_count() - 1) + ")");
  facet_ = f < 0 ? pick_facet(tape, dem::kSeedFrictionAngleDeg) : static_cast<std::size_t>(f);
  const TapeFacetSlopes s = tape_facet_slopes(tape, facet_);
  spec.initial_slope_deg = s.initial_slope_deg;
  spec.max_slope_change_deg = s.max_slope_change_deg;  // signed, as facets.csv, whichever way it was chosen
  if (f < 0) {
    char rise[32];
    std::snprintf(rise, sizeof rise, "%.3f", s.max_slope_rise_deg);
    log(name() + ": facet " + std::to_string(facet_) + " (largest slope rise below " +
        format_quantity(deg_to_rad(dem::kSeedFrictionAngleDeg), "deg") + ": max_slope_rise_deg " + rise + ")");
  }
  spec.facet = facet_;
  spec.out_dir = ctx_.out_dir;
  spec.snapshot_interval = params_.real("snapshot_interval");
  spec.top_layer_factor = params_.real("top_layer");
  Progress progress(name(), ctx_.quiet);
  dem::PatchCallbacks cb;
  cb.log = [this](const std::string& s) { log(name() + ": " + s); };
  cb.progress = [&progress](double x, const std::string& stage) { progress.update(x, stage); };
  try {
    result_ = run_patch_unit(spec, tape, cb);
  } catch (const dem::DemStabilityError& e) {
    throw RunError(name() + ": " + e.what());
  } catch (const TapeError& e) {
    throw RunError(name() + ": " + e.what());
  }
}

std::vector<std::string> DemPatch::summary() const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: facet %zu: %ld grains moved, resurfaced %.3f %% of the patch (%s, %.1f s)",
                name().c_str(), facet_, result_.moved, result_.resurfaced_pct,
                result_.skipped ? "finished earlier" : "computed", result_.wall_s);
  return {buf, "wrote " + patch_dir(ctx_.out_dir, facet_) + "/ (moved.csv, result.json)"};
}

std::vector<std::pair<std::string, double>> DemPatch::summary_values() const {
  return {{"facet", static_cast<double>(facet_)},
          {"moved", static_cast<double>(result_.moved)},
          {"resurfaced_pct", result_.resurfaced_pct}};
}

TIDESURF_REGISTER(DemPatch)

}  // namespace tidesurf
