#include "framework/runner.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "framework/json.hpp"
#include "framework/progress.hpp"
#include "framework/run_lock.hpp"
#include "framework/sync_grid.hpp"
#include "framework/time_scales.hpp"
#include "framework/units.hpp"

#ifndef TIDESURF_VERSION
#define TIDESURF_VERSION "0.0.0"
#endif
#include "tidesurf_revision.hpp"  // TIDESURF_GIT_REVISION, written at build time (cmake/revision.cmake)

namespace tidesurf {

std::string git_revision() { return TIDESURF_GIT_REVISION; }

std::string version_string() { return std::string(TIDESURF_VERSION) + " (git " + TIDESURF_GIT_REVISION + ")"; }

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

void write_manifest(const Scenario& sc, const RunReport& report, const std::string& started, const std::string& status,
                    const std::string& error) {
  Json m = Json::object();
  m["tidesurf_version"] = TIDESURF_VERSION;
  m["git_revision"] = TIDESURF_GIT_REVISION;
  m["status"] = status;
  if (!error.empty()) m["error"] = error;
  m["scenario_name"] = sc.context.scenario_name;
  m["scenario_file"] = sc.context.scenario_file;
  m["started_utc"] = started;
  m["finished_utc"] = utc_now();
  m["wall_time_s"] = report.wall_s;
  m["inputs_hash"] = sc.inputs_hash;
  // Physical-sanity warnings (issue 18): the run went through, but these say where its
  // numbers may mean little. Always present, so "no warnings" is stated, not implied.
  Json& warnings = m["warnings"] = Json::array();
  for (size_t i : sc.order)
    for (const auto& w : sc.nodes[i].component->warnings()) warnings.push_back(w);
  m["ranks"] = sc.context.ranks;
  Json& time = m["time"];
  time["epoch"] = format_epoch_tdb(sc.context.epoch_tdb);
  time["start_s"] = sc.context.t_start;
  time["stop_s"] = sc.context.t_stop;
  time["sync_s"] = sc.context.sync;
  Json& comps = m["components"] = Json::array();
  for (size_t i : sc.order) {
    const auto& n = sc.nodes[i];
    Json c = Json::object();
    c["name"] = n.name;
    c["type"] = n.type;
    Json& p = c["parameters"] = Json::object();
    for (const auto& [k, v] : n.component->params().resolved()) p[k] = v;
    for (const auto& t : report.timings) {
      if (t.name != n.name) continue;
      Json& tj = c["timing_s"];
      tj["initialize"] = t.initialize_s;
      tj["advance"] = t.advance_s;
      tj["finalize"] = t.finalize_s;
    }
    comps.push_back(c);
  }
  m["scenario_text"] = sc.text;
  write_file_atomic(sc.context.out_dir + "/manifest.json", json_text(m));
}

}  // namespace

void write_values(const std::string& path, const std::vector<std::pair<std::string, double>>& values) {
  std::string text = "key,value\n";
  char buf[64];
  for (const auto& [k, v] : values) {
    std::snprintf(buf, sizeof buf, ",%.12g\n", v);
    text += k + buf;
  }
  write_file_atomic(path, text);
}

std::vector<std::pair<std::string, double>> read_values(const std::string& path) {
  std::vector<std::pair<std::string, double>> out;
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  while (std::getline(f, line)) {
    size_t comma = line.rfind(',');
    if (comma == std::string::npos) continue;
    out.emplace_back(line.substr(0, comma), std::strtod(line.c_str() + comma + 1, nullptr));
  }
  return out;
}

void initialize_scenario(Scenario& sc) {
  std::filesystem::create_directories(sc.context.out_dir);
  for (size_t i : sc.order) sc.nodes[i].component->connect(sc.bus);
  for (size_t i : sc.order) sc.nodes[i].component->initialize(sc.context.t_start);
}

RunReport run_scenario(Scenario& sc) {
  RunContext& ctx = sc.context;
  std::filesystem::create_directories(ctx.out_dir);
  // Before anything is written: a second run into this folder must not touch its files (not
  // even a "failed" manifest).
  std::string stale;
  RunFolderLock lock(ctx.out_dir, &stale);
  if (!stale.empty() && ctx.log) ctx.log("tidesurf: " + stale);
  if (ctx.threads > 0) omp_set_num_threads(ctx.threads);
  RunReport report;
  std::string started = utc_now();
  auto t0 = Clock::now();
  for (size_t i : sc.order) report.timings.push_back({sc.nodes[i].name});
  try {
    for (size_t i : sc.order) sc.nodes[i].component->connect(sc.bus);
    for (size_t k = 0; k < sc.order.size(); ++k) {
      auto tc = Clock::now();
      sc.nodes[sc.order[k]].component->initialize(ctx.t_start);
      report.timings[k].initialize_s += seconds_since(tc);
    }
    Progress progress(ctx.scenario_name, ctx.quiet);
    const double span = ctx.t_stop - ctx.t_start;
    const SyncGrid grid(ctx.t_start, ctx.t_stop, ctx.sync);
    const long steps = grid.intervals();  // bounded by run.max_steps when the scenario was loaded
    for (long s = 0; s < steps; ++s) {
      const double from = grid.time(s), to = grid.time(s + 1);
      for (size_t k = 0; k < sc.order.size(); ++k) {
        auto tc = Clock::now();
        sc.nodes[sc.order[k]].component->advance(from, to);
        report.timings[k].advance_s += seconds_since(tc);
      }
      char detail[64];
      std::snprintf(detail, sizeof detail, "t = %+.2f h", to / 3600.0);
      progress.update(span > 0 ? (to - ctx.t_start) / span : 1.0, detail);
    }
    progress.done();
    for (size_t k = 0; k < sc.order.size(); ++k) {
      auto tc = Clock::now();
      sc.nodes[sc.order[k]].component->finalize();
      report.timings[k].finalize_s += seconds_since(tc);
    }
    for (size_t i : sc.order) {
      for (auto& line : sc.nodes[i].component->summary()) report.summary.push_back(line);
      for (auto& [k, v] : sc.nodes[i].component->summary_values()) report.values.emplace_back(sc.nodes[i].name + "." + k, v);
    }
    for (size_t i : sc.order)
      for (const auto& w : sc.nodes[i].component->warnings()) report.warnings.push_back(w);
    report.wall_s = seconds_since(t0);
    write_values(ctx.out_dir + "/values.csv", report.values);
    write_manifest(sc, report, started, "ok", "");
  } catch (const std::exception& e) {
    report.wall_s = seconds_since(t0);
    try {
      write_manifest(sc, report, started, "failed", e.what());
    } catch (...) {
      // The original error matters more than a manifest that could not be written.
    }
    throw;
  }
  return report;
}

}  // namespace tidesurf
