// Patches in one tilted-bed key build one tilted bed: the study runs the first unit of each key
// before the others (tilted_bed_batches), over two threads; the builds are counted from the
// units' result.json notes and the cache's files. Tiny DEM (50 grains, seconds of tilt).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "components/dem/patch/patch_parameters.hpp"
#include "components/dem/patch/patch_unit.hpp"
#include "components/resurfacing/response_table.hpp"
#include "framework/angles.hpp"
#include "framework/json.hpp"
#include "framework/work_units.hpp"

using namespace tidesurf;
namespace fs = std::filesystem;

TEST(TiltedBedLibrary, PatchesOfOneKeyBuildOneTiltedBed) {
  const std::string dir = ::testing::TempDir() + "tidesurf_tilted_bed_library";
  fs::remove_all(dir);
  ParameterSet set;
  declare_patch_parameters(set);
  const Parameters p = validate_parameters(
      set,
      YAML::Load("particles: 50\nbox: 1.2 m\ntilt_time: 0.003 h\nsettle_time: 0.003 h\ncontact_law: constant_stiffness\nexpected_speed: 0.001 m/s\n"
                 "record_interval: 120 s\ntilt_reuse: 1 deg\ncache_dir: " + dir + "/beds\n"),
      "scenario.yaml", "components.study", ".", {});
  dem::PatchProtocol protocol = patch_protocol_from(p, dir);
  protocol.threads = 1;

  // Four slopes that round to 10 deg at a 1 deg step and one at 20 deg; the same |a0|.
  const double g = 1e-4;
  std::vector<Vec3> a0;
  for (double s : {10.1, 10.2, 10.3, 10.4, 20.0}) a0.push_back(g * Vec3(std::sin(deg_to_rad(s)), 0, -std::cos(deg_to_rad(s))));
  const auto batches = tilted_bed_batches(protocol, a0);
  ASSERT_EQ(batches.size(), 2u);
  EXPECT_EQ(batches[0], (std::vector<std::size_t>{0, 4}));
  EXPECT_EQ(batches[1], (std::vector<std::size_t>{1, 2, 3}));

  auto spec_of = [&](std::size_t u) {
    PatchUnitSpec s;
    s.protocol = protocol;
    s.facet = u;
    s.out_dir = dir + "/units";
    return s;
  };
  auto history_of = [&](std::size_t u) {
    FacetHistory h;
    for (double t : {0.0, 120.0, 240.0}) h.t.push_back(t), h.a.push_back(a0[u]);
    return h;
  };
  dem::ensure_bed(protocol, dir + "/units");
  for (const auto& batch : batches) {
    WorkUnitsOptions o;
    o.threads = 2;
    o.quiet = true;
    const WorkUnitsReport r = run_work_units(
        batch.size(), [](std::size_t) { return false; },
        [&](std::size_t i) { run_patch_unit(spec_of(batch[i]), history_of(batch[i])); },
        [](std::size_t i) { return std::to_string(i); }, o);
    ASSERT_TRUE(r.errors.empty()) << r.errors.front();
    EXPECT_EQ(r.ran, batch.size());
  }
  int builds = 0, reused = 0;
  for (std::size_t u = 0; u < a0.size(); ++u) {
    const Json j = read_json_file(patch_dir(dir + "/units", u) + "/result.json");
    const bool reuse = j.at("notes").get<std::string>().find("reused tilted bed") != std::string::npos;
    (reuse ? reused : builds) += 1;
  }
  EXPECT_EQ(builds, 2);  // one per key
  EXPECT_EQ(reused, 3);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir + "/beds")) files += e.path().filename().string().rfind("tilted_", 0) == 0;
  EXPECT_EQ(files, 2);
}
