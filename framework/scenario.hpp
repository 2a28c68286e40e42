// A scenario: the YAML file read, overrides applied, components created from their `type:`
// lines, and the graph resolved before any work: every input bound to exactly one producer,
// types checked, cycles reported, and only the components the requested outputs need kept.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/bus.hpp"
#include "framework/component.hpp"
#include "framework/digest.hpp"

namespace YAML {
class Node;
}

namespace tidesurf {

struct ScenarioNode {
  std::string name;
  std::string type;
  SourceLocation where;          ///< the component's entry in the file
  std::unique_ptr<Component> component;
  std::vector<Port> inputs;      ///< with channel names after remapping
  std::vector<Port> outputs;
  bool requested = false;        ///< listed in `outputs:` (or a sink, when that is absent)
  bool needed = false;           ///< reachable from a requested output
};

struct LoadOptions {
  std::vector<std::string> overrides;  ///< "key.path=value" from --set
  std::string out_dir;                 ///< --out; default out/<scenario name>
  bool quiet = false;
  /// Build only these components (and what they need) instead of the requested outputs;
  /// e.g. `tidesurf field` builds just the gravity component and its inputs.
  std::vector<std::string> build_only;
  /// Where each override came from, when not the command line (a sweep case's line in the
  /// file); errors in its value point there. Shorter than `overrides`: the rest are "--set".
  std::vector<SourceLocation> override_origins;
};

class Scenario {
 public:
  /// Read, validate and resolve. Throws InputError naming file, line and key.
  static std::unique_ptr<Scenario> load(const std::string& path, const LoadOptions& options);
  /// The same from text (tests, and sub-scenarios of a study).
  static std::unique_ptr<Scenario> from_text(const std::string& text, const std::string& file_label,
                                             const std::string& base_dir, const LoadOptions& options);

  /// Top-level declarations: scenario.*, time.*, run.* (documented in the reference).
  static const ParameterSet& top_level_parameters();

  RunContext context;
  std::string text;                 ///< the scenario as read (for the manifest)
  std::string inputs_hash;          ///< FNV-1a of the text, the overrides and every input file's bytes
  Parameters top;                   ///< validated top-level values
  std::vector<ScenarioNode> nodes;  ///< in file order
  std::vector<size_t> order;        ///< needed nodes, producers before consumers
  Bus bus;
  double estimated_output_bytes = 0;  ///< every output written per sync, over the window

  /// "what would be built and in which order" for `tidesurf validate`, with each component's
  /// own plan lines (Component::plan: a study's cost, wall times on each of `cores` cores).
  std::string plan(const std::vector<int>& cores = {}) const;

 private:
  static void build(Scenario& sc, const YAML::Node& root, const std::string& file, const std::string& base_dir,
                    const LoadOptions& options);
  /// build(), with an error at an override's value pointed at the sweep case that gave it.
  static void build_located(Scenario& sc, const YAML::Node& root, const std::string& file,
                            const std::string& base_dir, const LoadOptions& options);
  void resolve();
  /// Refuse a window of more than run.max_steps sync intervals, or outputs estimated above
  /// run.max_output_mb, before anything runs (validate and run alike).
  static void check_resources(Scenario& sc);
  /// Refuse output files that leave the run folder, collide with each other or with the
  /// runner's own files (manifest.json, ...).
  static void check_output_names(Scenario& sc);
  /// Digest of the bytes of every existing file a Path parameter names.
  static std::string input_files_digest(const Scenario& sc);
};

/// Sync intervals of the window, ceil((stop - start) / sync); 0 for a static scene; saturates
/// at LONG_MAX instead of overflowing.
long sync_steps(const RunContext& ctx);

/// Thread counts above this multiple of the hardware threads are refused: they only
/// oversubscribe, and libgomp crashes when asked for tens of thousands.
constexpr int kThreadsPerCore = 8;
int hardware_threads();
int max_thread_count();  ///< kThreadsPerCore x hardware_threads()

/// Apply "a.b.c=value" to a YAML tree (the value parsed as YAML, within override_yaml_limits).
/// Throws InputError at `origin` (default: "--set").
void apply_override(void* yaml_root, const std::string& assignment, const SourceLocation* origin = nullptr);

}  // namespace tidesurf
