// The `tidesurf` command line: thin; each command parses its arguments and calls the framework.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "components/gravity/gravity_field.hpp"
#include "framework/runner.hpp"
#include "framework/scenario.hpp"

namespace tidesurf::cli {

/// Exit codes: 0 success, 2 bad input, 1 failure while running.
constexpr int kOk = 0;
constexpr int kFailed = 1;
constexpr int kBadInput = 2;

struct Args {
  std::vector<std::string> positional;
  LoadOptions load;
  std::vector<std::pair<std::string, std::string>> options;  ///< other --key value pairs
  std::string option(const std::string& key, const std::string& fallback = "") const;
  bool flag(const std::string& key) const;
};

/// Parse "--set k=v --out DIR --quiet ..." after the command word. Throws InputError.
Args parse_args(const std::vector<std::string>& argv, const std::vector<std::string>& value_options,
                const std::vector<std::string>& flag_options);

/// The command line: `tidesurf COMMAND [ARGS]` (usage with no arguments); the exit status.
/// Under mpirun it starts and ends MPI. A program that registers components of its own
/// (TIDESURF_REGISTER) and calls this is tidesurf with those components.
int main(int argc, char** argv);

// The commands' work without their argument parsing and printing: `tidesurf run`, `describe`
// and `field` call these, and so does the Python module (python/module.cpp), so both give the
// same results and the same errors.

/// What run_file ran.
struct RunOutcome {
  std::string out_dir;  ///< the run folder (a sweep's: DIR, its cases in DIR/<case>/)
  bool sweep = false;
  RunReport report;     ///< of a scenario without a sweep
};
/// Run a scenario file as `tidesurf run` does: a sweep case by case (finished cases skipped
/// unless `fresh`), otherwise the one scenario; ranks attached (one process outside mpirun).
/// `log` gets the progress lines (none when empty); `starting` is called before a scenario
/// without a sweep runs. Throws InputError / RunError.
RunOutcome run_file(const std::string& path, LoadOptions load, bool fresh,
                    const std::function<void(const std::string&)>& log,
                    const std::function<void(const Scenario&)>& starting = {});

/// A registered component type; InputError "unknown component type" with a hint otherwise.
const ComponentInfo& find_type(const std::string& type);

/// The scenario's gravity field at `points` (`frame` "body" or "input": points given and
/// accelerations returned in that frame), built from the gravity.* component and what it needs.
struct FieldAtPoints {
  std::vector<FieldValue> values;
  std::string model;  ///< GravityField::describe()
};
FieldAtPoints field_at_points(const std::string& scenario_path, LoadOptions load, const std::vector<Vec3>& points,
                              const std::string& frame);

int command_run(const std::vector<std::string>& argv);
int command_validate(const std::vector<std::string>& argv);
int command_describe(const std::vector<std::string>& argv);
int command_reference(const std::vector<std::string>& argv);
int command_field(const std::vector<std::string>& argv);

}  // namespace tidesurf::cli
