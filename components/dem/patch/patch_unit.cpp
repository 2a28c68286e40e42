#include "components/dem/patch/patch_unit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <tuple>
#include <utility>

#include "components/dem/patch/resurfaced_area.hpp"
#include "framework/digest.hpp"
#include "framework/json.hpp"
#include "framework/pvd.hpp"
#include "framework/runner.hpp"

namespace tidesurf {

namespace fs = std::filesystem;

std::string patch_dir(const std::string& out_dir, std::size_t facet) {
  return out_dir + "/patch_" + std::to_string(facet);
}

ParticleSnapshot particle_snapshot(const dem::DemSystem& s, const std::vector<Vec3>& start, double threshold) {
  const std::size_t n = s.size();
  ParticleSnapshot out;
  out.position.reserve(n);
  out.radius.reserve(n);
  out.velocity.reserve(n);
  out.displacement.reserve(n);
  out.moved.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.position.push_back(s.position(i));
    out.radius.push_back(s.radius(i));
    out.velocity.push_back(s.velocity(i));
    Vec3 d = start.empty() ? Vec3(Vec3::Zero()) : Vec3(s.unwrapped_position(i) - start[i]);
    out.displacement.push_back(d);
    out.moved.push_back(d.norm() > threshold * s.radius(i) ? 1 : 0);
  }
  return out;
}

namespace {
/// The facet's acceleration from its history; the last step may pass t1 by less than dt:
/// hold the history's end value there.
std::function<Vec3(double)> drive_of(const FacetHistory& h) {
  const double t0 = h.t.front(), t1 = h.t.back();
  return [&h, t0, t1](double t) { return h.at(std::clamp(t, t0, t1)); };
}

/// Time of the first record with a moved grain, and of the record with the most grains moving
/// (moving_summary's peak; where the moving counts are unknown, the record whose moved count
/// rose most over the one before); NaN when no grain moved.
std::pair<double, double> motion_times(const std::vector<dem::MovedRow>& rows) {
  double first = std::nan(""), most = std::nan("");
  for (const auto& row : rows)
    if (row.moved > 0) {
      first = row.t;
      break;
    }
  for (const auto& [key, value] : dem::moving_summary(rows))
    if (key == "peak_moving_t_s") return {first, value};
  long rise = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const long d = rows[k].moved - (k ? rows[k - 1].moved : 0);
    if (d > rise) rise = d, most = rows[k].t;
  }
  return {first, most};
}
}  // namespace

std::string unit_key(const PatchUnitSpec& spec, const Tape& tape) { return unit_key(spec, tape.facet_history(spec.facet)); }

std::string unit_key(const PatchUnitSpec& spec, const FacetHistory& history) {
  Digest d;
  d.add(dem::encounter_key(spec.protocol, drive_of(history), history.t.front(), history.t.back()));
  d.add_value(static_cast<std::uint64_t>(spec.facet));
  d.add_value(spec.top_layer_factor);
  return d.hex();
}

bool read_patch_result(const std::string& out_dir, std::size_t facet, const std::string& inputs_key,
                       PatchUnitResult* r) {
  const Json j = read_json_file_or_null(patch_dir(out_dir, facet) + "/result.json");
  if (!j.is_object() || j.value("inputs_key", std::string()) != inputs_key)
    return false;  // absent, damaged, or computed for other inputs (or before results carried their key)
  auto number = [&](const char* key, double fallback) {
    auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : fallback;
  };
  const double pct = number("resurfaced_pct", std::nan("")), moved = number("moved_count", std::nan(""));
  if (!std::isfinite(pct) || !std::isfinite(moved)) return false;
  r->facet = facet;
  r->resurfaced_pct = pct;
  r->moved = static_cast<long>(moved);
  r->counted = static_cast<long>(number("counted_count", 0));
  r->wall_s = number("wall_time_s", 0);
  r->first_motion_s = number("first_motion_s", std::nan(""));
  r->most_moving_s = number("most_moving_s", std::nan(""));
  r->skipped = true;
  return true;
}

PatchUnitResult run_patch_unit(const PatchUnitSpec& spec, const Tape& tape, const dem::PatchCallbacks& cb_in) {
  return run_patch_unit(spec, tape.facet_history(spec.facet), cb_in);
}

PatchUnitResult run_patch_unit(const PatchUnitSpec& spec, const FacetHistory& history, const dem::PatchCallbacks& cb_in) {
  PatchUnitResult result;
  const std::string key = unit_key(spec, history);
  if (read_patch_result(spec.out_dir, spec.facet, key, &result)) return result;
  auto wall0 = std::chrono::steady_clock::now();
  const std::string dir = patch_dir(spec.out_dir, spec.facet);
  if (fs::exists(dir + "/result.json") && cb_in.log)
    cb_in.log("facet " + std::to_string(spec.facet) + ": the result in " + dir +
              " was computed for other inputs (parameters, tape or bed-builder revision): computing it again");
  fs::create_directories(dir);
  const double t0 = history.t.front(), t1 = history.t.back();
  const std::size_t facet = spec.facet;
  const std::function<Vec3(double)> drive = drive_of(history);

  dem::PatchCallbacks cb = cb_in;
  std::vector<std::pair<double, std::string>> steps;
  double next_snapshot = t0;
  if (spec.snapshot_interval != 0.0) {
    fs::create_directories(dir + "/particles");
    cb.snapshot = [&](double t, const dem::DemSystem& s, const std::vector<Vec3>& start) {
      bool last = t >= t1 - 1e-9 * std::max(1.0, std::fabs(t1));
      bool due = spec.snapshot_interval > 0 && t >= next_snapshot - 1e-9;
      if (!due && !last && !steps.empty()) return;
      if (spec.snapshot_interval > 0) next_snapshot = t + spec.snapshot_interval;
      char rel[64];
      std::snprintf(rel, sizeof rel, "particles/particles_%05zu.vtp", steps.size());
      write_particles_vtp(dir + "/" + rel, particle_snapshot(s, start, spec.protocol.threshold));
      steps.emplace_back(t, rel);
    };
  }
  dem::PatchRun run = dem::run_patch(spec.protocol, drive, t0, t1, dir + "/work", cb);

  // Observer: significantly moved grains of the top layer, and the area they expose.
  PatchBox box{spec.protocol.params.Lx, spec.protocol.params.Ly, true};
  TopLayerOptions top;
  top.depth_factor = spec.top_layer_factor;
  auto in_top = top_layer_flags(run.radius, run.start_position, box, top);
  auto moved = moved_flags(run.radius, run.displacement, spec.protocol.threshold);
  ResurfacedArea area = resurfaced_area(run.radius, run.start_position, run.displacement, in_top, moved, box);

  // moved.csv (the time series) and particles.pvd.
  dem::write_moved_csv(dir + "/moved.csv", run.rows);
  if (!steps.empty()) write_pvd_collection(dir + "/particles.pvd", steps);

  result.facet = facet;
  result.resurfaced_pct = area.percent;
  result.moved = static_cast<long>(area.n_moved);
  result.counted = static_cast<long>(area.n_counted);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::tie(result.first_motion_s, result.most_moving_s) = motion_times(run.rows);
  Json j = Json::object();
  j["facet"] = facet;
  j["initial_slope_deg"] = spec.initial_slope_deg;
  j["max_slope_change_deg"] = spec.max_slope_change_deg;
  j["resurfaced_pct"] = area.percent;
  j["resurfaced_m2"] = area.total_m2;
  j["sphere_m2"] = area.sphere_m2;
  j["uncovered_m2"] = area.uncovered_m2;
  j["recovered_m2"] = area.recovered_m2;
  j["moved_count"] = static_cast<long>(area.n_moved);
  j["first_motion_s"] = result.first_motion_s;  // NaN (written null): no grain moved
  j["most_moving_s"] = result.most_moving_s;
  j["top_layer_count"] = static_cast<long>(area.n_top);
  j["counted_count"] = static_cast<long>(area.n_counted);
  j["particles"] = run.radius.size();
  j["bed_seed"] = static_cast<long>(spec.protocol.seed);
  j["lofted"] = run.lofted;
  j["steps"] = static_cast<long>(run.steps);  // since the bed was poured (cached stages included)
  j["steps_this_run"] = static_cast<long>(run.steps_this_run);
  j["dt_s"] = run.dt;
  j["k_n_Npm"] = run.k_n;
  j["simulated_time_s"] = run.simulated_time;
  j["skipped_time_s"] = run.skipped_time;
  j["frozen_count"] = static_cast<long>(run.frozen);
  j["settled_kinetic_energy_J"] = run.settled_kinetic_energy;
  j["final_kinetic_energy_J"] = run.rows.empty() ? 0.0 : run.rows.back().kinetic_energy;
  for (const auto& [name, value] : dem::moving_summary(run.rows)) j[name] = value;  // the record with the most grains moving
  Json& bed = j["bed"];
  bed["porosity"] = run.bed.porosity;
  bed["bulk_density_kgpm3"] = run.bed.bulk_density;
  bed["grain_density_kgpm3"] = run.bed.grain_density;
  bed["depth_m"] = run.bed.depth;
  bed["coordination"] = run.bed.coordination;
  bed["kinetic_energy_J"] = run.bed.kinetic_energy;
  if (run.bed.steps > 0) bed["rest_ratio"] = run.bed.rest_ratio;  // > 1: settling stopped at its time limit
  bed["note"] = run.bed.steps > 0 ? "built in this run" : "measured on the cached bed (built by an earlier run)";
  j["notes"] = run.notes;
  j["wall_time_s"] = result.wall_s;
  j["engine"] = version_string();  // provenance of a table built across sessions (not part of the key)
  j["inputs_key"] = key;  // a rerun reuses this result only for the same inputs
  write_file_atomic(dir + "/result.json", json_text(j));
  return result;
}

}  // namespace tidesurf
