#include "components/study/resurfacing_study_component.hpp"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "components/dem/patch_parameters.hpp"
#include "components/dem/patch_unit.hpp"
#include "components/output/plot_script.hpp"
#include "components/resurfacing/patch_selection.hpp"
#include "framework/json.hpp"
#include "framework/progress.hpp"
#include "framework/registry.hpp"

namespace tidesurf {

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = 180.0 / constants::pi;

// Draw a figure with one of scripts/plots/*.py; a missing plotting stack is a note, not a failure.
std::string plot(const std::string& script, const std::vector<std::string>& args) {
  const std::string why = run_plot_script(plots_dir() + "/" + script, args);
  return why.empty() ? "" : "figure skipped: " + why;
}

}  // namespace

ComponentInfo ResurfacingStudy::info() {
  ComponentInfo i;
  i.type = "study.resurfacing";
  i.summary = "Stage 2 for one orientation: DEM patches over the slope plane, binned and extrapolated to every facet.";
  i.description =
      "Selects `patches` facets covering the plane of initial slope (below `friction_angle`) and maximum slope "
      "change evenly (stratified, reproducible from `selection_seed`), runs each as a DEM work unit (dem.patch's "
      "protocol and observer) driven by its facet's patch-frame history, written to DIR/patches/patch_<facet>/. "
      "Units run `unit_threads` at a time on one machine and are split over the ranks under mpirun; a unit whose "
      "result.json exists is not recomputed, so a killed study resumes. Results are binned (initial slope 0-35 deg "
      "by 5, slope change -2 to 1.5 deg by 0.5; DIR/bins.csv, bins.png), every facet takes its bin's mean "
      "(surface.expected_resurfacing), and DIR/summary.json gives the global expected resurfaced fraction and, per "
      "slope class (low < 15, mid 15-30, high > 30 deg), mean, std and the fraction of facets at >= 3 %.";
  auto& p = i.parameters;
  p.integer("patches", "655", "Number of patches (the seed study used 655).").range(1, 1e6);
  p.integer("selection_seed", "1", "Seed of the patch selection.").at_least(0);
  p.real("friction_angle", "deg", "35 deg", "Only facets with an initial slope below this are simulated.").range(1, 90);
  p.integer("unit_threads", "0", "DEM units run at once on this machine (0: one per core; each unit single-threaded).")
      .at_least(0);
  declare_patch_parameters(p);
  i.inputs = {
      {"body.model", "BodyModel", "-", "Facet areas and normals", false, {}},
      {"surface.acceleration", "FacetVec3", "m/s^2", "Net acceleration history (the units' drive)", false, {}},
      {"surface.slope_stats", "SlopeStatistics", "-", "Initial slope and maximum change per facet", false, {}},
  };
  i.outputs = {
      {"surface.expected_resurfacing", "FacetScalar", "%", "Expected resurfaced fraction of each facet", false, {}},
      {"surface.slope_class", "FacetScalar", "1", "0 low (< 15 deg), 1 mid, 2 high (> 30 deg); -1 lofting", false, {}},
  };
  i.is_output = true;
  i.after_sweep = &ResurfacingStudy::after_sweep;
  return i;
}

ResurfacingStudy::ResurfacingStudy(const Parameters& params, const RunContext& ctx) : Component(params, ctx) {
  patch_protocol_from(params, ctx.out_dir);  // validate the DEM parameters now, before any work
}

void ResurfacingStudy::connect(Bus& bus) {
  body_ = bus.input<BodyModelPtr>(channel("body.model"), name());
  accel_ = bus.input<FacetField<Vec3>>(channel("surface.acceleration"), name());
  stats_ = bus.input<SlopeStatisticsPtr>(channel("surface.slope_stats"), name());
  resurfacing_signal_ = std::make_shared<ConstantSignal<FacetField<double>>>(FacetField<double>{});
  class_signal_ = std::make_shared<ConstantSignal<FacetField<double>>>(FacetField<double>{});
  bus.publish<FacetField<double>>(channel("surface.expected_resurfacing"), name(), resurfacing_signal_);
  bus.publish<FacetField<double>>(channel("surface.slope_class"), name(), class_signal_);
}

// The units' drive: each facet's patch-frame acceleration at every sync time, as a tape file in
// this rank's own folder (every rank computed the same dynamics).
std::string ResurfacingStudy::write_tape() const {
  const BodyModel& b = *body_.value();
  std::vector<double> times;
  for (double t = ctx_.t_start; t < ctx_.t_stop - 1e-9; t += ctx_.sync) times.push_back(t);
  times.push_back(ctx_.t_stop);
  const FacetField<Vec3> a0 = accel_.at(times.front());
  std::vector<PatchFrame> frames(b.facet_count());
  for (size_t i = 0; i < frames.size(); ++i) frames[i] = patch_frame(b.normals[i], a0[i]);
  std::string path = ctx_.out_dir + "/study_tape.bin";
  TapeWriter w(path, frames);
  std::vector<Vec3> row(frames.size());
  for (double t : times) {
    FacetField<Vec3> a = accel_.at(t);
    for (size_t i = 0; i < row.size(); ++i) row[i] = frames[i].to_patch(a[i]);
    w.append(t, row);
  }
  w.close();
  return path;
}

void ResurfacingStudy::finalize() {
  const BodyModel& body = *body_.value();
  const SlopeStatistics& st = *stats_.value();
  const size_t n = body.facet_count();
  std::vector<double> slope(n), change(n);
  std::vector<std::uint8_t> lofting(n);
  for (size_t i = 0; i < n; ++i) {
    slope[i] = st[i].initial_slope * kDeg;
    change[i] = st[i].max_change * kDeg;
    lofting[i] = st[i].lofting_ever;
  }
  PatchSelectionOptions sel;
  sel.count = static_cast<size_t>(params_.integer("patches"));
  sel.friction_angle_deg = params_.real("friction_angle") * kDeg;
  sel.seed = static_cast<std::uint64_t>(params_.integer("selection_seed"));
  PatchSelection chosen = select_patches(slope, change, body.areas, lofting, sel);
  if (!chosen.note.empty()) log(name() + ": " + chosen.note);
  units_ = chosen.facets.size();

  const std::string shared = ctx_.shared_dir.empty() ? ctx_.out_dir : ctx_.shared_dir;
  const std::string units_dir = shared + "/patches";
  fs::create_directories(units_dir);
  Tape tape = Tape::read(write_tape());
  dem::PatchProtocol protocol = patch_protocol_from(params_, shared);
  protocol.threads = 1;  // units are the parallel grain here; results do not depend on it

  auto unit_spec = [&](size_t k) {
    PatchUnitSpec spec;
    spec.protocol = protocol;
    spec.facet = chosen.facets[k];
    spec.out_dir = units_dir;
    spec.snapshot_interval = params_.real("snapshot_interval");
    spec.top_layer_factor = params_.real("top_layer");
    spec.initial_slope_deg = slope[spec.facet];
    spec.max_slope_change_deg = change[spec.facet];
    return spec;
  };
  // Each unit's inputs, so that only results of the same inputs count as finished.
  std::vector<std::string> keys(units_);
  for (size_t k = 0; k < units_; ++k) keys[k] = unit_key(unit_spec(k), tape);
  // This rank's units, round-robin, the finished ones left out.
  std::vector<size_t> mine;
  for (size_t k = 0; k < units_; ++k) {
    PatchUnitResult done;
    if (static_cast<int>(k % ctx_.ranks) == ctx_.rank && !read_patch_result(units_dir, chosen.facets[k], keys[k], &done))
      mine.push_back(k);
  }
  int workers = static_cast<int>(params_.integer("unit_threads"));
  if (workers <= 0) workers = std::max(1, omp_get_max_threads());
  workers = std::min<int>(workers, std::max<size_t>(1, mine.size()));
  log(name() + ": " + std::to_string(units_) + " patches, " + std::to_string(units_ - mine.size()) +
      " finished earlier or on other ranks, " + std::to_string(mine.size()) + " to run here on " +
      std::to_string(workers) + " threads");

  Progress progress(name(), ctx_.quiet);
  if (!mine.empty())
    dem::ensure_bed(protocol, units_dir, nullptr, [this](const std::string& s) { log(name() + ": " + s); },
                    [&progress](const std::string& detail) { progress.update(0.0, detail); });
  std::atomic<size_t> next{0}, done{0}, failed{0}, running{0};
  std::mutex mu;
  std::vector<std::string> errors;
  auto wall0 = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (size_t j; (j = next++) < mine.size();) {
      size_t k = mine[j];
      const PatchUnitSpec spec = unit_spec(k);
      ++running;
      try {
        run_patch_unit(spec, tape);
        ++done;
      } catch (const std::exception& e) {
        ++failed;
        std::lock_guard<std::mutex> lock(mu);
        errors.push_back("patch " + std::to_string(spec.facet) + ": " + e.what());
      }
      --running;
      std::lock_guard<std::mutex> lock(mu);
      char detail[128];
      std::snprintf(detail, sizeof detail, "units done %zu/%zu, running %zu, failed %zu", done.load(), mine.size(),
                    running.load(), failed.load());
      progress.update(double(done + failed) / mine.size(), detail);
    }
  };
  {
    std::vector<std::thread> pool;
    for (int w = 0; w < workers; ++w) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  progress.done();
  computed_ = done;
  failed_ = failed;
  unit_wall_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!errors.empty())
    throw RunError(name() + ": " + std::to_string(errors.size()) + " of " + std::to_string(mine.size()) +
                   " patches failed (rerun to retry them; finished ones are kept). First: " + errors.front());
  if (ctx_.barrier) ctx_.barrier();

  // Every unit's result (all ranks wrote to the shared folder).
  std::vector<PatchResult> results;
  std::string csv = "facet,initial_slope_deg,max_slope_change_deg,resurfaced_pct,moved_count\n";
  for (size_t k = 0; k < units_; ++k) {
    PatchUnitResult r;
    size_t f = chosen.facets[k];
    if (!read_patch_result(units_dir, f, keys[k], &r))
      throw RunError(name() + ": patch " + std::to_string(f) + " has no result (did a rank fail?); rerun to finish it");
    results.push_back({slope[f], change[f], r.resurfaced_pct});
    char row[160];
    std::snprintf(row, sizeof row, "%zu,%.9g,%.9g,%.9g,%ld\n", f, slope[f], change[f], r.resurfaced_pct, r.moved);
    csv += row;
  }
  BinTable bins = bin_patch_results(results);
  result_ = extrapolate(bins, slope, change, body.areas, lofting);
  FacetField<double> cls(n);
  for (size_t i = 0; i < n; ++i) cls[i] = result_.facet_class[i];
  resurfacing_signal_->set(result_.facet_pct);
  class_signal_->set(cls);
  if (ctx_.rank != 0) return;  // rank 0 writes the study's files
  write_file_atomic(ctx_.out_dir + "/patches.csv", csv);
  write_bins_csv(ctx_.out_dir + "/bins.csv", bins);
  Json summary = result_.to_json();
  summary["patches"] = units_;
  summary["patches_computed_in_this_run"] = computed_;
  summary["orientation"] = fs::path(ctx_.out_dir).filename().string();
  write_file_atomic(ctx_.out_dir + "/summary.json", json_text(summary));
  write_file_atomic(ctx_.out_dir + "/orientation.rows.csv",
                    orientations_csv_header() + orientations_csv_rows(fs::path(ctx_.out_dir).filename().string(), result_));
  // The map of expected resurfacing (both hemispheres) is drawn from this small table.
  std::string map = "facet,cx_m,cy_m,cz_m,area_m2,initial_slope_deg,expected_resurfacing_pct\n";
  for (size_t i = 0; i < n; ++i) {
    char row[200];
    const Vec3& c = body.centroids[i];
    std::snprintf(row, sizeof row, "%zu,%.6f,%.6f,%.6f,%.6f,%.6f,%.6g\n", i, c.x(), c.y(), c.z(), body.areas[i], slope[i],
                  result_.facet_pct[i]);
    map += row;
  }
  write_file_atomic(ctx_.out_dir + "/resurfacing_map.csv", map);
  for (const std::string& note :
       {plot("plot_bins.py", {ctx_.out_dir + "/bins.csv", ctx_.out_dir + "/bins.png"}),
        plot("plot_resurfacing_map.py", {ctx_.out_dir + "/resurfacing_map.csv", ctx_.out_dir + "/resurfacing_map.png"})})
    if (!note.empty()) log(name() + ": " + note);
}

void ResurfacingStudy::after_sweep(const std::string& root, const std::vector<std::string>& case_dirs) {
  std::string out = orientations_csv_header();
  size_t found = 0;
  for (const auto& dir : case_dirs) {
    std::ifstream f(dir + "/orientation.rows.csv");
    std::string line;
    if (!std::getline(f, line)) continue;  // header
    ++found;
    while (std::getline(f, line)) out += line + "\n";
  }
  if (found == 0) return;
  write_file_atomic(root + "/orientations.csv", out);
  plot("plot_orientations.py", {root + "/orientations.csv", root + "/orientations.png"});
}

std::vector<std::string> ResurfacingStudy::summary() const {
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%s: global expected resurfaced fraction %.3f %% of the surface (%zu patches, %zu computed now in %.1f s)",
                name().c_str(), result_.global_pct, units_, computed_, unit_wall_s_);
  std::vector<std::string> out{buf};
  for (int c = 0; c < 3; ++c) {
    const auto& k = result_.classes[c];
    std::snprintf(buf, sizeof buf, "%s:   %-4s slopes: mean %.3f %%, std %.3f %%, %.1f %% of facets at >= 3 %%", name().c_str(),
                  slope_class_name(c), k.mean_pct, k.std_pct, 100 * k.frac_ge_threshold);
    out.push_back(buf);
  }
  out.push_back("wrote " + ctx_.out_dir + "/bins.csv, bins.png, summary.json, patches.csv, resurfacing_map.png");
  return out;
}

std::vector<std::pair<std::string, double>> ResurfacingStudy::summary_values() const {
  std::vector<std::pair<std::string, double>> v{{"global_pct", result_.global_pct}, {"patches", double(units_)}};
  for (int c = 0; c < 3; ++c) {
    std::string k = slope_class_name(c);
    v.emplace_back(k + "_mean_pct", result_.classes[c].mean_pct);
    v.emplace_back(k + "_std_pct", result_.classes[c].std_pct);
    v.emplace_back(k + "_frac_ge3", result_.classes[c].frac_ge_threshold);
  }
  return v;
}

TIDESURF_REGISTER(ResurfacingStudy)

}  // namespace tidesurf
