#include "framework/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "framework/output_file.hpp"
#include "framework/registry.hpp"
#include "framework/sync_grid.hpp"
#include "framework/time_scales.hpp"
#include "framework/units.hpp"
#include "framework/yaml_guard.hpp"

namespace tidesurf {

const ParameterSet& Scenario::top_level_parameters() {
  static const ParameterSet set = [] {
    ParameterSet s;
    s.string("scenario.name", "", "Name of the scenario; the default output folder is out/<name>. Defaults to the file name.")
        .optional_value();
    s.string("scenario.description", "", "Free text, copied into the manifest.").optional_value();
    s.epoch("time.epoch", "2029-04-13T21:46:12.746 TDB",
            "Epoch of t = 0 (TDB). Output times t_s are seconds from it; for the Apophis cases it is perigee.");
    s.real("time.start", "h", "-3 h", "Start of the window, relative to time.epoch (negative: before it).");
    s.real("time.stop", "h", "3 h", "End of the window, relative to time.epoch.");
    s.real("time.sync", "s", "60 s", "Interval between bus synchronisations; outputs are written at these times.")
        .above(0);
    s.integer("run.threads", "0", "Worker threads for parallel work (0: all cores; at most 8 x the hardware threads).")
        .at_least(0);
    s.integer("run.max_steps", "1000000",
              "Refuse a run of more sync intervals than this ((time.stop - time.start) / time.sync); raise it for a "
              "deliberately long run.")
        .at_least(1);
    s.integer("run.max_output_mb", "20000",
              "Refuse a run whose outputs are estimated above this many MB (1 MB = 10^6 bytes; the estimate counts "
              "the rows and columns of every per-sync output); raise it for a deliberately large run.")
        .at_least(1);
    return s;
  }();
  return set;
}

int hardware_threads() {
  unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : static_cast<int>(n);
}

int max_thread_count() { return kThreadsPerCore * hardware_threads(); }

namespace {

YAML::Node without_marks(const YAML::Node& n) {
  if (n.IsScalar()) return YAML::Node(n.Scalar());
  if (n.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& item : n) out.push_back(without_marks(item));
    return out;
  }
  if (n.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (auto it = n.begin(); it != n.end(); ++it) out[it->first.as<std::string>()] = without_marks(it->second);
    return out;
  }
  return YAML::Node();
}

}  // namespace

void apply_override(void* yaml_root, const std::string& assignment, const SourceLocation* origin) {
  YAML::Node& root = *static_cast<YAML::Node*>(yaml_root);
  size_t eq = assignment.find('=');
  SourceLocation where;
  if (origin) where = *origin;
  else where.file = "--set";
  if (eq == std::string::npos || eq == 0)
    throw InputError(where, "'" + assignment + "' is not key.path=value (e.g. --set time.stop=1h)");
  std::string path = assignment.substr(0, eq);
  std::string value = assignment.substr(eq + 1);
  where.key = path;
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  YAML::Node cur;
  cur.reset(root);
  // Every level walked, the last one included, must be a map (or empty): a key set inside a
  // scalar or a list is refused (the last level unchecked was a yaml-cpp BadSubscript that
  // escaped: found by the scenario fuzz harness, 12-21).
  auto require_map = [&](size_t i) {
    if (cur.IsMap() || cur.IsNull()) return;
    const std::string inside = i == 0 ? "the scenario" : "'" + parts[i - 1] + "'";
    throw InputError(where, "'" + parts[i] + "' cannot be set inside " + inside + ", which is not a map");
  };
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    require_map(i);
    YAML::Node next = cur[parts[i]];
    if (!next.IsDefined() || next.IsNull()) {
      cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = cur[parts[i]];
    }
    cur.reset(next);
  }
  require_map(parts.size() - 1);
  YAML::Node parsed;
  // The value is checked like a file before anything walks it: an alias bomb or a
  // self-referencing alias (&a [*a]) must be refused, not expanded.
  std::string label = where.file == "--set" ? "--set " + path : where.file;
  try {
    check_yaml_text(value, label, override_yaml_limits());
    parsed = YAML::Load(value);
    check_yaml_tree(parsed, label, override_yaml_limits());
  } catch (const YAML::Exception& e) {
    throw InputError(where, "value '" + value + "' is not valid YAML: " + e.msg);
  } catch (const InputError& e) {
    throw InputError(where, e.message());
  }
  // Rebuilt from constructors, the override's nodes have no position in the file: their
  // errors say "--set" instead of pointing at a line that does not hold them.
  cur[parts.back()] = without_marks(parsed);
}

std::unique_ptr<Scenario> Scenario::load(const std::string& path, const LoadOptions& options) {
  std::string text = read_scenario_text(path);
  std::string dir = std::filesystem::absolute(path).lexically_normal().parent_path().string();
  auto sc = from_text(text, path, dir, options);
  return sc;
}

std::unique_ptr<Scenario> Scenario::from_text(const std::string& text, const std::string& file,
                                              const std::string& base_dir, const LoadOptions& options) {
  auto sc = std::make_unique<Scenario>();
  sc->text = text;
  sc->inputs_hash = fnv1a_hex(text + "\n--set\n" + join(options.overrides, "\n"));
  YAML::Node root = parse_scenario_yaml(text, file);
  if (!root.IsMap()) {
    SourceLocation loc;
    loc.file = file;
    loc.line = 1;
    throw InputError(loc, "a scenario is a YAML map with keys scenario, time, run, components, outputs");
  }
  // A node of a kind nobody checked for (a list where a map belongs) must still be exit 2 at
  // its place, never a yaml-cpp exception escaping: the net behind the specific checks.
  try {
    for (size_t i = 0; i < options.overrides.size(); ++i)
      apply_override(&root, options.overrides[i],
                     i < options.override_origins.size() ? &options.override_origins[i] : nullptr);
    build_located(*sc, root, file, base_dir, options);
  } catch (const YAML::Exception& e) {
    SourceLocation loc;
    loc.file = file;
    if (!e.mark.is_null()) loc.line = e.mark.line + 1, loc.column = e.mark.column + 1;
    throw InputError(loc, "a value of the wrong kind (" + e.msg + "): check that maps, lists and single values are "
                          "where docs/scenario-reference.md puts them");
  }
  return sc;
}

void Scenario::build_located(Scenario& scenario, const YAML::Node& root, const std::string& file,
                             const std::string& base_dir, const LoadOptions& options) {
  try {
    build(scenario, root, file, base_dir, options);
  } catch (const InputError& e) {
    // A value from an override has no position in the file ("--set"); when the override came
    // from the scenario's own sweep, point at the case's line instead.
    if (e.where().file != "--set") throw;
    const SourceLocation* origin = nullptr;
    size_t best = 0;
    for (size_t i = 0; i < options.overrides.size() && i < options.override_origins.size(); ++i) {
      std::string key = options.overrides[i].substr(0, options.overrides[i].find('='));
      const std::string& k = e.where().key;
      bool covers = k == key || k.rfind(key + ".", 0) == 0 || k.rfind(key + "[", 0) == 0 || k.rfind(key + " ", 0) == 0;
      if (covers && key.size() >= best) {
        best = key.size();
        origin = &options.override_origins[i];
      }
    }
    if (!origin) throw;
    SourceLocation where = *origin;
    where.key = e.where().key;
    throw InputError(where, e.message());
  }
}

void Scenario::build(Scenario& scenario, const YAML::Node& root_node, const std::string& file,
                     const std::string& base_dir, const LoadOptions& options) {
  Scenario* sc = &scenario;
  const YAML::Node& root = root_node;

  // Top level: the reserved keys hold the graph; the rest is declared like any component's.
  sc->top = validate_parameters(top_level_parameters(), root, file, "", base_dir, {"components", "outputs", "sweep"});
  RunContext& ctx = sc->context;
  ctx.scenario_file = file;
  ctx.scenario_dir = base_dir;
  ctx.scenario_name = sc->top.has("scenario.name")
                          ? sc->top.string("scenario.name")
                          : std::filesystem::path(file).stem().string();
  ctx.out_dir = options.out_dir.empty() ? "out/" + ctx.scenario_name : options.out_dir;
  ctx.epoch_tdb = sc->top.epoch("time.epoch");
  ctx.t_start = sc->top.real("time.start");
  ctx.t_stop = sc->top.real("time.stop");
  ctx.sync = sc->top.real("time.sync");
  ctx.threads = static_cast<int>(std::min<long>(sc->top.integer("run.threads"), 1L << 30));
  if (ctx.threads > max_thread_count())
    sc->top.fail("run.threads", "run.threads = " + std::to_string(sc->top.integer("run.threads")) + " is more than " +
                                    std::to_string(kThreadsPerCore) + " x the " + std::to_string(hardware_threads()) +
                                    " hardware threads of this machine (" + std::to_string(max_thread_count()) +
                                    "); more only oversubscribe, and a few thousand exhaust the thread library; "
                                    "0 uses every core");
  // The name is the default run folder out/<name>: a path there would write elsewhere.
  if (sc->top.has("scenario.name")) {
    const std::string& n = ctx.scenario_name;
    if (n.empty() || n == "." || n == ".." || n.find('/') != std::string::npos || n.find('\\') != std::string::npos)
      sc->top.fail("scenario.name", "scenario.name '" + n + "' must be a plain name (it names the folder out/<name>); "
                                    "no '/', no '..'; use --out DIR to write somewhere else");
  }
  ctx.quiet = options.quiet;
  // stop == start is a static scene: one sample, no stepping.
  if (!(ctx.t_stop >= ctx.t_start))
    sc->top.fail("time.stop", "time.stop (" + format_quantity(ctx.t_stop, "h") + ") must not be before time.start (" +
                                  format_quantity(ctx.t_start, "h") + ")");

  YAML::Node comps = root["components"];
  SourceLocation root_loc = location_of(root, file, "components");
  if (!comps || comps.IsNull())
    throw InputError(root_loc, "the scenario has no 'components' map; add at least one component (see `tidesurf describe`)");
  if (!comps.IsMap()) throw InputError(location_of(comps, file, "components"), "'components' must be a map name -> {type: ..., ...}");

  const Registry& reg = Registry::instance();
  for (auto it = comps.begin(); it != comps.end(); ++it) {
    ScenarioNode node;
    node.name = it->first.as<std::string>();
    std::string prefix = "components." + node.name;
    node.where = location_of(it->first, file, prefix);
    const YAML::Node body = it->second;  // a copy: it->second is a member of a temporary
    if (!body.IsMap()) throw InputError(node.where, "a component is a map with at least a 'type:' key");
    YAML::Node type_node = body["type"];
    if (!type_node) throw InputError(node.where, "missing 'type:'; known types: " + join(reg.types()));
    node.type = type_node.as<std::string>();
    const ComponentInfo* info = reg.find(node.type);
    if (!info) {
      std::string hint = closest_match(node.type, reg.types());
      throw InputError(location_of(type_node, file, prefix + ".type"),
                       "unknown component type '" + node.type + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                           " known types: " + join(reg.types()));
    }
    std::vector<std::pair<std::string, std::string>> remap;
    if (YAML::Node ch = body["ports"]) {
      if (!ch.IsMap())
        throw InputError(location_of(ch, file, prefix + ".ports"), "'ports' maps a port's default channel name to the channel it binds, e.g. {earth.position: earth2.position}");
      for (auto c = ch.begin(); c != ch.end(); ++c) remap.emplace_back(c->first.as<std::string>(), c->second.as<std::string>());
    }
    Parameters params = validate_parameters(info->parameters, body, file, prefix, base_dir, {"type", "ports"});
    params.component_location = node.where;
    node.component = info->create(params, ctx);
    node.component->set_identity(node.name, node.type, remap);
    // Remapping names only ports that exist: a typo there must not pass silently.
    node.inputs = node.component->inputs();
    node.outputs = node.component->outputs();
    for (const auto& [from, to] : remap) {
      bool found = false;
      for (const auto& p : node.inputs) found = found || p.channel == from;
      for (const auto& p : node.outputs) found = found || p.channel == from;
      if (!found) {
        std::vector<std::string> ports;
        for (const auto& p : node.inputs) ports.push_back(p.channel);
        for (const auto& p : node.outputs) ports.push_back(p.channel);
        throw InputError(location_of(body["ports"], file, prefix + ".ports." + from),
                         "'" + node.type + "' has no port '" + from + "'; its ports: " + join(ports));
      }
    }
    for (auto& p : node.inputs) p.channel = node.component->channel(p.channel);
    for (auto& p : node.outputs) p.channel = node.component->channel(p.channel);
    node.requested = false;
    sc->nodes.push_back(std::move(node));
  }

  // Requested outputs: the `outputs:` list, or every sink.
  YAML::Node outs = root["outputs"];
  if (!options.build_only.empty()) {
    for (const auto& want : options.build_only)
      for (auto& n : sc->nodes)
        if (n.name == want) n.requested = true;
  } else if (outs && !outs.IsNull()) {
    std::vector<std::string> names;
    for (const auto& n : sc->nodes) names.push_back(n.name);
    if (!outs.IsSequence()) throw InputError(location_of(outs, file, "outputs"), "'outputs' is a list of component names");
    for (size_t i = 0; i < outs.size(); ++i) {
      std::string want = outs[i].as<std::string>();
      bool found = false;
      for (auto& n : sc->nodes)
        if (n.name == want) n.requested = found = true;
      if (!found) {
        std::string hint = closest_match(want, names);
        throw InputError(location_of(outs[i], file, "outputs[" + std::to_string(i) + "]"),
                         "no component named '" + want + "'" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
                             " components: " + join(names));
      }
    }
  } else {
    for (auto& n : sc->nodes) n.requested = reg.find(n.type)->is_output;
  }
  bool any = false;
  for (const auto& n : sc->nodes) any = any || n.requested;
  if (!any)
    throw InputError(root_loc, "nothing to compute: no output component (output.*) and no 'outputs:' list");
  sc->resolve();
  // "Same inputs" (a finished sweep case is skipped) means the same bytes of every input file
  // too: an edited table or shape must be recomputed.
  sc->inputs_hash = fnv1a_hex(sc->inputs_hash + input_files_digest(*sc));
  check_output_names(*sc);
  check_resources(*sc);
}

std::string Scenario::input_files_digest(const Scenario& sc) {
  Digest d;
  const Registry& reg = Registry::instance();
  for (const auto& n : sc.nodes) {
    const ComponentInfo* info = reg.find(n.type);
    if (!info) continue;
    const Parameters& p = n.component->params();
    for (const auto& spec : info->parameters.specs()) {
      if (spec.type != ParamType::Path || !p.has(spec.key)) continue;
      const std::string& path = p.string(spec.key);
      std::error_code ec;
      if (!std::filesystem::is_regular_file(path, ec)) continue;  // folders (caches) are not inputs
      std::ifstream f(path, std::ios::binary);
      d.add(path);
      char buf[1 << 16];
      while (f.read(buf, sizeof buf) || f.gcount() > 0) d.add(buf, static_cast<std::size_t>(f.gcount()));
    }
  }
  return d.hex();
}

void Scenario::check_output_names(Scenario& sc) {
  std::vector<std::pair<std::string, const ScenarioNode*>> seen;
  for (size_t i : sc.order) {
    const ScenarioNode& n = sc.nodes[i];
    const Parameters& p = n.component->params();
    auto fail = [&](const std::string& message) {
      if (p.has("file")) p.fail("file", message);
      throw InputError(n.where, message);
    };
    for (const auto& file : n.component->output_files()) {
      std::string problem = output_name_problem(file);
      if (!problem.empty()) fail("'" + n.name + "' (" + n.type + "): " + problem);
      std::string norm = std::filesystem::path(file).lexically_normal().generic_string();
      for (const auto& own : runner_files())
        if (norm == own)
          fail("'" + n.name + "' would write " + file + ", which the run itself writes (" + join(runner_files()) +
               "); choose another name");
      for (const auto& [other, owner] : seen)
        if (other == norm)
          fail("'" + n.name + "' and '" + owner->name + "' (line " + std::to_string(owner->where.line) +
               ") would both write " + file + "; give one of them another 'file:'");
      seen.emplace_back(norm, &n);
    }
  }
}

long sync_steps(const RunContext& ctx) { return SyncGrid(ctx.t_start, ctx.t_stop, ctx.sync).intervals(); }

void Scenario::check_resources(Scenario& sc) {
  const RunContext& ctx = sc.context;
  const long steps = sync_steps(ctx);
  const long max_steps = sc.top.integer("run.max_steps");
  if (steps > max_steps) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%.3g sync intervals of %s over %s", (ctx.t_stop - ctx.t_start) / ctx.sync,
                  format_quantity(ctx.sync, "s").c_str(), format_quantity(ctx.t_stop - ctx.t_start, "h").c_str());
    sc.top.fail("time.sync", std::string("the window is ") + buf + ", more than run.max_steps = " +
                                 std::to_string(max_steps) + "; use a longer time.sync or a shorter window, or raise "
                                 "run.max_steps for a deliberately long run");
  }
  double bytes = 0;
  std::string biggest;
  double biggest_bytes = 0;
  for (size_t i : sc.order) {
    double b = sc.nodes[i].component->output_bytes_per_sync() * double(steps + 1);
    bytes += b;
    if (b > biggest_bytes) {
      biggest_bytes = b;
      biggest = sc.nodes[i].name;
    }
  }
  sc.estimated_output_bytes = bytes;
  const double max_bytes = 1e6 * double(sc.top.integer("run.max_output_mb"));
  if (bytes > max_bytes) {
    char buf[240];
    std::snprintf(buf, sizeof buf, "the outputs are estimated at %.3g MB (%ld rows; most from '%s'), more than "
                  "run.max_output_mb = %ld", bytes / 1e6, steps + 1, biggest.c_str(), sc.top.integer("run.max_output_mb"));
    sc.top.fail("time.sync", std::string(buf) + "; use a longer time.sync, fewer channels or a shorter window, or raise "
                                                "run.max_output_mb");
  }
}

void Scenario::resolve() {
  const Registry& reg = Registry::instance();
  // One producer per channel.
  std::map<std::string, std::pair<size_t, const Port*>> producer;
  for (size_t i = 0; i < nodes.size(); ++i) {
    for (const auto& p : nodes[i].outputs) {
      auto [it, fresh] = producer.emplace(p.channel, std::make_pair(i, &p));
      if (!fresh) {
        const ScenarioNode& first = nodes[it->second.first];
        throw InputError(nodes[i].where, "channel '" + p.channel + "' is produced by both '" + first.name + "' (line " +
                                             std::to_string(first.where.line) + ") and '" + nodes[i].name +
                                             "'; remove one, or rebind one output with 'ports: {" + p.channel +
                                             ": other.name}'");
      }
    }
  }
  // Needed set: walk back from the requested outputs; bind and type-check every input on the way.
  std::vector<std::vector<size_t>> deps(nodes.size());
  std::vector<size_t> stack;
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].requested) stack.push_back(i);
  while (!stack.empty()) {
    size_t i = stack.back();
    stack.pop_back();
    if (nodes[i].needed) continue;
    nodes[i].needed = true;
    for (const auto& in : nodes[i].inputs) {
      auto it = producer.find(in.channel);
      if (it == producer.end()) {
        if (in.optional) continue;
        std::vector<std::string> can = reg.producers_of(in.channel);
        throw InputError(nodes[i].where, "'" + nodes[i].name + "' (" + nodes[i].type + ") needs channel '" + in.channel +
                                             "' (" + in.type.name() + "), which no component produces" +
                                             (can.empty() ? std::string() : "; add one of: " + join(can)));
      }
      const Port& out = *it->second.second;
      // Ports come from descriptors, so only a `ports:` rebinding can pair two types.
      if (!in.type.any() && out.type != in.type)
        throw InputError(nodes[i].where, "'" + nodes[i].name + "' reads '" + in.channel + "' as " + in.type.name() +
                                             " but '" + nodes[it->second.first].name + "' produces it as " +
                                             out.type.name());
      deps[i].push_back(it->second.first);
      stack.push_back(it->second.first);
    }
  }
  // Topological order, file order among equals; a leftover means a cycle.
  std::vector<int> state(nodes.size(), 0);  // 0 new, 1 on path, 2 done
  std::vector<size_t> path;
  std::function<void(size_t)> visit = [&](size_t i) {
    if (state[i] == 2) return;
    if (state[i] == 1) {
      std::string cycle;
      auto start = std::find(path.begin(), path.end(), i);
      for (auto p = start; p != path.end(); ++p) cycle += nodes[*p].name + " -> ";
      cycle += nodes[i].name;
      throw InputError(nodes[i].where, "the components form a cycle: " + cycle +
                                           " (each reads a channel the next produces); break it by removing or "
                                           "rebinding one input with 'ports:'");
    }
    state[i] = 1;
    path.push_back(i);
    for (size_t d : deps[i]) visit(d);
    path.pop_back();
    state[i] = 2;
    order.push_back(i);
  };
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].needed) visit(i);

  for (size_t i : order)
    for (const auto& p : nodes[i].outputs) bus.declare(p.channel, p.type, nodes[i].name, p.columns);
}

std::string Scenario::plan(const std::vector<int>& cores) const {
  std::ostringstream out;
  out << "scenario " << context.scenario_name << " (" << context.scenario_file << ")\n";
  out << "  window " << format_quantity(context.t_start, "h") << " .. " << format_quantity(context.t_stop, "h")
      << " from " << format_epoch_tdb(context.epoch_tdb) << ", sync " << format_quantity(context.sync, "s") << "\n";
  out << "  output folder " << context.out_dir << "\n";
  char est[120];
  std::snprintf(est, sizeof est, "  %ld sync steps, outputs estimated at %.3g MB\n", sync_steps(context),
                estimated_output_bytes / 1e6);
  out << est;
  out << "build order:\n";
  int k = 1;
  for (size_t i : order) {
    const auto& n = nodes[i];
    out << "  " << k++ << ". " << n.name << " (" << n.type << ")" << (n.requested ? "  [output]" : "") << "\n";
    for (const auto& in : n.inputs) {
      if (!bus.has(in.channel)) {
        out << "       reads  " << in.channel << " : " << in.type.name() << "  (optional, not produced)\n";
        continue;
      }
      out << "       reads  " << in.channel << " : " << in.type.name() << "  <- " << bus.channel(in.channel).producer << "\n";
    }
    for (const auto& o : n.outputs) out << "       writes " << o.channel << " : " << o.type.name() << " [" << o.unit << "]\n";
    if (n.component)
      for (const auto& line : n.component->plan(cores)) out << "       " << line << "\n";
  }
  bool skipped = false;
  for (const auto& n : nodes) {
    if (n.needed) continue;
    if (!skipped) out << "not built (no requested output needs them):\n";
    skipped = true;
    out << "  - " << n.name << " (" << n.type << ")\n";
  }
  return out.str();
}

}  // namespace tidesurf
