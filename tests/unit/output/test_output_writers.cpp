// The output family's writers on a small real run (a 12-facet cube, point-mass gravity, the
// default hyperbola, uniform spin, a 20 min window): what they write is checked against the
// run's own numbers (the tape's samples, the sync grid, the declared units), and a bad
// parameter is refused at its key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "components/surface/patch_frame.hpp"
#include "components/surface/tape_format.hpp"
#include "framework/angles.hpp"
#include "framework/errors.hpp"
#include "framework/runner.hpp"
#include "framework/scenario.hpp"
#include "framework/sync_grid.hpp"

using namespace tidesurf;

namespace {

constexpr double kStart = -600.0, kStop = 600.0, kSync = 120.0;

std::string out_dir_of_this_test() {
  return testing::TempDir() + "/tidesurf_output_" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

std::unique_ptr<Scenario> load(const std::string& writers, const std::string& outputs, const std::string& out_dir) {
  LoadOptions opt;
  opt.quiet = true;
  opt.out_dir = out_dir;
  std::filesystem::remove_all(out_dir);
  const std::string text =
      "scenario: {name: output_test}\n"
      "time: {epoch: 2029-04-13T21:46:12.746 TDB, start: -10 min, stop: 10 min, sync: 120 s}\n"
      "components:\n"
      "  body: {type: body.shape, file: " TIDESURF_TEST_DATA "/shapes/formats/cube_slashes.obj, unit: 100 m}\n"
      "  gravity: {type: gravity.point_mass, cache: false}\n"
      "  earth: {type: ephemeris.hyperbola}\n"
      "  spin: {type: spin.uniform, period: 2 h}\n"
      "  surface: {type: surface.acceleration}\n" +
      writers + "outputs: [" + outputs + "]\n";
  return Scenario::from_text(text, "output_test.yaml", testing::TempDir(), opt);
}

// A CSV file as columns by header name, every cell a number.
struct Csv {
  std::vector<std::string> header;
  std::map<std::string, std::vector<double>> col;
  std::size_t rows = 0;
};
Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  Csv c;
  std::string line, cell;
  std::getline(in, line);
  for (std::stringstream h(line); std::getline(h, cell, ',');) c.header.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream r(line);
    for (const auto& name : c.header) {
      std::getline(r, cell, ',');
      c.col[name].push_back(std::stod(cell));
    }
    ++c.rows;
  }
  return c;
}

}  // namespace

TEST(OutputWriters, FacetsCsvAndTapeAgreeOnEveryFacetsSlope) {
  const std::string dir = out_dir_of_this_test();
  auto sc = load("  facets: {type: output.facets_csv}\n  tape: {type: output.tape}\n", "facets, tape", dir);
  run_scenario(*sc);

  // The tape holds the sync grid's points, bit for bit.
  const Tape tape = Tape::read(dir + "/tape.bin");
  const SyncGrid grid(kStart, kStop, kSync);
  ASSERT_EQ(tape.facet_count(), 12u);
  ASSERT_EQ(tape.sample_count(), static_cast<std::size_t>(grid.intervals() + 1));
  for (std::size_t k = 0; k < tape.sample_count(); ++k) EXPECT_EQ(tape.times()[k], grid.time(long(k))) << k;

  // facets.csv: one row per facet, slopes in degrees, the same as patch_slope of the tape's
  // samples to the CSV's 9 digits (values of 10-60 deg: 1e-6 deg is a digit of margin).
  const Csv f = read_csv(dir + "/facets.csv");
  ASSERT_EQ(f.rows, 12u);
  for (const char* name : {"facet", "area_m2", "slope_deg", "initial_slope_deg", "max_slope_change_deg", "lofting"})
    ASSERT_EQ(f.col.count(name), 1u) << name;
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(f.col.at("facet")[i], double(i));
    const double s0 = rad_to_deg(patch_slope(tape.sample(i, 0)));
    EXPECT_NEAR(f.col.at("initial_slope_deg")[i], s0, 1e-6) << i;
    EXPECT_NEAR(f.col.at("slope_deg")[i], s0, 1e-6) << i;  // slope_deg is the slope at the start
    // max_slope_change_deg: the signed change of largest magnitude over the window.
    double extreme = 0;
    for (std::size_t k = 1; k < tape.sample_count(); ++k) {
      const double c = rad_to_deg(patch_slope(tape.sample(i, k))) - s0;
      if (std::fabs(c) > std::fabs(extreme)) extreme = c;
    }
    EXPECT_NEAR(f.col.at("max_slope_change_deg")[i], extreme, 1e-9 + 1e-8 * std::fabs(extreme)) << i;
    EXPECT_EQ(f.col.at("lofting")[i], 0.0) << i;
  }
}

TEST(OutputWriters, CsvWritesItsChannelsInTheRequestedUnitsAtEverySyncTime) {
  const std::string dir = out_dir_of_this_test();
  auto sc = load("  csv: {type: output.csv, file: earth.csv, channels: [earth.distance, body.spin_period], units: [km, h]}\n",
                 "csv", dir);
  run_scenario(*sc);
  const Csv c = read_csv(dir + "/earth.csv");
  const SyncGrid grid(kStart, kStop, kSync);
  ASSERT_EQ(c.rows, static_cast<std::size_t>(grid.intervals() + 1));
  ASSERT_EQ(c.header.size(), 3u);
  EXPECT_EQ(c.header[0], "t_s");
  const auto& t = c.col.at(c.header[0]);
  const auto& d_km = c.col.at(c.header[1]);
  const auto& p_h = c.col.at(c.header[2]);
  std::size_t closest = 0;
  for (std::size_t k = 0; k < c.rows; ++k) {
    EXPECT_EQ(t[k], grid.time(long(k))) << k;
    EXPECT_NEAR(p_h[k], 2.0, 1e-9) << k;  // the uniform spin's period, in h as asked
    if (d_km[k] < d_km[closest]) closest = k;
  }
  // In km, with perigee (the hyperbola's default 38011.5 km) at t = 0, the middle row.
  EXPECT_EQ(t[closest], 0.0);
  EXPECT_NEAR(d_km[closest], 38011.5, 1e-6);
}

TEST(OutputWriters, UnitsThatDoNotMatchTheColumnsAreRefusedAtTheirKey) {
  const std::string dir = out_dir_of_this_test();
  try {
    // Columns are known once the channels are (connect), so the refusal comes at the run's start.
    auto sc = load("  csv: {type: output.csv, channels: [earth.distance, body.spin_period], units: [km]}\n", "csv", dir);
    run_scenario(*sc);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("units"), std::string::npos) << what;
    EXPECT_NE(what.find("gives 1 units for 2 columns"), std::string::npos) << what;
  }
}
