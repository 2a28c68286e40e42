// A sweep runs one scenario several times, each case with its own parameter overrides and its
// own folder DIR/<case>/, and tables every case's summary values in DIR/cases.csv. The 30 random
// encounter orientations are a sweep over `orientation.random_index`; the three representative
// ones a sweep of named cases. A case already finished with the same inputs is not recomputed.
//
//   sweep:                                        sweep:
//     key: components.spin.orientation.random_index    cases:
//     range: {from: 0, count: 30}                        x: {components.spin.orientation.earth_axis: x}
//     name: random        # folders random_0 ...         y: {components.spin.orientation.earth_axis: y}
#pragma once

#include <string>
#include <vector>

#include "framework/runner.hpp"

namespace tidesurf {

struct SweepCase {
  std::string name;                    ///< folder name under the run folder
  std::vector<std::string> overrides;  ///< "key.path=value", applied after --set
  std::vector<SourceLocation> origins; ///< each override's line in the scenario file
};

/// The scenario's sweep (empty when it has none), after the command line's `--set` overrides
/// (so `--set sweep.range.count=2` shortens it). Throws InputError naming file and line.
std::vector<SweepCase> read_sweep(const std::string& scenario_path, const std::vector<std::string>& overrides = {});

struct SweepOptions {
  bool fresh = false;  ///< recompute finished cases too
  std::function<void(Scenario&)> prepare;  ///< sets rank hooks and logging on each case
};

/// Load every case (overrides applied, graph resolved) without running any; throws the first
/// case's InputError at the case's line in the file.
void validate_sweep(const std::string& scenario_path, const LoadOptions& options, const std::vector<SweepCase>& cases);

/// Run every case; returns the number of cases run (not skipped). Writes DIR/cases.csv.
int run_sweep(const std::string& scenario_path, const LoadOptions& options, const std::vector<SweepCase>& cases,
              const SweepOptions& sweep_options);

/// True if DIR holds a finished run (manifest status ok) of exactly these inputs.
bool finished_with(const std::string& dir, const std::string& inputs_hash);

}  // namespace tidesurf
