// The runner: connects the resolved graph, initialises it, advances the bus from start to stop
// in sync intervals (each component stepping internally as it likes), finalises, and writes the
// run manifest.
#pragma once

#include <string>
#include <vector>

#include "framework/scenario.hpp"

namespace tidesurf {

struct ComponentTiming {
  std::string name;
  double initialize_s = 0.0, advance_s = 0.0, finalize_s = 0.0;
};

struct RunReport {
  double wall_s = 0.0;
  std::vector<ComponentTiming> timings;
  std::vector<std::string> summary;  ///< lines from the components, for the terminal
  std::vector<std::pair<std::string, double>> values;  ///< component.key -> number (DIR/values.csv)
  std::vector<std::string> warnings;  ///< "component: text", also in DIR/manifest.json "warnings"
};

/// DIR/values.csv: "key,value" rows of a run's summary values.
void write_values(const std::string& path, const std::vector<std::pair<std::string, double>>& values);
std::vector<std::pair<std::string, double>> read_values(const std::string& path);

/// Run a resolved scenario; writes DIR/manifest.json (also when the run fails).
RunReport run_scenario(Scenario& scenario);

/// Connect and initialise the graph at time.start without stepping: for commands that only
/// need static products (the gravity field of `tidesurf field`).
void initialize_scenario(Scenario& scenario);

/// Version string "0.1.0 (git abc1234)".
std::string version_string();
/// The git revision the binary was built from ("-dirty": with uncommitted changes).
std::string git_revision();

}  // namespace tidesurf
