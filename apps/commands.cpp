#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "apps/cli.hpp"
#include "apps/ranks.hpp"
#include "framework/sweep.hpp"
#include "framework/reference.hpp"
#include "framework/registry.hpp"
#include "framework/runner.hpp"

namespace tidesurf::cli {

std::string Args::option(const std::string& key, const std::string& fallback) const {
  for (const auto& [k, v] : options)
    if (k == key) return v;
  return fallback;
}

bool Args::flag(const std::string& key) const {
  for (const auto& [k, v] : options)
    if (k == key) return true;
  return false;
}

Args parse_args(const std::vector<std::string>& argv, const std::vector<std::string>& value_options,
                const std::vector<std::string>& flag_options) {
  Args a;
  auto usage_error = [](const std::string& msg) {
    SourceLocation loc;
    loc.file = "command line";
    return InputError(loc, msg);
  };
  for (size_t i = 0; i < argv.size(); ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) {
      a.positional.push_back(arg);
      continue;
    }
    std::string key = arg.substr(2), value;
    bool inline_value = false;
    if (size_t eq = key.find('='); eq != std::string::npos && key.rfind("set", 0) != 0) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
      inline_value = true;
    } else if (key.rfind("set=", 0) == 0) {
      value = key.substr(4);
      key = "set";
      inline_value = true;
    }
    bool takes_value = key == "set" || key == "out";
    for (const auto& v : value_options) takes_value = takes_value || v == key;
    bool is_flag = key == "quiet" || key == "fresh";
    for (const auto& f : flag_options) is_flag = is_flag || f == key;
    if (!takes_value && !is_flag) {
      std::vector<std::string> known = {"set", "out", "quiet", "fresh"};
      known.insert(known.end(), value_options.begin(), value_options.end());
      known.insert(known.end(), flag_options.begin(), flag_options.end());
      std::string hint = closest_match(key, known);
      throw usage_error("unknown option '--" + key + "'" + (hint.empty() ? "" : "; did you mean '--" + hint + "'?"));
    }
    if (takes_value && !inline_value) {
      if (i + 1 >= argv.size()) throw usage_error("option '--" + key + "' needs a value");
      value = argv[++i];
    }
    if (key == "set") a.load.overrides.push_back(value);
    else if (key == "out") a.load.out_dir = value;
    else if (key == "quiet") a.load.quiet = true;
    a.options.emplace_back(key, value);
  }
  return a;
}

namespace {
std::string need_scenario(const Args& a, const char* command) {
  if (a.positional.size() != 1) {
    SourceLocation loc;
    loc.file = "command line";
    throw InputError(loc, std::string("'tidesurf ") + command + "' takes one scenario file, e.g. scenarios/apophis_2029_quick.yaml");
  }
  return a.positional[0];
}
}  // namespace

RunOutcome run_file(const std::string& path, LoadOptions load, bool fresh,
                    const std::function<void(const std::string&)>& log,
                    const std::function<void(const Scenario&)>& starting) {
  const bool quiet = load.quiet || rank() > 0;
  load.quiet = quiet;
  auto prepare = [quiet, log](Scenario& sc) {
    attach_ranks(sc.context);
    sc.context.log = [quiet, log](const std::string& line) {
      if (!quiet && log) log(line);
    };
  };
  RunOutcome outcome;
  std::vector<SweepCase> cases = read_sweep(path, load.overrides);
  if (!cases.empty()) {
    SweepOptions so;
    so.fresh = fresh;
    so.prepare = prepare;
    run_sweep(path, load, cases, so);
    outcome.sweep = true;
    // run_sweep's root: --out, else the scenario's default folder.
    outcome.out_dir = load.out_dir.empty() ? Scenario::load(path, load)->context.out_dir : load.out_dir;
    return outcome;
  }
  auto scenario = Scenario::load(path, load);
  prepare(*scenario);
  if (starting) starting(*scenario);
  outcome.report = run_scenario(*scenario);
  outcome.out_dir = scenario->context.out_dir;
  return outcome;
}

int command_run(const std::vector<std::string>& argv) {
  Args a = parse_args(argv, {}, {"fresh"});
  std::string path = need_scenario(a, "run");
  const bool quiet = a.load.quiet || rank() > 0;
  auto to_stderr = [](const std::string& line) { std::cerr << line << "\n"; };
  auto announce = [quiet](const Scenario& sc) {
    if (!quiet) std::cerr << "tidesurf: running " << sc.context.scenario_name << " -> " << sc.context.shared_dir << "\n";
  };
  RunOutcome outcome = run_file(path, a.load, a.flag("fresh"), to_stderr, announce);
  if (outcome.sweep || quiet) return kOk;
  for (const auto& line : outcome.report.summary) std::cout << line << "\n";
  // Repeated at the end, where a user looks: the lines that arose mid-run scroll away.
  if (!outcome.report.warnings.empty()) {
    std::cerr << outcome.report.warnings.size() << " warning" << (outcome.report.warnings.size() == 1 ? "" : "s")
              << " (also in manifest.json \"warnings\"):\n";
    for (const auto& w : outcome.report.warnings) std::cerr << "  warning: " << w << "\n";
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f s", outcome.report.wall_s);
  std::cout << "wrote " << outcome.out_dir << "/ (manifest.json and outputs) in " << buf << "\n";
  return kOk;
}

int command_validate(const std::vector<std::string>& argv) {
  Args a = parse_args(argv, {"ranks"}, {});
  std::string path = need_scenario(a, "validate");
  // --ranks K: a study's cost estimate also gives the wall time on K ranks (one core each).
  std::vector<int> cores;
  if (a.flag("ranks")) {
    const std::string v = a.option("ranks");
    char* end = nullptr;
    const long k = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || k < 1 || k > 10000000) {
      SourceLocation loc;
      loc.file = "command line";
      throw InputError(loc, "--ranks takes a whole number of ranks >= 1 (got '" + v + "')");
    }
    cores.push_back(static_cast<int>(k));
  }
  auto scenario = Scenario::load(path, a.load);
  std::cout << scenario->plan(cores);
  // A sweep is valid when every case is: each is loaded with its overrides, and a bad one is
  // reported at its line in the file.
  std::vector<SweepCase> cases = read_sweep(path, a.load.overrides);
  if (!cases.empty()) {
    validate_sweep(path, a.load, cases);
    std::cout << "sweep: " << cases.size() << " case" << (cases.size() == 1 ? "" : "s") << ", each valid\n";
  }
  std::cout << "scenario is valid; nothing was run\n";
  return kOk;
}

int command_describe(const std::vector<std::string>& argv) {
  Args a = parse_args(argv, {}, {});
  if (a.positional.empty()) {
    std::cout << describe_all();
    return kOk;
  }
  for (const auto& type : a.positional) std::cout << describe_type(find_type(type));
  return kOk;
}

const ComponentInfo& find_type(const std::string& type) {
  const ComponentInfo* info = Registry::instance().find(type);
  if (info) return *info;
  std::string hint = closest_match(type, Registry::instance().types());
  SourceLocation loc;
  loc.file = "command line";
  throw InputError(loc, "unknown component type '" + type + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                            " known types: " + join(Registry::instance().types()));
}

int command_reference(const std::vector<std::string>& argv) {
  Args a = parse_args(argv, {}, {});
  std::string text = scenario_reference_markdown();
  if (a.load.out_dir.empty()) {
    std::cout << text;
    return kOk;
  }
  std::ofstream f(a.load.out_dir);
  if (!f) throw RunError("cannot write " + a.load.out_dir);
  f << text;
  std::cerr << "wrote " << a.load.out_dir << "\n";
  return kOk;
}

}  // namespace tidesurf::cli
