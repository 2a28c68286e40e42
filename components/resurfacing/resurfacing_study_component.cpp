#include "components/resurfacing/resurfacing_study_component.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <functional>
#include <map>
#include <memory>

#include "components/dem/patch/patch_parameters.hpp"
#include "components/dem/patch/patch_unit.hpp"
#include "components/output/plot_script.hpp"
#include "components/output/vtk_surface_writer.hpp"
#include "components/resurfacing/adaptive_sampling.hpp"
#include "components/resurfacing/response_table.hpp"
#include "components/resurfacing/spot_checks.hpp"
#include "components/resurfacing/study_cost.hpp"
#include "components/resurfacing/surface_arrays.hpp"
#include "framework/angles.hpp"
#include "framework/json.hpp"
#include "framework/registry.hpp"
#include "framework/runner.hpp"
#include "framework/sweep.hpp"
#include "framework/units.hpp"
#include "framework/work_units.hpp"

namespace tidesurf {

namespace fs = std::filesystem;

namespace {

const char* kFacetsFile = "study_facets.vtp";
const char* kTapeFile = "study_tape.bin";
const std::vector<std::string> kFacetArrays = {"area_m2", "initial_slope_deg", "max_slope_change_deg", "a0_mps2",
                                               "lofting", "cx_m", "cy_m", "cz_m"};

// Draw a figure with one of scripts/plots/*.py; a missing plotting stack is a note, not a failure.
std::string plot(const std::string& script, const std::vector<std::string>& args) {
  const std::string why = run_plot_script(plots_dir() + "/" + script, args);
  return why.empty() ? "" : "figure skipped: " + why;
}

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// The command line of this process (Linux: /proc/self/cmdline), for the table's provenance.
std::string command_line() {
  std::ifstream f("/proc/self/cmdline", std::ios::binary);
  std::string s((std::istreambuf_iterator<char>(f)), {});
  for (char& c : s)
    if (c == '\0') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

/// One orientation of the study: its name and the folder its case wrote.
struct StudyCase {
  std::string name, dir;
};

/// A case's facets as collected (study_facets.vtp).
struct CaseFacets {
  std::vector<double> area, slope, change, a0, cx, cy, cz;
  std::vector<std::uint8_t> lofting;
};

CaseFacets read_case_facets(const StudyCase& c) {
  const auto a = read_cell_arrays(c.dir + "/" + kFacetsFile, kFacetArrays);
  CaseFacets f;
  f.area = a[0], f.slope = a[1], f.change = a[2], f.a0 = a[3];
  for (double v : a[4]) f.lofting.push_back(v != 0 ? 1 : 0);
  f.cx = a[5], f.cy = a[6], f.cz = a[7];
  return f;
}

struct StudySettings {
  std::size_t budget = 0;
  double pilot_fraction = 0.3;
  std::uint64_t seed = 1;
  double friction_angle_deg = dem::kSeedFrictionAngleDeg;
  int threads = 1;
  std::size_t replicates = 2000;
  double threshold_pct = 3.0;
  std::string patch_store;  ///< folder of finished patch results kept beside the run folder ("" : none)
  bool finished_only = false;  ///< an interim table: the pilot's finished patches, none computed
};

// The small files of a finished unit that the patch store keeps (no beds, dumps or snapshots).
const char* kStoredFiles[] = {"result.json", "moved.csv"};

/// Copy a finished unit's small files into the store, result.json last (its presence means
/// finished, as in the run folder).
void store_patch(const std::string& unit_dir, const std::string& store_dir) {
  fs::create_directories(store_dir);
  for (int k = 1; k >= 0; --k) {
    const std::string from = unit_dir + "/" + kStoredFiles[k];
    if (!fs::exists(from)) continue;
    std::ifstream in(from, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    write_file_atomic(store_dir + "/" + kStoredFiles[k], text);
  }
}

StudySettings settings_of(const Parameters& p) {
  StudySettings s;
  s.budget = static_cast<std::size_t>(p.integer("patches"));
  s.pilot_fraction = p.real("pilot_fraction");
  s.seed = static_cast<std::uint64_t>(p.integer("selection_seed"));
  s.friction_angle_deg = rad_to_deg(p.real("friction_angle"));
  s.threads = static_cast<int>(p.integer("unit_threads"));
  if (s.threads <= 0) s.threads = std::max(1, omp_get_max_threads());
  s.replicates = static_cast<std::size_t>(p.integer("bootstrap"));
  if (p.has("patch_store")) s.patch_store = p.string("patch_store");
  s.finished_only = p.boolean("finished_only");
  return s;
}

/// The response table and how it came to be in this run.
struct TableRun {
  ResponseTable table;
  std::size_t computed = 0;  ///< patches computed in this run (0: found or named)
  std::string origin;        ///< "computed", "found", "named", "interim"
  bool interim = false;      ///< a view of a table still being computed (finished_only, or named and so marked)
};

/// A unit of the table: pool facet of some case.
struct PoolEntry {
  std::size_t case_index = 0, facet = 0;
  double a0 = 0;
};

/// Units at once on this rank, split over the ranks of the run.
WorkUnitsOptions units_options(const std::string& label, int threads, const RunContext& ctx) {
  WorkUnitsOptions wo;
  wo.label = label;
  wo.threads = threads;
  wo.rank = ctx.rank, wo.ranks = ctx.ranks;
  wo.barrier = ctx.barrier;
  wo.quiet = ctx.quiet;
  return wo;
}

/// What an interim table's response.json says it holds (the counts), for the console.
std::string interim_text(const Json& provenance) {
  const Json protocol = provenance.value("protocol", Json::object());
  return protocol.value("interim", std::string("the pilot's finished patches only"));
}

Json dem_json(const std::vector<std::pair<std::string, std::string>>& dem) {
  Json j = Json::object();
  for (const auto& [k, v] : dem) j[k] = v;
  return j;
}

TableRun response_stage(const std::string& root, const std::vector<StudyCase>& cases, const Parameters& params,
                        const RunContext& ctx, const std::function<void(const std::string&)>& log) {
  const auto dem = dem_parameters(params);
  TableRun run;
  if (params.has("response_table")) {
    run.table = load_response_table(params.string("response_table"), dem);
    run.origin = "named";
    run.interim = run.table.provenance.value("interim", false);  // a committed view of a table being built
    log("response table " + run.table.dir + " (named by the scenario, DEM digest " + run.table.digest + "): " +
        std::to_string(run.table.patches.size()) + " patches, 0 computed" +
        (run.interim ? "; an interim table (" + interim_text(run.table.provenance) + ")" : ""));
    return run;
  }
  const std::string dir = root + "/response";
  const StudySettings set = settings_of(params);
  // An interim table left in the run folder is a view, never the finished table.
  const bool interim_found =
      response_table_exists(dir) && read_json_file(dir + "/response.json").value("interim", false);
  if (interim_found && !set.finished_only) log("response table " + dir + ": an interim table of an earlier run, not taken");
  if (response_table_exists(dir) && !interim_found) {  // finished: more than an interim view could give
    run.table = load_response_table(dir, dem);
    run.origin = "found";
    log("response table " + dir + " finished earlier (DEM digest " + run.table.digest + "): " +
        std::to_string(run.table.patches.size()) + " patches, 0 computed");
    return run;
  }
  // The pool: every facet of every orientation that can be simulated.
  std::vector<PoolFacet> pool;
  std::vector<PoolEntry> where;
  std::size_t lofting = 0, above_cap = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const CaseFacets f = read_case_facets(cases[c]);
    for (std::size_t i = 0; i < f.area.size(); ++i) {
      if (f.lofting[i] || !std::isfinite(f.slope[i]) || !std::isfinite(f.change[i])) {
        ++lofting;
        continue;
      }
      if (!(f.slope[i] < set.friction_angle_deg)) {
        ++above_cap;
        continue;
      }
      pool.push_back({f.slope[i], f.change[i], f.area[i]});
      where.push_back({c, i, f.a0[i]});
    }
  }
  if (pool.empty())
    throw RunError("study: no facet of the " + std::to_string(cases.size()) + " orientations can be simulated (" +
                   std::to_string(lofting) + " lofting, " + std::to_string(above_cap) +
                   " at or above the friction angle)");
  SamplingOptions so;
  so.budget = set.budget;
  so.pilot_fraction = set.pilot_fraction;
  so.seed = set.seed;
  PatchSampler sampler(pool, so);

  if (!set.patch_store.empty()) check_patch_store(set.patch_store, dem, ctx.rank == 0);
  fs::create_directories(dir + "/units");
  dem::PatchProtocol protocol = patch_protocol_from(params, dir);
  protocol.threads = 1;  // units are the parallel grain here; results do not depend on it
  auto case_of = [&](std::size_t k) -> const std::string& { return cases[where[k].case_index].name; };
  const long bed_seeds = params.integer("bed_seeds");
  auto unit_name = [&](std::size_t k) {
    std::string name = "patch " + case_of(k) + "/" + std::to_string(where[k].facet);
    if (bed_seeds > 1)  // which of the beds (bed_seeds) it runs on
      name += " (bed " + std::to_string(patch_bed_seed(protocol.seed, bed_seeds, case_of(k), where[k].facet)) + ")";
    return name;
  };
  auto spec_of = [&](std::size_t k) {
    return study_unit_spec(params, dir, case_of(k), where[k].facet, pool[k].initial_slope_deg,
                           pool[k].slope_variation_deg);
  };

  std::vector<ResponsePatch> patches;
  std::vector<double> round0_results;
  std::vector<std::size_t> rounds;
  const double wall0 = omp_get_wtime();
  std::size_t pilot_drawn = 0;
  for (int r = 0; r < (set.finished_only ? 1 : 2); ++r) {
    std::vector<std::size_t> units = sampler.round(r, round0_results);
    if (r == 0) pilot_drawn = units.size();
    if (units.empty()) {
      rounds.push_back(0);
      continue;
    }
    // The drives of this round's units only: a whole tape per orientation would not fit 33 times.
    std::map<std::size_t, FacetHistory> history;
    for (std::size_t c = 0; c < cases.size(); ++c) {
      bool needed = false;
      for (std::size_t k : units) needed = needed || where[k].case_index == c;
      if (!needed) continue;
      const Tape tape = Tape::read(cases[c].dir + "/" + kTapeFile);
      for (std::size_t k : units)
        if (where[k].case_index == c) history[k] = tape.facet_history(where[k].facet);
    }
    std::vector<std::string> keys(units.size());
    for (std::size_t u = 0; u < units.size(); ++u) keys[u] = unit_key(spec_of(units[u]), history.at(units[u]));
    // A unit is finished when the store or the run folder holds its result for these inputs
    // (both lambdas read `units` and `keys` as they are when called).
    auto result_of = [&](std::size_t u, PatchUnitResult* res) {
      return find_finished_patch(set.patch_store, case_of(units[u]), spec_of(units[u]), keys[u], res);
    };
    auto finished = [&](std::size_t u) {
      PatchUnitResult done;
      return result_of(u, &done);
    };
    if (set.finished_only) {  // keep the drawn units already finished, in draw order; run none
      std::vector<std::size_t> kept_units;
      std::vector<std::string> kept_keys;
      for (std::size_t u = 0; u < units.size(); ++u)
        if (finished(u)) {
          kept_units.push_back(units[u]);
          kept_keys.push_back(keys[u]);
        }
      log("response table, interim (finished_only): " + std::to_string(kept_units.size()) + " of the pilot's " +
          std::to_string(units.size()) + " patches are finished; none is computed, the adaptive round waits for the "
          "whole pilot");
      if (kept_units.empty())
        throw RunError("study: finished_only: none of the pilot's " + std::to_string(units.size()) +
                       " patches is finished in " + (set.patch_store.empty() ? dir : set.patch_store + " or " + dir) +
                       " for these inputs; run the table without finished_only first");
      units = kept_units;
      keys = kept_keys;
    }
    rounds.push_back(units.size());
    // With shared tilted beds, the first unit of each group runs before the others of it.
    std::vector<Vec3> a0(units.size());
    for (std::size_t u = 0; u < units.size(); ++u) a0[u] = history.at(units[u]).a.front();
    std::vector<std::vector<std::size_t>> batches = tilted_bed_batches(protocol, a0);
    // Run order (results do not depend on it; a table built over many sessions does): the first
    // patch of every bin before any bin's second, steepest first, where the answer lives.
    std::vector<std::size_t> rank_in_bin(units.size());
    std::map<int, std::size_t> seen;
    for (std::size_t u = 0; u < units.size(); ++u) rank_in_bin[u] = seen[sampler.bin_of(units[u])]++;
    for (auto& batch : batches)
      std::stable_sort(batch.begin(), batch.end(), [&](std::size_t a, std::size_t b) {
        const PoolFacet &fa = pool[units[a]], &fb = pool[units[b]];
        if (rank_in_bin[a] != rank_in_bin[b]) return rank_in_bin[a] < rank_in_bin[b];
        if (fa.initial_slope_deg != fb.initial_slope_deg) return fa.initial_slope_deg > fb.initial_slope_deg;
        return fa.slope_variation_deg > fb.slope_variation_deg;
      });
    if (set.finished_only) batches.clear();  // nothing to run
    const FacetHistory& h0 = history.begin()->second;
    const PatchCost cost = estimate_patch_cost(protocol, h0.t.back() - h0.t.front());
    for (std::size_t b = 0; b < batches.size(); ++b) {
      const auto& batch = batches[b];
      WorkUnitsOptions wo = units_options("study", set.threads, ctx);
      // The time left before a unit has finished (a unit of the second batch reuses a tilted bed).
      std::vector<double> batch_walls, earlier_walls;
      for (std::size_t u : batch) {
        PatchUnitResult res;
        if (result_of(u, &res)) batch_walls.push_back(res.wall_s);
      }
      for (const ResponsePatch& p : patches) earlier_walls.push_back(p.wall_s);
      const UnitTimeGuess guess = guess_unit_time(
          cost, batches.size() > 1 && b == 1 ? cost.encounter_core_s() : cost.patch_core_s(), batch_walls, earlier_walls);
      wo.unit_seconds = guess.seconds;
      wo.unit_basis = guess.basis;
      wo.before_first = [&](const std::function<void(const std::string&)>& progress) {
        dem::ensure_bed(protocol, dir + "/units", nullptr, log, progress);
      };
      const std::size_t todo = units_to_run(batch.size(), ctx.rank, ctx.ranks, [&](std::size_t i) { return finished(batch[i]); }).size();
      log("response table, round " + std::to_string(r) + (batches.size() > 1 ? (b ? " (sharing tilted beds)" : " (building tilted beds)") : "") +
          ": " + std::to_string(batch.size()) + " patches, " + std::to_string(batch.size() - todo) +
          " finished earlier or on other ranks, " + std::to_string(todo) + " to run here on " +
          std::to_string(std::max(1, std::min<int>(set.threads, static_cast<int>(std::max<std::size_t>(todo, 1))))) + " threads");
      const WorkUnitsReport rep = run_work_units(
          batch.size(), [&](std::size_t i) { return finished(batch[i]); },
          [&](std::size_t i) {
            const std::size_t k = units[batch[i]];
            const PatchUnitSpec spec = spec_of(k);
            dem::PatchCallbacks cb;
            if (!ctx.quiet) cb.progress = dem::progress_every(5.0, unit_name(k), log);
            run_patch_unit(spec, history.at(k), cb);
            if (!set.patch_store.empty())
              store_patch(patch_dir(spec.out_dir, spec.facet), patch_dir(set.patch_store + "/" + case_of(k), spec.facet));
          },
          [&](std::size_t i) { return unit_name(units[batch[i]]); }, wo);
      run.computed += rep.ran;
      if (!rep.errors.empty())
        throw RunError("study: " + std::to_string(rep.errors.size()) + " of " + std::to_string(batch.size()) +
                       " patches failed (rerun to retry them; finished ones are kept). First: " + rep.errors.front());
    }
    // Every rank reads every result (all wrote to the shared folder).
    for (std::size_t u = 0; u < units.size(); ++u) {
      const PatchUnitSpec spec = spec_of(units[u]);
      PatchUnitResult res;
      if (!result_of(u, &res))
        throw RunError("study: patch " + spec.out_dir + "/patch_" + std::to_string(spec.facet) +
                       " has no result (did a rank fail?); rerun to finish it");
      const PoolEntry& e = where[units[u]];
      patches.push_back({cases[e.case_index].name, e.facet, spec.initial_slope_deg, spec.max_slope_change_deg, e.a0,
                         res.moved, res.resurfaced_pct, res.first_motion_s, res.most_moving_s, res.wall_s, keys[u]});
      if (r == 0) round0_results.push_back(res.resurfaced_pct);
    }
  }
  run.origin = set.finished_only ? "interim" : "computed";
  run.interim = set.finished_only;
  run.table.dir = dir;
  run.table.digest = dem_digest(dem);
  run.table.patches = patches;
  run.table.bins = bin_response(patches, BinEdges::study());
  Json& j = run.table.provenance = Json::object();
  if (set.finished_only) j["interim"] = true;  // here: a key added after `Json& p` below would move p (ordered map)
  j["dem_digest"] = run.table.digest;
  j["dem_parameters"] = Json::object();
  for (const auto& [k, v] : params.resolved())
    for (const auto& d : dem)
      if (d.first == k) j["dem_parameters"][k] = v;
  j["dem_parameters_si"] = dem_json(dem);
  Json& p = j["protocol"];
  p["patches"] = patches.size();
  p["budget"] = set.budget;
  p["rounds"] = Json(rounds);
  p["pilot_fraction"] = set.pilot_fraction;
  if (set.finished_only) {
    p["interim"] = "finished_only: " + std::to_string(patches.size()) + " of the pilot's " + std::to_string(pilot_drawn) +
                   " patches (of a budget of " + std::to_string(set.budget) + "), none computed; bins hold fewer "
                   "patches than the finished table will";
  }
  p["selection_seed"] = set.seed;
  p["friction_angle_deg"] = set.friction_angle_deg;
  p["allocation"] = "pilot (at least two per bin), then greedy Neyman n_b ~ W_b S_b (adaptive_sampling.hpp)";
  p["slope_edges_deg"] = Json(run.table.bins.edges.slope_deg);
  p["variation_edges_deg"] = Json(run.table.bins.edges.dslope_deg);
  p["pool_facets"] = pool.size();
  p["pool_lofting"] = lofting;
  p["pool_at_or_above_friction_angle"] = above_cap;
  p["patches_clamped_into_edge_bins"] = run.table.bins.clamped;
  Json names = Json::array();
  for (const auto& c : cases) names.push_back(c.name);
  p["orientations"] = names;
  j["engine"] = version_string();
  j["date_utc"] = utc_now();
  j["command_line"] = command_line();
  j["wall_time_s"] = omp_get_wtime() - wall0;
  if (ctx.rank == 0) {
    write_file_atomic(dir + "/patches.csv", patches_csv(patches));
    write_bins_csv(dir + "/bins.csv", run.table.bins);
    for (const std::string& note : {plot("plot_bins.py", {dir + "/bins.csv", dir + "/bins.png"}),
                                    plot("plot_motion_times.py", {dir + "/patches.csv", dir + "/motion_times.png"})})
      if (!note.empty()) log(note);
    write_file_atomic(dir + "/response.json", json_text(j));  // last: its presence means finished
  }
  if (ctx.barrier) ctx.barrier();
  log("response table " + dir + " (DEM digest " + run.table.digest + "): " + std::to_string(patches.size()) +
      " patches, " + std::to_string(run.computed) + " computed in this run");
  return run;
}

/// study.resurfacing's spot_checks: a few of the table's patches, from its most active bins,
/// rerun live in DIR/response/spot_checks/ (removed first: never read back) and set beside
/// the table's result for the same patch and its bin (spot_checks.hpp). Returns the console lines.
std::vector<std::string> spot_check_stage(const std::string& root, const std::vector<StudyCase>& cases,
                                          const TableRun& run, const Parameters& params, const RunContext& ctx,
                                          const std::function<void(const std::string&)>& log) {
  const auto wanted = static_cast<std::size_t>(params.integer("spot_checks"));
  if (wanted == 0) return {};
  const std::string base = root + "/response/spot_checks";
  const StudySettings set = settings_of(params);
  std::vector<SpotCheck> checks;
  std::vector<PatchUnitSpec> specs;
  std::vector<FacetHistory> histories;
  std::vector<std::string> keys, names;
  std::vector<std::size_t> live;  // the checks that run
  std::map<std::string, Tape> tapes;  // each orientation's drive, read once
  // Only this run's orientations have the drive tapes a rerun needs.
  auto in_this_run = [&](const ResponsePatch& p) {
    return std::any_of(cases.begin(), cases.end(), [&](const StudyCase& sc) { return sc.name == p.orientation; });
  };
  for (std::size_t k : spot_check_patches(run.table, wanted, in_this_run)) {
    SpotCheck c;
    c.patch = run.table.patches[k];
    c.bin = run.table.bins.bins[response_bin(run.table.bins, c.patch)];
    const auto it = std::find_if(cases.begin(), cases.end(), [&](const StudyCase& sc) { return sc.name == c.patch.orientation; });
    if (it == cases.end()) {
      c.why_not = "its orientation '" + c.patch.orientation + "' is not among this run's";
    } else {
      auto t = tapes.find(it->name);
      if (t == tapes.end()) t = tapes.emplace(it->name, Tape::read(it->dir + "/" + kTapeFile)).first;
      const Tape& tape = t->second;
      if (c.patch.facet >= tape.facet_count()) {
        c.why_not = "facet " + std::to_string(c.patch.facet) + " is beyond this run's " +
                    std::to_string(tape.facet_count()) + " facets";
      } else {
        PatchUnitSpec spec = study_unit_spec(params, root + "/response", it->name, c.patch.facet,
                                             c.patch.initial_slope_deg, c.patch.slope_variation_deg);
        spec.out_dir = base + "/" + it->name;
        histories.push_back(tape.facet_history(c.patch.facet));
        keys.push_back(unit_key(spec, histories.back()));
        c.same_inputs = keys.back() == c.patch.unit_key;
        if (ctx.rank == 0) fs::remove_all(patch_dir(spec.out_dir, spec.facet));
        specs.push_back(spec);
        names.push_back("spot check " + it->name + "/" + std::to_string(spec.facet));
        live.push_back(checks.size());
      }
    }
    checks.push_back(c);
  }
  if (ctx.barrier) ctx.barrier();
  if (!live.empty()) {
    log("spot checks: " + std::to_string(live.size()) + " of the table's patches rerun live from its most active bins");
    dem::PatchProtocol protocol = specs.front().protocol;
    WorkUnitsOptions wo = units_options("spot checks", set.threads, ctx);
    wo.before_first = [&](const std::function<void(const std::string&)>& progress) {
      dem::ensure_bed(protocol, base, nullptr, log, progress);
    };
    const WorkUnitsReport rep = run_work_units(
        live.size(), [](std::size_t) { return false; },
        [&](std::size_t i) {
          dem::PatchCallbacks cb;
          if (!ctx.quiet) cb.progress = dem::progress_every(10.0, names[i], log);
          run_patch_unit(specs[i], histories[i], cb);
        },
        [&](std::size_t i) { return names[i]; }, wo);
    if (!rep.errors.empty())
      throw RunError("study: " + std::to_string(rep.errors.size()) + " spot checks failed. First: " + rep.errors.front());
    for (std::size_t i = 0; i < live.size(); ++i) {
      PatchUnitResult res;
      if (!read_patch_result(specs[i].out_dir, specs[i].facet, keys[i], &res))
        throw RunError("study: spot check " + patch_dir(specs[i].out_dir, specs[i].facet) + " has no result");
      SpotCheck& c = checks[live[i]];
      c.ran = true;
      c.live_moved = res.moved;
      c.live_resurfaced_pct = res.resurfaced_pct;
      c.live_wall_s = res.wall_s;
    }
  }
  std::vector<std::string> lines;
  if (checks.empty())
    lines.push_back("spot checks: none (the table has no patch with a finite result)");
  for (const auto& c : checks) lines.push_back(spot_check_line(c));
  if (ctx.rank == 0) {
    fs::create_directories(base);
    write_file_atomic(base + "/spot_checks.csv", spot_checks_csv(checks));
  }
  return lines;
}

/// One orientation mapped onto the table.
struct OrientationMap {
  ResurfacingSummary summary;
  std::vector<Interval> intervals;  ///< global, then the classes low, mid, high
  std::vector<std::string> lines;   ///< console summary
};

OrientationMap map_orientation(const TableRun& run, const StudyCase& c, const StudySettings& set, const RunContext& ctx,
                               bool write_surface) {
  const CaseFacets f = read_case_facets(c);
  OrientationMap m;
  const BinTable& bins = run.table.bins;
  m.summary = extrapolate(bins, f.slope, f.change, f.area, f.lofting);
  std::vector<PatchResult> results;
  for (const auto& p : run.table.patches) results.push_back({p.initial_slope_deg, p.slope_variation_deg, p.resurfaced_pct});
  std::vector<std::vector<double>> weights{bin_weights(m.summary, f.area, -1)};
  for (int k = 0; k < 3; ++k) weights.push_back(bin_weights(m.summary, f.area, k));
  m.intervals = bootstrap_weighted_means(bins, samples_by_bin(bins, results), weights, set.replicates, set.seed);
  char buf[400];
  std::snprintf(buf, sizeof buf, "%s: global expected resurfaced fraction %s (%zu patches in the table%s, %zu computed now)",
                c.name.c_str(), format_interval(m.intervals[0]).c_str(), run.table.patches.size(),
                run.interim ? ": an interim table, the pilot's finished patches only" : "", run.computed);
  std::string global = buf;
  if (m.summary.area_frac_zero_filled > 0) {  // the global mean counts those zeros as if measured
    std::snprintf(buf, sizeof buf, "; %.0f %% of the area in slope rows without a patch (0 there, not measured)",
                  100 * m.summary.area_frac_zero_filled);
    global += buf;
  }
  m.lines.push_back(global);
  for (int k = 0; k < 3; ++k) {
    const auto& cs = m.summary.classes[k];
    std::snprintf(buf, sizeof buf, "%s:   %-4s slopes: mean %s, std %.3g %%, %.1f %% of facets at >= 3 %%", c.name.c_str(),
                  slope_class_name(k), format_interval(m.intervals[k + 1]).c_str(), cs.std_pct, 100 * cs.frac_ge_threshold);
    std::string line = buf;
    if (cs.area_frac_zero_filled > 0) {  // a zero there is the empty-bin rule, not a measurement
      std::snprintf(buf, sizeof buf, "; %.0f %% of its area in slope rows without a patch (0 by the empty-bin rule, not measured)",
                    100 * cs.area_frac_zero_filled);
      line += buf;
    }
    m.lines.push_back(line);
  }
  if (ctx.rank != 0) return m;
  Json s = m.summary.to_json();
  s["orientation"] = c.name;
  s["global_expected_resurfacing_pct_95"] = Json::array({number_or_null(m.intervals[0].lo), number_or_null(m.intervals[0].hi)});
  for (int k = 0; k < 3; ++k)
    s["classes"][slope_class_name(k)]["mean_pct_95"] =
        Json::array({number_or_null(m.intervals[k + 1].lo), number_or_null(m.intervals[k + 1].hi)});
  s["interval"] = "95 %, stratified bootstrap over the table's patches (" + std::to_string(set.replicates) +
                  " replicates, Rao-Wu rescaled; adaptive_sampling.hpp)";
  Json& t = s["response_table"];
  t["dem_digest"] = run.table.digest;
  t["folder"] = fs::absolute(run.table.dir).lexically_normal().string();
  t["origin"] = run.origin;
  t["interim"] = run.interim;
  t["patches"] = run.table.patches.size();
  t["patches_computed_in_this_run"] = run.computed;
  Json& b = s["binning"];
  b["rule"] = "facets and patches beyond the grid are clamped into its edge bins; an empty bin takes the nearest "
              "non-empty bin of its slope row (the mean of both when equally near), else 0";
  b["slope_edges_deg"] = Json(bins.edges.slope_deg);
  b["variation_edges_deg"] = Json(bins.edges.dslope_deg);
  b["patches_clamped"] = bins.clamped;
  b["facets_clamped"] = m.summary.clamped;
  b["facets_from_neighbour_bin"] = m.summary.from_neighbour;
  b["facets_zero_filled"] = m.summary.zero_filled;
  write_file_atomic(c.dir + "/summary.json", json_text(s));
  std::vector<double> cls(m.summary.facet_class.begin(), m.summary.facet_class.end());
  if (write_surface) {
    const std::string surface = c.dir + "/surface.vtp";
    write_with_cell_arrays(fs::exists(surface) ? surface : c.dir + "/" + kFacetsFile, surface,
                           {{"expected_resurfacing_pct", m.summary.facet_pct},
                            {"expected_resurfacing_se_pct", m.summary.facet_se_pct},
                            {"slope_class", cls}});
  }
  std::string map = "facet,cx_m,cy_m,cz_m,area_m2,initial_slope_deg,expected_resurfacing_pct,expected_resurfacing_se_pct\n";
  for (std::size_t i = 0; i < f.area.size(); ++i) {
    char row[240];
    std::snprintf(row, sizeof row, "%zu,%.6f,%.6f,%.6f,%.6f,%.6f,%.6g,%.6g\n", i, f.cx[i], f.cy[i], f.cz[i], f.area[i],
                  f.slope[i], m.summary.facet_pct[i], m.summary.facet_se_pct[i]);
    map += row;
  }
  write_file_atomic(c.dir + "/resurfacing_map.csv", map);
  const std::string note = plot("plot_resurfacing_map.py",
                                {c.dir + "/resurfacing_map.csv", c.dir + "/resurfacing_map.png", "--title",
                                 "Expected resurfacing, " + c.name + ": global " + format_interval(m.intervals[0])});
  if (!note.empty() && ctx.log) ctx.log(note);
  return m;
}

/// Across the orientations: orientations.csv/png, and per facet the probability of >= 3 % and
/// the mean expected resurfacing (DIR/surface.vtp, DIR/resurfacing_probability.csv/png,
/// DIR/resurfacing_mean.png).
void across_stage(const std::string& root, const std::vector<StudyCase>& cases, const std::vector<OrientationMap>& maps,
                  const StudySettings& set, const RunContext& ctx) {
  if (ctx.rank != 0) return;
  std::string rows = orientations_csv_header();
  std::vector<std::vector<double>> pct;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    rows += orientations_csv_rows(cases[c].name, maps[c].summary);
    pct.push_back(maps[c].summary.facet_pct);
  }
  write_file_atomic(root + "/orientations.csv", rows);
  std::vector<std::string> notes{plot("plot_orientations.py", {root + "/orientations.csv", root + "/orientations.png"})};
  const AcrossOrientations a = across_orientations(pct, set.threshold_pct);
  std::vector<double> counted(a.orientations_counted.begin(), a.orientations_counted.end());
  std::vector<double> prob_pct(a.probability_ge_threshold.size());
  for (std::size_t i = 0; i < prob_pct.size(); ++i) prob_pct[i] = 100 * a.probability_ge_threshold[i];
  write_with_cell_arrays(cases.front().dir + "/" + kFacetsFile, root + "/surface.vtp",
                         {{"probability_ge3_pct", prob_pct},
                          {"mean_expected_resurfacing_pct", a.mean_pct},
                          {"orientations_counted", counted}});
  const CaseFacets f = read_case_facets(cases.front());
  std::string csv = "facet,cx_m,cy_m,cz_m,area_m2,probability_ge3_pct,mean_expected_resurfacing_pct,orientations_counted\n";
  for (std::size_t i = 0; i < f.area.size(); ++i) {
    char row[240];
    std::snprintf(row, sizeof row, "%zu,%.6f,%.6f,%.6f,%.6f,%.6g,%.6g,%d\n", i, f.cx[i], f.cy[i], f.cz[i], f.area[i],
                  prob_pct[i], a.mean_pct[i], a.orientations_counted[i]);
    csv += row;
  }
  write_file_atomic(root + "/resurfacing_probability.csv", csv);
  notes.push_back(plot("plot_resurfacing_map.py",
                       {root + "/resurfacing_probability.csv", root + "/resurfacing_probability.png", "--column",
                        "probability_ge3_pct", "--label", "orientations with >= 3 % (%)", "--title",
                        "Probability over " + std::to_string(cases.size()) + " orientations of >= 3 % resurfacing"}));
  // The mean over orientations shows where resurfacing happens when no facet reaches 3 %.
  notes.push_back(plot("plot_resurfacing_map.py",
                       {root + "/resurfacing_probability.csv", root + "/resurfacing_mean.png", "--column",
                        "mean_expected_resurfacing_pct", "--label", "mean expected resurfaced area (%)", "--title",
                        "Expected resurfacing, mean over " + std::to_string(cases.size()) + " orientations"}));
  // The seed paper's statements beside this run, point by point (docs/results-apophis.md).
  notes.push_back(plot("seed_statements.py", {root, "--out", root + "/seed_statements.md"}));
  for (const auto& n : notes)
    if (!n.empty() && ctx.log) ctx.log(n);
}

}  // namespace

ComponentInfo ResurfacingStudy::info() {
  ComponentInfo i;
  i.type = "study.resurfacing";
  i.summary = "Stage 2: one DEM response table for every orientation (adaptive, with error bars), mapped onto each.";
  i.description =
      "Two steps with files between them. (1) The response table: `patches` DEM patches (a budget) sampled over the "
      "plane of initial slope (below `friction_angle`) and slope variation from the pooled facets of every "
      "orientation of the scenario (the cases of a sweep; a run without a sweep is one orientation), allocated "
      "where they most reduce the error of the global expected fraction (a pilot of `pilot_fraction`, at least two "
      "per bin, then n_b ~ bin area x bin spread; reproducible from `selection_seed`), run as work units "
      "(`unit_threads` at a time, split over the ranks under mpirun; finished units and tables are never "
      "recomputed). Written to DIR/response/: patches.csv, bins.csv (count, mean, std, standard error per bin: "
      "slope 0-35 deg by 5, variation -2 to +2 deg by 0.5), response.json (DEM parameters and their digest, "
      "protocol, engine revision, date, command line). `response_table` names an existing table instead; one of "
      "other DEM parameters is refused, naming them. (2) Maps: every facet takes its bin's mean (facets and patches "
      "beyond the grid clamped into the edge bins; an empty bin takes the nearest non-empty bin of its slope row, "
      "else 0; the counts are in summary.json), per orientation summary.json (global fraction and per slope class "
      "(low < 15, mid 15-30, high > 30 deg) mean with a 95 % bootstrap interval, std, fraction of facets at >= 3 %), "
      "surface.vtp arrays expected_resurfacing_pct and expected_resurfacing_se_pct (a sweep's cases; a single run "
      "publishes surface.expected_resurfacing for output.vtk_surface and writes resurfacing_map.csv), "
      "resurfacing_map.png; across a sweep's orientations DIR/orientations.csv/png and DIR/surface.vtp with "
      "probability_ge3_pct and mean_expected_resurfacing_pct per facet (DIR/resurfacing_probability.png, DIR/resurfacing_mean.png), and "
      "DIR/seed_statements.md: the seed paper's seven resurfacing statements beside this run, each with an interval "
      "and a verdict (scripts/plots/seed_statements.py). (3) With "
      "`spot_checks`, a few of the table's patches from its most active bins are rerun live and printed beside the "
      "table's result for the same patch and their bin's mean (DIR/response/spot_checks/).";
  auto& p = i.parameters;
  p.integer("patches", "655", "Patch budget of the response table (the seed study used 655).").range(1, 1e6);
  p.integer("selection_seed", "1", "Seed of the patch draw (and of the bootstrap).").at_least(0);
  p.integer("bed_seeds", "1", "Beds the table's patches are spread over: 1 puts every patch on the bed of `seed` "
            "(the seed paper: 'the same rectangular patch as the initial condition for all of our SSDEM models'); N > 1 "
            "gives each facet one of the beds seed .. seed + N - 1 (by a hash of orientation and facet), so the bins' "
            "spread and intervals include the bed-to-bed spread (five 4 x 4 m beds under one drive resurfaced 0.13-8.41 %, "
            "docs/accuracy-vs-speed.md) instead of one bed's bias. Each bed is built once and cached.")
      .range(1, 100);
  p.real("pilot_fraction", "1", "0.3", "Share of the budget spent before the spreads are known (at least two per bin).")
      .range(0.01, 1);
  p.real("friction_angle", "deg", format_quantity(deg_to_rad(dem::kSeedFrictionAngleDeg), "deg"), "Only facets with an initial slope below this are simulated.").range(1, 90);
  p.integer("unit_threads", "0", "DEM units run at once on this machine (0: one per core; each unit single-threaded).")
      .at_least(0);
  p.path("response_table", "", "An existing response table (its folder or response.json) to use instead of computing "
         "one; refused when its DEM digest is not this scenario's.").optional_value().existing();
  p.integer("bootstrap", "2000", "Bootstrap replicates of the 95 % intervals.").range(100, 1e6);
  p.path("patch_store", "", "A folder that keeps every finished patch's small files (result.json, moved.csv: no "
         "beds or dumps) under <orientation>/patch_<facet>/ (the orientation is the sweep case; a run without a sweep "
         "is named by its run folder), meant to be committed: a patch found there for the same inputs is not "
         "recomputed, so a table can be built across sessions (data/response/apophis_2029). A store belongs to one "
         "set of DEM parameters (its store.json); another is refused.")
      .optional_value();
  p.boolean("finished_only", "false", "Build the response table from the patches already finished (the patch store "
            "or the run folder) and compute none: an interim view of a table built across sessions. Only the pilot "
            "round enters (its later, adaptive round needs the whole pilot); response.json says `interim` with the "
            "counts, and a later run without this key computes the rest (it never takes an interim table as "
            "finished). Refused when no drawn patch is finished.");
  p.integer("spot_checks", "0", "After the table (computed, found, named or read from the patch store), rerun this many "
            "of its patches live, one from each of the bins with the highest mean, and "
            "print each beside the table's result for the same patch and the bin's mean and standard error "
            "(DIR/response/spot_checks/spot_checks.csv). The same inputs give the same bits, so a difference means "
            "another engine or machine arithmetic.").range(0, 20);
  declare_patch_parameters(p);
  i.inputs = {
      Port::reads(channels::body_model, "Facet areas and normals"),
      Port::reads(channels::surface_acceleration, "Net acceleration history (the units' drive)"),
      Port::reads(channels::surface_slope_stats, "Initial slope and maximum change per facet"),
  };
  i.outputs = {Port::writes(channels::surface_expected_resurfacing), Port::writes(channels::surface_slope_class)};
  i.is_output = true;
  i.after_sweep = &ResurfacingStudy::after_sweep;
  return i;
}

ResurfacingStudy::ResurfacingStudy(const Parameters& params, const RunContext& ctx) : Component(params, ctx) {
  patch_protocol_from(params, ctx.out_dir);  // validate the DEM parameters now, before any work
  if (params.has("response_table")) {  // a table of other DEM parameters is refused before any work
    try {
      load_response_table(params.string("response_table"), dem_parameters(params));
    } catch (const RunError& e) {
      params.fail("response_table", e.what());
    }
  }
  if (params.has("patch_store")) {
    try {
      check_patch_store(params.string("patch_store"), dem_parameters(params), false);
    } catch (const RunError& e) {
      params.fail("patch_store", e.what());
    }
  }
}

void ResurfacingStudy::connect(Bus& bus) {
  body_ = bus.input(channel(channels::body_model), name());
  accel_ = bus.input(channel(channels::surface_acceleration), name());
  stats_ = bus.input(channel(channels::surface_slope_stats), name());
  resurfacing_signal_ = std::make_shared<ConstantSignal<FacetField<double>>>(FacetField<double>{});
  class_signal_ = std::make_shared<ConstantSignal<FacetField<double>>>(FacetField<double>{});
  bus.publish(channel(channels::surface_expected_resurfacing), name(), resurfacing_signal_);
  bus.publish(channel(channels::surface_slope_class), name(), class_signal_);
}

// This orientation's facets (study_facets.vtp: the shape with area, slope, variation, |a0|,
// lofting, centroid) and the units' drive (study_tape.bin: each facet's patch-frame
// acceleration at every sync time), in the folder every rank shares.
void ResurfacingStudy::collect(const std::string& dir) const {
  const BodyModel& b = *body_.value();
  const SlopeStatistics& st = *stats_.value();
  const std::size_t n = b.facet_count();
  std::vector<double> times;
  for (double t = ctx_.t_start; t < ctx_.t_stop - 1e-9; t += ctx_.sync) times.push_back(t);
  times.push_back(ctx_.t_stop);
  const FacetField<Vec3> a0 = accel_.at(times.front());
  std::vector<FacetColumn> cols;
  for (const auto& name : kFacetArrays) cols.push_back({name, 1, std::vector<double>(n)});
  for (std::size_t i = 0; i < n; ++i) {
    cols[0].values[i] = b.areas[i];
    cols[1].values[i] = rad_to_deg(st[i].initial_slope);
    cols[2].values[i] = rad_to_deg(st[i].max_change);
    cols[3].values[i] = a0[i].norm();
    cols[4].values[i] = st[i].lofting_ever ? 1 : 0;
    cols[5].values[i] = b.centroids[i].x(), cols[6].values[i] = b.centroids[i].y(), cols[7].values[i] = b.centroids[i].z();
  }
  if (ctx_.rank == 0) {
    fs::create_directories(dir);
    std::vector<PatchFrame> frames(n);
    for (std::size_t i = 0; i < n; ++i) frames[i] = patch_frame(b.normals[i], a0[i]);
    TapeWriter w(dir + "/" + kTapeFile, frames);
    std::vector<Vec3> row(n);
    for (double t : times) {
      const FacetField<Vec3> a = accel_.at(t);
      for (std::size_t i = 0; i < n; ++i) row[i] = frames[i].to_patch(a[i]);
      w.append(t, row);
    }
    w.close();
    write_surface_vtp(dir + "/" + kFacetsFile, b, cols);
  }
  if (ctx_.barrier) ctx_.barrier();
}

void ResurfacingStudy::finalize() {
  const std::string shared = ctx_.shared_dir.empty() ? ctx_.out_dir : ctx_.shared_dir;
  collect(shared);
  const std::size_t n = body_.value()->facet_count();
  if (!ctx_.sweep_case.empty()) {
    // The table pools every case: it and the maps follow the last case (after_sweep).
    resurfacing_signal_->set(FacetField<double>(n, std::nan("")));
    class_signal_->set(FacetField<double>(n, std::nan("")));
    summary_lines_ = {name() + ": facets and drive collected; the response table and the maps follow the last case"};
    return;
  }
  auto log = [this](const std::string& s) { this->log(name() + ": " + s); };
  const StudyCase c{fs::path(shared).filename().string(), shared};
  const TableRun run = response_stage(shared, {c}, params_, ctx_, log);
  const StudySettings set = settings_of(params_);
  const OrientationMap m = map_orientation(run, c, set, ctx_, false);
  resurfacing_signal_->set(m.summary.facet_pct);
  FacetField<double> cls(n);
  for (std::size_t i = 0; i < n; ++i) cls[i] = m.summary.facet_class[i];
  class_signal_->set(cls);
  summary_lines_ = m.lines;
  for (auto& line : spot_check_stage(shared, {c}, run, params_, ctx_, log)) summary_lines_.push_back(std::move(line));
  summary_lines_.push_back("wrote " + shared + "/summary.json, resurfacing_map.png and " + run.table.dir +
                           "/ (patches.csv, bins.csv, response.json)");
  // The names of summary.json (global_expected_resurfacing_pct and its _95 interval).
  values_ = {{"global_expected_resurfacing_pct", m.summary.global_expected_resurfacing_pct},
             {"global_expected_resurfacing_pct_95_lo", m.intervals[0].lo},
             {"global_expected_resurfacing_pct_95_hi", m.intervals[0].hi},
             {"patches", double(run.table.patches.size())}};
  for (int k = 0; k < 3; ++k) {
    std::string key = slope_class_name(k);
    values_.emplace_back(key + "_mean_pct", m.summary.classes[k].mean_pct);
    values_.emplace_back(key + "_std_pct", m.summary.classes[k].std_pct);
    values_.emplace_back(key + "_frac_ge3", m.summary.classes[k].frac_ge_threshold);
  }
}

void ResurfacingStudy::after_sweep(const SweepOutcome& o) {
  const RunContext& ctx = *o.context;
  auto log = [&ctx](const std::string& s) {
    if (ctx.log) ctx.log("study: " + s);
    else if (!ctx.quiet) std::cerr << "study: " << s << "\n";
  };
  std::vector<StudyCase> cases;
  for (std::size_t k = 0; k < o.case_dirs.size(); ++k) cases.push_back({o.case_names[k], o.case_dirs[k]});
  const TableRun run = response_stage(o.root, cases, *o.params, ctx, log);
  const StudySettings set = settings_of(*o.params);
  std::vector<OrientationMap> maps;
  for (const auto& c : cases) {
    maps.push_back(map_orientation(run, c, set, ctx, true));
    if (ctx.rank == 0 && !ctx.quiet)
      for (const auto& line : maps.back().lines) std::cout << line << "\n";
  }
  across_stage(o.root, cases, maps, set, ctx);
  const std::vector<std::string> spot = spot_check_stage(o.root, cases, run, *o.params, ctx, log);
  if (ctx.rank == 0 && !ctx.quiet)
    for (const auto& line : spot) std::cout << "study: " << line << "\n";
  if (ctx.rank == 0 && !ctx.quiet)
    std::cout << "study: wrote " << o.root << "/response/, per orientation summary.json, surface.vtp, resurfacing_map.png; "
              << o.root << "/orientations.csv, orientations.png, surface.vtp, resurfacing_probability.png, resurfacing_mean.png\n";
}

std::vector<std::string> ResurfacingStudy::plan(const std::vector<int>& cores) const {
  const std::string dir = (ctx_.shared_dir.empty() ? ctx_.out_dir : ctx_.shared_dir) + "/response";
  if (params_.has("response_table")) {
    std::vector<std::string> named{"response table named (" + params_.string("response_table") + "): 0 patches to compute"};
    const long checks = params_.integer("spot_checks");
    if (checks > 0) {  // their cost from the table's own measured patches
      const ResponseTable t = load_response_table(params_.string("response_table"), dem_parameters(params_));
      double wall = 0;
      std::size_t timed = 0;
      for (const auto& p : t.patches)
        if (p.wall_s > 0) wall += p.wall_s, ++timed;
      const int at_once = std::max(1, std::min<int>(settings_of(params_).threads, static_cast<int>(checks)));
      char buf[300];
      if (timed > 0)
        std::snprintf(buf, sizeof buf, "spot checks: up to %ld of its patches rerun live, ~%.1f min each on one core (the "
                      "mean of the table's %zu), ~%.0f min of wall %d at a time", checks, wall / timed / 60, timed,
                      std::ceil(double(checks) / at_once) * wall / timed / 60, at_once);
      else
        std::snprintf(buf, sizeof buf, "spot checks: up to %ld of its patches rerun live (the table gives no wall time)", checks);
      named.push_back(buf);
    }
    return named;
  }
  std::vector<std::string> lines;
  if (response_table_exists(dir))
    lines.push_back("a table is in " + dir + ": a run computes 0 patches if its DEM digest is this scenario's "
                    "(else it is refused); the estimate is for computing it anew");
  const StudySettings set = settings_of(params_);
  if (!set.patch_store.empty() && fs::is_directory(set.patch_store)) {
    std::size_t stored = 0, timed = 0;
    double wall = 0;  // their measured wall, beside the model's estimate below
    for (const auto& e : fs::recursive_directory_iterator(set.patch_store)) {
      if (e.path().filename() != "result.json") continue;
      ++stored;
      try {
        const double w = read_json_file(e.path().string()).value("wall_time_s", 0.0);
        if (w > 0) wall += w, ++timed;
      } catch (const std::exception&) {  // an unreadable result is recomputed by the run; not counted here
      }
    }
    std::string line = "patch store " + set.patch_store + ": " + std::to_string(stored) +
                       " finished patches; a run skips those drawn again with the same inputs (not subtracted below)";
    if (timed > 0) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "; their measured wall: %.1f min per patch on one core (mean of %zu)",
                    wall / timed / 60, timed);
      line += buf;
    }
    lines.push_back(line);
  }
  const dem::PatchProtocol protocol = patch_protocol_from(params_, dir);  // cache_dir as the run has it
  TablePlan plan;
  // The orientations pooled: the cases of the scenario file's sweep (none: this run's one).
  try {
    plan.orientations = std::max<std::size_t>(1, read_sweep(ctx_.scenario_file).size());
  } catch (const std::exception&) {  // validate reports a bad sweep itself
  }
  plan.budget = set.budget;
  plan.pilot_fraction = set.pilot_fraction;
  const BinEdges edges = BinEdges::study();
  plan.bins = (edges.slope_deg.size() - 1) * (edges.dslope_deg.size() - 1);
  plan.friction_angle_deg = set.friction_angle_deg;
  plan.base_beds = static_cast<std::size_t>(params_.integer("bed_seeds"));
  std::vector<int> k{set.threads};  // this machine's units at once, then the caller's
  k.insert(k.end(), cores.begin(), cores.end());
  std::size_t beds_cached = 0;  // the beds of seed .. seed + bed_seeds - 1 (patch_bed_seed)
  for (std::size_t b = 0; b < plan.base_beds; ++b) {
    dem::PatchProtocol bed = protocol;
    bed.seed = protocol.seed + b;
    beds_cached += fs::exists(protocol.cache_dir + "/bed_" + dem::bed_key(bed) + ".bed");
  }
  for (auto& line : table_cost_lines(estimate_table_cost(protocol, ctx_.t_stop - ctx_.t_start, plan), k, beds_cached))
    lines.push_back(std::move(line));
  return lines;
}

std::vector<std::string> ResurfacingStudy::summary() const { return summary_lines_; }

std::vector<std::pair<std::string, double>> ResurfacingStudy::summary_values() const { return values_; }

TIDESURF_REGISTER(ResurfacingStudy)

}  // namespace tidesurf
