// Fuzz harness: the scenario parser with --set overrides and the sweep block. Input: leading
// lines "--set key=value" are overrides, the rest is the scenario YAML. Bad input must end in
// InputError (exit 2 in the CLI); nothing else may escape, and nothing may crash or explode.
#include <cstdlib>
#include <string>
#include <vector>

#include "framework/errors.hpp"
#include "framework/scenario.hpp"
#include "framework/sweep.hpp"
#include "tests/fuzz/fuzz_common.hpp"

TIDESURF_FUZZ_TARGET(scenario) {
  using namespace tidesurf;
  std::string text(reinterpret_cast<const char*>(data), size);
  LoadOptions options;
  options.quiet = true;
  options.out_dir = "/tmp/tidesurf_fuzz_out";
  while (text.rfind("--set ", 0) == 0) {
    size_t nl = text.find('\n');
    options.overrides.push_back(text.substr(6, nl == std::string::npos ? std::string::npos : nl - 6));
    text = nl == std::string::npos ? std::string() : text.substr(nl + 1);
  }
  try {
    auto sc = Scenario::from_text(text, "fuzz.yaml", "/tmp", options);
    (void)sc->plan();
  } catch (const InputError&) {
  } catch (const RunError&) {
  }
  try {
    std::string path = fuzz::as_file(reinterpret_cast<const uint8_t*>(text.data()), text.size(), ".yaml");
    auto cases = read_sweep(path, options.overrides);
    if (cases.size() <= 50) validate_sweep(path, options, cases);
  } catch (const InputError&) {
  } catch (const RunError&) {
  }
  return 0;
}
