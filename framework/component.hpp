// A component: a named, configured unit of the scenario graph. It declares its parameters and
// ports once (in its ComponentInfo), is created by the registry from a `type:` line, and talks
// to other components only through the bus.
//
// Lifecycle (the runner calls, in graph order):
//   constructor(params, context)  -- cross-parameter checks; cheap, no file reading
//   connect(bus)                  -- publish output signals, take Input handles
//   initialize(t0)                -- load data, set initial state, produce the span [t0, t0]
//   advance(t_from, t_to)         -- produce up to t_to, in as many internal steps as it likes
//   finalize()                    -- write files, report
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/bus.hpp"
#include "framework/parameters.hpp"

namespace tidesurf {

/// A port: a channel a component reads or writes, under its default channel name. Built from
/// the channel's descriptor, so its name, type, unit and columns are written once; a reader may
/// say what it uses the channel for instead of the channel's own text.
struct Port {
  std::string channel;              ///< default channel name (the descriptor's, e.g. earth.position)
  ValueType type;                   ///< default: any type (a reader printed as "*")
  std::string unit;                 ///< SI unit of the value ("m", "rad/s", "1")
  std::string description;
  bool optional = false;            ///< inputs only: the component works without it
  std::vector<std::string> columns; ///< outputs: CSV column names (x_m, y_m, z_m)

  template <class T>
  static Port writes(const Channel<T>& c) {
    Port p = reads(c);
    for (const char* col : c.columns)
      if (col) p.columns.push_back(col);
    return p;
  }
  template <class T>
  static Port reads(const Channel<T>& c, const std::string& use = "") {
    return {c.name, ValueType::of<T>(), c.unit, use.empty() ? c.text : use, false, {}};
  }
  template <class T>
  static Port reads_optional(const Channel<T>& c, const std::string& use = "") {
    Port p = reads(c, use);
    p.optional = true;
    return p;
  }
  /// A channel named at run time, of any type (the CSV writer checks what it can write).
  static Port reads_any(const std::string& channel, const std::string& use) {
    return {channel, ValueType(), "", use, false, {}};
  }
};

/// What a run shares with every component.
struct RunContext {
  std::string scenario_file;  ///< as given on the command line
  std::string scenario_dir;   ///< folder relative paths resolve against
  std::string scenario_name;
  std::string out_dir;        ///< where outputs go (created by the runner)
  double epoch_tdb = 0.0;     ///< t = 0 as seconds past J2000 TDB (perigee in the Apophis cases)
  double t_start = 0.0;       ///< s from epoch
  double t_stop = 0.0;
  double sync = 60.0;         ///< s between bus synchronisations
  int threads = 0;            ///< 0: all cores
  bool quiet = false;
  // Runs across machines: every rank runs the same graph; work units are split by rank and
  // written to shared_dir, which all ranks see. Rank 0 owns out_dir; the others write their
  // private outputs to a scratch folder so that nothing is written twice.
  int rank = 0;
  int ranks = 1;
  std::string shared_dir;                ///< the run folder every rank shares (= out_dir on rank 0)
  std::function<void()> barrier;         ///< wait for all ranks (no-op on one process)
  /// Sum a vector of doubles over ranks, result on every rank (no-op on one process).
  std::function<void(std::vector<double>&)> all_sum;
  std::function<void(const std::string&)> log;  ///< one line for the user (stderr)
  /// Set when the run is a case of a sweep: the case's name. A component that combines the
  /// cases (ComponentInfo::after_sweep) may leave that work to after the last case.
  std::string sweep_case;
};

class Component {
 public:
  Component(const Parameters& params, const RunContext& ctx) : params_(params), ctx_(ctx) {}
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  /// Ports of this instance (default: those of its type; a CSV writer's depend on its parameters).
  virtual std::vector<Port> inputs() const;
  virtual std::vector<Port> outputs() const;

  virtual void connect(Bus& bus) = 0;
  virtual void initialize(double /*t0*/) {}
  virtual void advance(double /*t_from*/, double /*t_to*/) {}
  virtual void finalize() {}
  /// Bytes this component writes per sync interval (its rows), for the estimate that refuses
  /// runs above run.max_output_mb before they start. Known after construction; 0: nothing per sync.
  virtual double output_bytes_per_sync() const { return 0; }
  /// Files this component writes, relative to the run folder; the scenario checks them when it
  /// is loaded (inside the folder, no two alike, none of the runner's own files).
  virtual std::vector<std::string> output_files() const { return {}; }
  /// Lines `tidesurf validate` prints under this component: what running it will cost (a
  /// study's units, beds, core-hours), with the wall time on each of `cores` cores. Known
  /// after construction, nothing run; empty: nothing to add.
  virtual std::vector<std::string> plan(const std::vector<int>& /*cores*/) const { return {}; }
  /// Lines for the end-of-run summary (e.g. "mean slope 12.3 deg").
  virtual std::vector<std::string> summary() const { return {}; }
  /// Named numbers of the run (e.g. {"global_expected_resurfacing_pct", 1.1}); a sweep tables them
  /// per case in DIR/cases.csv, prefixed with the component's name.
  virtual std::vector<std::pair<std::string, double>> summary_values() const { return {}; }

  /// Warnings of this run (physical sanity: inside the Roche limit, lofting facets, a coarse
  /// step): each was printed when it arose; the runner lists them in DIR/manifest.json.
  const std::vector<std::string>& warnings() const { return warnings_; }

  const std::string& name() const { return name_; }
  const std::string& type() const { return type_; }
  const Parameters& params() const { return params_; }
  const RunContext& context() const { return ctx_; }
  /// The channel a port is bound to (after `ports:` rebinding in the scenario).
  std::string channel(const std::string& default_name) const;
  /// A descriptor bound to that channel, for Bus::publish and Bus::input.
  template <class T>
  ChannelRef<T> channel(const Channel<T>& c) const {
    return ChannelRef<T>(c, channel(std::string(c.name)));
  }

  // Set by the registry when the component is created.
  void set_identity(std::string name, std::string type,
                    std::vector<std::pair<std::string, std::string>> remap);

 protected:
  void log(const std::string& line) const {
    if (ctx_.log) ctx_.log(line);
  }
  /// A result that runs but may mean little: printed now ("NAME: warning: TEXT") and kept for
  /// the manifest's "warnings" list and the end of the run.
  void warn(const std::string& text) const {
    warnings_.push_back(name_ + ": " + text);
    log(name_ + ": warning: " + text);
  }
  Parameters params_;
  const RunContext& ctx_;

 private:
  std::string name_;
  std::string type_;
  mutable std::vector<std::string> warnings_;  // warn() is called from const helpers too
  std::vector<std::pair<std::string, std::string>> remap_;
};

/// What ComponentInfo::after_sweep gets: the sweep's folder, its cases, the component's
/// parameters (of the scenario, without any case's overrides) and a context with the run's
/// rank hooks (out_dir: the sweep's folder).
struct SweepOutcome {
  std::string root;
  std::vector<std::string> case_names;
  std::vector<std::string> case_dirs;  ///< root/<case>
  const Parameters* params = nullptr;
  const RunContext* context = nullptr;
};

/// Everything the registry, `describe` and the reference docs know about a component type.
struct ComponentInfo {
  std::string type;         ///< "ephemeris.hyperbola"
  std::string summary;      ///< one line
  std::string description;  ///< a paragraph: physics, references, accuracy
  ParameterSet parameters;
  std::vector<Port> inputs;
  std::vector<Port> outputs;
  bool is_output = false;   ///< a sink: requested by `outputs:`
  /// Optional: after a sweep, combine the cases' files. Runs on every rank of an mpirun job.
  std::function<void(const SweepOutcome&)> after_sweep;
  std::function<std::unique_ptr<Component>(const Parameters&, const RunContext&)> create;
};

}  // namespace tidesurf
