#include "framework/sweep.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "framework/json.hpp"
#include "framework/progress.hpp"
#include "framework/registry.hpp"
#include "framework/run_lock.hpp"
#include "framework/yaml_guard.hpp"

namespace tidesurf {

namespace {

std::string safe_name(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return out;
}

/// A whole number of the sweep block (range.from, range.count) within [lo, hi], or an
/// InputError at its line naming what is valid.
long sweep_integer(const YAML::Node& n, const std::string& path, const std::string& key, long lo, long hi) {
  const SourceLocation at = location_of(n, path, key);
  const std::string what = "'" + key.substr(key.rfind('.') + 1) + "' is a whole number from " + std::to_string(lo) +
                           " to " + std::to_string(hi);
  if (!n.IsScalar()) throw InputError(at, what);
  const std::string text = n.Scalar();
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || v < lo || v > hi) throw InputError(at, what + "; got '" + text + "'");
  return v;
}

std::vector<SweepCase> read_sweep_block(const YAML::Node& root, const std::string& path);

}  // namespace

std::vector<SweepCase> read_sweep(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root = parse_scenario_yaml(read_scenario_text(path), path);
  if (!root.IsMap()) return {};
  for (const auto& o : overrides)
    if (o.rfind("sweep.", 0) == 0) apply_override(&root, o);
  // A node of the wrong kind (a list where a name belongs) is refused at its line, not
  // thrown out of yaml-cpp as a conversion error (found by the scenario fuzz harness).
  try {
    return read_sweep_block(root, path);
  } catch (const YAML::Exception& e) {
    throw InputError(SourceLocation{path, e.mark.line + 1, e.mark.column + 1, "sweep"},
                     "the sweep block has a value of the wrong kind (" + e.msg +
                         "): names and keys are single values, 'cases' a map of maps, 'values' a list");
  }
}

namespace {
std::vector<SweepCase> read_sweep_block(const YAML::Node& root, const std::string& path) {
  std::vector<SweepCase> cases;
  YAML::Node sweep = root["sweep"];
  if (!sweep || sweep.IsNull()) return cases;
  SourceLocation where = location_of(sweep, path, "sweep");
  if (!sweep.IsMap()) throw InputError(where, "'sweep' is a map with either 'cases' or 'key' and 'values'/'range'");
  for (auto it = sweep.begin(); it != sweep.end(); ++it) {
    std::string k = it->first.as<std::string>();
    if (k != "cases" && k != "key" && k != "values" && k != "range" && k != "name") {
      std::string hint = closest_match(k, {"cases", "key", "values", "range", "name"});
      throw InputError(location_of(it->first, path, "sweep." + k),
                       "unknown key '" + k + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                           " valid keys here: cases, key, values, range, name");
    }
  }
  if (YAML::Node c = sweep["cases"]) {
    if (!c.IsMap()) throw InputError(location_of(c, path, "sweep.cases"), "'cases' maps a case name to {key.path: value, ...}");
    if (c.size() == 0)
      throw InputError(location_of(c, path, "sweep.cases"),
                       "'cases' is empty: a sweep needs at least one case {name: {key.path: value}} (or remove 'sweep')");
    for (auto it = c.begin(); it != c.end(); ++it) {
      SweepCase sc;
      sc.name = safe_name(it->first.as<std::string>());
      // The name is the case's folder: '../x' would become the hidden '.._x', '.' the sweep's own.
      if (sc.name.empty() || sc.name.front() == '.')
        throw InputError(location_of(it->first, path, "sweep.cases"),
                         "the case name '" + it->first.as<std::string>() +
                             "' names the case's folder and may not be empty or start with '.'; use letters, digits, "
                             "'-', '_' and '.'");
      if (!it->second.IsMap())
        throw InputError(location_of(it->second, path, "sweep.cases." + sc.name), "a case is a map {key.path: value}");
      for (auto kv = it->second.begin(); kv != it->second.end(); ++kv) {
        YAML::Emitter e;
        e << YAML::Flow << kv->second;
        sc.overrides.push_back(kv->first.as<std::string>() + "=" + e.c_str());
        sc.origins.push_back(location_of(kv->second, path, "sweep.cases." + it->first.as<std::string>() + "." +
                                                               kv->first.as<std::string>()));
      }
      cases.push_back(sc);
    }
    return cases;
  }
  YAML::Node key = sweep["key"];
  if (!key) throw InputError(where, "a sweep needs 'cases', or 'key' with 'values' or 'range'");
  std::string k = key.as<std::string>();
  std::string prefix = sweep["name"] ? sweep["name"].as<std::string>() : k.substr(k.rfind('.') + 1);
  std::vector<std::string> values;
  std::vector<SourceLocation> value_origins;
  if (YAML::Node v = sweep["values"]) {
    if (!v.IsSequence()) throw InputError(location_of(v, path, "sweep.values"), "'values' is a list");
    if (v.size() == 0)
      throw InputError(location_of(v, path, "sweep.values"), "'values' is empty: give at least one value (or remove 'sweep')");
    for (const auto& item : v) {
      if (!item.IsScalar())
        throw InputError(location_of(item, path, "sweep.values"), "each of 'values' is a single value");
      values.push_back(item.as<std::string>());
      value_origins.push_back(location_of(item, path, "sweep.values"));
    }
  } else if (YAML::Node r = sweep["range"]) {
    SourceLocation rw = location_of(r, path, "sweep.range");
    if (!r.IsMap() || !r["count"]) throw InputError(rw, "'range' is {from: N, count: M} (integers)");
    // |from| is bounded so that from + count - 1 cannot overflow.
    const long from = r["from"] ? sweep_integer(r["from"], path, "sweep.range.from", -1000000000000L, 1000000000000L) : 0;
    const long count = sweep_integer(r["count"], path, "sweep.range.count", 1, 100000);
    for (long i = 0; i < count; ++i) {
      values.push_back(std::to_string(from + i));
      value_origins.push_back(rw);
    }
  } else {
    throw InputError(where, "a sweep over 'key' needs 'values: [...]' or 'range: {from, count}'");
  }
  for (size_t i = 0; i < values.size(); ++i)
    cases.push_back({safe_name(prefix + "_" + values[i]), {k + "=" + values[i]}, {value_origins[i]}});
  return cases;
}
}  // namespace

LoadOptions case_options(const LoadOptions& options, const SweepCase& c) {
  LoadOptions o = options;
  // Command-line overrides first ("--set"), then the case's, each with its line in the file.
  o.override_origins.resize(options.overrides.size());
  for (auto& origin : o.override_origins)
    if (origin.file.empty()) origin.file = "--set";
  o.overrides.insert(o.overrides.end(), c.overrides.begin(), c.overrides.end());
  o.override_origins.insert(o.override_origins.end(), c.origins.begin(), c.origins.end());
  return o;
}

void validate_sweep(const std::string& path, const LoadOptions& options, const std::vector<SweepCase>& cases) {
  std::vector<std::string> names;
  for (const auto& c : cases) {
    if (std::find(names.begin(), names.end(), c.name) != names.end())
      throw InputError(c.origins.empty() ? SourceLocation{path, 0, 0, "sweep"} : c.origins.front(),
                       "two sweep cases share the folder name '" + c.name + "'; give them different names");
    names.push_back(c.name);
    LoadOptions o = case_options(options, c);
    if (!o.out_dir.empty()) o.out_dir += "/" + c.name;
    Scenario::load(path, o);
  }
}

bool finished_with(const std::string& dir, const std::string& inputs_hash) {
  const Json m = read_json_file_or_null(dir + "/manifest.json");
  return m.is_object() && m.value("status", std::string()) == "ok" &&
         m.value("inputs_hash", std::string()) == inputs_hash && std::filesystem::exists(dir + "/values.csv");
}

int run_sweep(const std::string& path, const LoadOptions& options, const std::vector<SweepCase>& cases,
              const SweepOptions& sweep_options) {
  std::string root_dir;
  std::unique_ptr<RunFolderLock> lock;  // the sweep's folder (cases.csv); each case locks its own
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> table;
  int ran = 0;
  // Every case is checked before any runs: a bad case 17 must not wait for 16 finished ones.
  validate_sweep(path, options, cases);
  Progress progress("sweep", options.quiet);
  for (size_t c = 0; c < cases.size(); ++c) {
    LoadOptions o = case_options(options, cases[c]);
    auto probe = Scenario::load(path, o);
    if (root_dir.empty()) {
      root_dir = options.out_dir.empty() ? probe->context.out_dir : options.out_dir;
      if (sweep_options.prepare) sweep_options.prepare(*probe);  // sets the rank: only rank 0 owns the folder
      if (probe->context.rank == 0) lock = std::make_unique<RunFolderLock>(root_dir);
    }
    o.out_dir = root_dir + "/" + cases[c].name;
    auto sc = Scenario::load(path, o);
    if (sweep_options.prepare) sweep_options.prepare(*sc);
    sc->context.sweep_case = cases[c].name;
    bool skip = !sweep_options.fresh && finished_with(sc->context.shared_dir.empty() ? o.out_dir : sc->context.shared_dir,
                                                      sc->inputs_hash);
    if (skip) {
      if (!options.quiet)
        std::cerr << "case " << cases[c].name << ": finished earlier with the same inputs, skipped (--fresh recomputes)\n";
      table.emplace_back(cases[c].name, read_values(o.out_dir + "/values.csv"));
      continue;
    }
    if (!options.quiet) std::cerr << "case " << cases[c].name << " (" << c + 1 << "/" << cases.size() << ")\n";
    RunReport r = run_scenario(*sc);
    ++ran;
    table.emplace_back(cases[c].name, r.values);
    for (const auto& line : r.summary)
      if (!options.quiet) std::cout << cases[c].name << ": " << line << "\n";
    progress.update(double(c + 1) / cases.size(), "case " + cases[c].name);
  }
  progress.done();
  // Columns: every key any case reported, in order of first appearance.
  std::vector<std::string> keys;
  for (const auto& [name, values] : table)
    for (const auto& [k, v] : values)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  std::string csv = "case";
  for (const auto& k : keys) csv += "," + k;
  csv += "\n";
  char buf[40];
  for (const auto& [name, values] : table) {
    csv += name;
    for (const auto& k : keys) {
      auto it = std::find_if(values.begin(), values.end(), [&](const auto& p) { return p.first == k; });
      if (it == values.end()) {
        csv += ",";
        continue;
      }
      std::snprintf(buf, sizeof buf, ",%.10g", it->second);
      csv += buf;
    }
    csv += "\n";
  }
  // Rank 0 owns the folder; a second rank writing the same file raced it for the rename (CI, 12-21).
  if (lock) {
    std::filesystem::create_directories(root_dir);
    write_file_atomic(root_dir + "/cases.csv", csv);
  }
  // Component types that combine cases (e.g. the orientations table of a study).
  std::vector<std::string> dirs;
  for (const auto& c : cases) dirs.push_back(root_dir + "/" + c.name);
  LoadOptions root_options = options;
  root_options.out_dir = root_dir;
  auto probe = Scenario::load(path, root_options);
  if (sweep_options.prepare) sweep_options.prepare(*probe);
  SweepOutcome outcome;
  outcome.root = root_dir;
  outcome.case_dirs = dirs;
  for (const auto& c : cases) outcome.case_names.push_back(c.name);
  outcome.context = &probe->context;
  std::vector<std::string> seen;
  for (const auto& n : probe->nodes) {
    const ComponentInfo* info = Registry::instance().find(n.type);
    if (!info || !info->after_sweep || !n.component || std::find(seen.begin(), seen.end(), n.type) != seen.end()) continue;
    seen.push_back(n.type);
    outcome.params = &n.component->params();
    info->after_sweep(outcome);
  }
  if (lock && !options.quiet) std::cout << "wrote " << root_dir << "/cases.csv (" << table.size() << " cases, " << ran << " run)\n";
  return ran;
}

}  // namespace tidesurf
