// The whole command line as one function (tidesurf::cli::main), so that the tidesurf binary
// and a downstream project's own binary with its own components (examples/downstream) are the
// same program.
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "apps/cli.hpp"
#include "apps/ranks.hpp"
#include "framework/errors.hpp"
#include "framework/runner.hpp"

namespace {

const char* kUsage =
    "usage: tidesurf COMMAND [ARGS]\n"
    "\n"
    "commands:\n"
    "  run SCENARIO.yaml [--out DIR] [--set key.path=value]... [--quiet] [--fresh]\n"
    "        run a scenario; outputs go to DIR (default out/<scenario name>); a scenario with a\n"
    "        sweep runs each case into DIR/<case>/ and skips cases finished with the same inputs\n"
    "        unless --fresh; under mpirun the work units of a study are spread over the ranks\n"
    "  validate SCENARIO.yaml [--set key.path=value]... [--ranks K]\n"
    "        resolve the graph, print what would be built and in which order, run nothing;\n"
    "        a study's estimated cost (units, beds, core-hours; wall on K ranks with --ranks)\n"
    "  describe [TYPE]\n"
    "        all component types, or one type's parameters with units and defaults\n"
    "  field SCENARIO.yaml --points P.csv [--out F.csv] [--frame body|input]\n"
    "        evaluate the scenario's gravity field at the points of a CSV (x_m,y_m,z_m)\n"
    "  reference [--out FILE]\n"
    "        write the scenario reference (Markdown) generated from the declarations\n"
    "  version\n"
    "\n"
    "exit status: 0 success, 2 bad input, 1 failure while running\n";

}  // namespace

namespace {

/// The command's exit status; errors are reported here, on the rank that met them.
int run_command(const std::string& command, const std::vector<std::string>& rest) {
  using namespace tidesurf;
  try {
    if (command == "run") return cli::command_run(rest);
    if (command == "validate") return cli::command_validate(rest);
    if (command == "describe") return cli::command_describe(rest);
    if (command == "reference") return cli::command_reference(rest);
    if (command == "field") return cli::command_field(rest);
    if (command == "version" || command == "--version") {
      std::cout << "tidesurf " << version_string() << "\n";
      return cli::kOk;
    }
    std::string hint = closest_match(command, {"run", "validate", "describe", "field", "reference", "version"});
    std::cerr << "tidesurf: unknown command '" << command << "'" << (hint.empty() ? "" : "; did you mean '" + hint + "'?")
              << "\n\n"
              << kUsage;
    return cli::kBadInput;
  } catch (const InputError& e) {
    std::cerr << "tidesurf: error: " << e.what() << "\n";
    return cli::kBadInput;
  } catch (const YAML::Exception& e) {
    std::cerr << "tidesurf: error: line " << e.mark.line + 1 << ": " << e.msg << "\n";
    return cli::kBadInput;
  } catch (const RunError& e) {
    std::cerr << "tidesurf: run failed: " << e.what() << "\n";
    return cli::kFailed;
  } catch (const std::exception& e) {
    std::cerr << "tidesurf: run failed: " << e.what() << "\n";
    return cli::kFailed;
  }
}

}  // namespace

namespace tidesurf::cli {

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? kBadInput : kOk;
  }
  std::string command = args[0];
  std::vector<std::string> rest(args.begin() + 1, args.end());
  ranks_init(&argc, &argv);
  const int code = run_command(command, rest);
  // A failed rank ends the job: MPI_Finalize here would wait for ranks stuck at a barrier.
  if (code != kOk) {
    std::cerr.flush();
    ranks_abort(code);
  }
  ranks_finalize();
  return code;
}

}  // namespace tidesurf::cli
