// The Apophis table's committed patches (data/response/apophis_2029, issue 16) are read by the
// study that made them: for a few of them, the dynamics of their orientation are rerun from
// scenarios/apophis_2029_table.yaml, the unit is specified as the study specifies it, and its
// key must be the stored result's, so the table scenario skips it (find_finished_patch, the
// study's own test). A change to the engine, the protocol or the dynamics that would make the
// committed patches stale fails here, before a session recomputes days of work.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "components/dem/patch/patch_unit.hpp"
#include "components/resurfacing/response_table.hpp"
#include "components/resurfacing/resurfacing_study_component.hpp"
#include "components/surface/tape_format.hpp"
#include "framework/errors.hpp"
#include "framework/json.hpp"
#include "tests/integration/cli_helpers.hpp"

using namespace tidesurf;
using namespace tidesurf::testing_cli;
namespace fs = std::filesystem;

namespace {

const std::string kSource = TIDESURF_SOURCE_DIR;
const std::string kScenario = kSource + "/scenarios/apophis_2029_table.yaml";
const std::string kStore = kSource + "/data/response/apophis_2029";

struct Stored {
  std::string orientation;
  std::size_t facet = 0;
  Json result;
};

/// Up to `count` stored patches, one per orientation (each needs its dynamics), the one that
/// moved most in each, so that the read-back compares grains that moved where any did.
std::vector<Stored> stored_patches(std::size_t count) {
  std::vector<Stored> all;
  for (const auto& c : fs::directory_iterator(kStore)) {
    if (!c.is_directory()) continue;
    for (const auto& p : fs::directory_iterator(c.path())) {
      const std::string name = p.path().filename().string();
      if (name.rfind("patch_", 0) != 0 || !fs::exists(p.path() / "result.json")) continue;
      all.push_back({c.path().filename().string(), std::stoul(name.substr(6)), read_json_file((p.path() / "result.json").string())});
    }
  }
  std::sort(all.begin(), all.end(), [](const Stored& a, const Stored& b) {
    const long ma = a.result.value("moved_count", 0L), mb = b.result.value("moved_count", 0L);
    if (a.orientation != b.orientation) return a.orientation < b.orientation;
    return ma != mb ? ma > mb : a.facet < b.facet;
  });
  std::vector<Stored> out;
  for (const Stored& s : all)
    if (out.size() < count && (out.empty() || out.back().orientation != s.orientation)) out.push_back(s);
  return out;
}

/// The table scenario's dynamics for one orientation, with output.tape instead of the study.
std::string dynamics_scenario(const YAML::Node& table, const std::string& orientation, const std::string& dir) {
  YAML::Node s = YAML::Clone(table);
  YAML::Node override_ = s["sweep"]["cases"][orientation];
  if (!override_) ADD_FAILURE() << "no case " << orientation << " in " << kScenario;
  YAML::Node c = s["components"];
  c["body"]["file"] = kSource + "/data/shapes/" + fs::path(c["body"]["file"].as<std::string>()).filename().string();
  c["spin"]["orientation"] = override_["components.spin.orientation"];
  for (const char* k : {"study", "map", "facets"}) c.remove(k);
  c["tape"]["type"] = "output.tape";
  s.remove("sweep");
  s["outputs"] = std::vector<std::string>{"tape"};
  YAML::Emitter e;
  e << s;
  return write(dir + "/" + orientation + ".yaml", e.c_str());
}

}  // namespace

TEST(CommittedTable, StoredPatchesCarryTheKeyTheTableScenarioGivesThemAndAreSkipped) {
  ASSERT_TRUE(fs::exists(kStore + "/store.json")) << kStore;
  const YAML::Node table = YAML::LoadFile(kScenario);
  const Parameters study = validate_parameters(ResurfacingStudy::info().parameters, table["components"]["study"],
                                               kScenario, "components.study", kSource + "/scenarios", {"type", "ports"});
  // The store belongs to the scenario's DEM parameters (it refuses other ones).
  EXPECT_NO_THROW(check_patch_store(kStore, dem_parameters(study), false));
  // The active set on or off is another table (off leaves its keys out of the digest, so a store
  // of full computations kept its digest when they were declared): the other setting is refused.
  YAML::Node toggled = YAML::Clone(table["components"]["study"]);
  const bool active = study.real("sleep_speed") > 0;
  toggled["sleep_speed"] = active ? "0 m/s" : "1e-7 m/s";
  const Parameters other = validate_parameters(ResurfacingStudy::info().parameters, toggled, kScenario,
                                               "components.study", kSource + "/scenarios", {"type", "ports"});
  EXPECT_THROW(check_patch_store(kStore, dem_parameters(other), false), RunError)
      << "the store took the table with the active set " << (active ? "off" : "on");

  const std::vector<Stored> patches = stored_patches(3);
  ASSERT_FALSE(patches.empty()) << "no committed patch under " << kStore;
  const std::string dir = temp_dir("committed_table");
  long moved = 0, stored_moved = 0;
  int current = 0, stale = 0;
  for (const Stored& p : patches) {
    SCOPED_TRACE(p.orientation + "/patch_" + std::to_string(p.facet));
    const Result r = run("run " + dynamics_scenario(table, p.orientation, dir) + " --out " + dir + "/" + p.orientation);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Tape tape = Tape::read(dir + "/" + p.orientation + "/tape.bin");
    const PatchUnitSpec spec =
        study_unit_spec(study, dir + "/response", p.orientation, p.facet, p.result.value("initial_slope_deg", 0.0),
                        p.result.value("max_slope_change_deg", 0.0));
    const std::string key = unit_key(spec, tape);
    PatchUnitResult found;
    if (key != p.result.value("inputs_key", std::string())) {
      // Computed for other inputs (a patch of contact law 1, before 12-21): never reused, the
      // table computes it again.
      EXPECT_FALSE(find_finished_patch(kStore, p.orientation, spec, key, &found)) << "a stale result was reused";
      ++stale;
      continue;
    }
    ASSERT_TRUE(find_finished_patch(kStore, p.orientation, spec, key, &found));
    EXPECT_EQ(found.moved, p.result.value("moved_count", -1L));
    EXPECT_DOUBLE_EQ(found.resurfaced_pct, p.result.value("resurfaced_pct", -1.0));
    moved += found.moved;
    stored_moved += p.result.value("moved_count", 0L);
    ++current;
  }
  std::printf("committed patches: %d for the current inputs, %d stale\n", current, stale);
  // The guard holds wherever a current patch moved (quiet facets may honestly move none).
  if (stored_moved > 0)
    EXPECT_GT(moved, 0) << "the patches read back moved grains (an all-zero read-back proves little)";
}
