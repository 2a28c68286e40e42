// The study through the command line, at a tiny size (same code paths as the full study): one
// response table for three orientations, reused by a second scenario and refused by one of
// other DEM parameters; the threaded run and `mpirun -np 2` agree; a killed study resumes; a
// table from the patch store with live spot checks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "components/output/plot_script.hpp"
#include "components/resurfacing/response_table.hpp"
#include "components/resurfacing/surface_arrays.hpp"
#include "framework/json.hpp"
#include "tests/integration/cli_helpers.hpp"

using namespace tidesurf::testing_cli;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

// Tiny DEM patches: 50 grains, minutes of tilt and settle (what the study does, not its physics).
// Almost no rolling and twisting resistance, so that the steeper patches move grains and the
// equality tests below compare results that are not all zero (they assert it).
std::string study_yaml(const std::string& dir, const std::string& extra, bool sweep) {
  return "time: {start: -0.15 h, stop: 0 h, sync: 60 s}\n"
         "components:\n"
         "  body:\n    type: body.shape\n    file: " + source("data/shapes/apophis_brozovic2018.obj") + "\n"
         "  gravity:\n    type: gravity.point_mass\n"   // the cheapest field: this test is about the study
         "  earth:\n    type: ephemeris.hyperbola\n    perigee_radius: 3 R_earth\n"
         "  spin:\n    type: spin.cvode\n    orientation: {earth_axis: x}\n"
         "  surface:\n    type: surface.acceleration\n"
         "  study:\n    type: study.resurfacing\n    particles: 50\n    box: 1.2 m\n"
         "    tilt_time: 0.003 h\n    settle_time: 0.003 h\n    contact_law: constant_stiffness\n    expected_speed: 0.001 m/s\n"
         "    mu_r: 0.02\n    mu_t: 0.02\n"
         "    record_interval: 120 s\n    bootstrap: 200\n    cache_dir: " + dir + "/beds\n" + extra +
         "  map:\n    type: output.vtk_surface\n"
         "outputs: [study, map]\n" +
         (sweep ? "sweep:\n  cases:\n    x: {components.spin.orientation: {earth_axis: x}}\n"
                  "    y: {components.spin.orientation: {earth_axis: y}}\n"
                  "    z: {components.spin.orientation: {earth_axis: z}}\n"
                : "");
}

/// The three-orientation sweep with a 3-patch table kept in DIR/store.
std::string three_patch_store_study(const std::string& dir, const std::string& file) {
  return write(dir + "/" + file, study_yaml(dir, "    patches: 3\n    patch_store: " + dir + "/store\n", true));
}

std::string tiny_study(const std::string& dir) {
  return write(dir + "/tiny.yaml", study_yaml(dir, "    patches: 3\n", false));
}

bool have_result(const std::string& units_dir) {
  if (!std::filesystem::exists(units_dir)) return false;
  for (const auto& e : std::filesystem::recursive_directory_iterator(units_dir))
    if (e.path().filename() == "result.json") return true;
  return false;
}

bool have_mpirun() { return std::system("command -v mpirun >/dev/null 2>&1") == 0; }

// Grains moved over all patches of a table (an equality of tables that moved nothing proves little).
long moved_in(const std::string& patches_csv) {
  long n = 0;
  for (const auto& p : tidesurf::read_patches_csv(patches_csv)) n += p.moved;
  return n;
}

// patches.csv without its wall-time and orientation columns (two runs of one orientation in
// folders of other names: the orientation is the folder name).
std::string without_wall_time(const std::string& path) {
  std::string out;
  for (const auto& p : tidesurf::read_patches_csv(path))
    out += std::to_string(p.facet) + "," + std::to_string(p.resurfaced_pct) + "," + p.unit_key + "\n";
  return out;
}

}  // namespace

TEST(Study, ThreeOrientationsShareOneTableThatASecondScenarioReusesAndOtherDemParametersAreRefused) {
  const std::string dir = temp_dir("study_table");
  const std::string scenario = write(dir + "/three.yaml", study_yaml(dir, "    patches: 12\n    unit_threads: 2\n", true));
  Result r = run("run " + scenario + " --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("x: global expected resurfaced fraction"));
  EXPECT_THAT(r.output, HasSubstr("(95 %: "));
  EXPECT_THAT(r.output, HasSubstr("12 patches, 12 computed in this run"));

  // One table whose patches come from all three orientations.
  const auto patches = tidesurf::read_patches_csv(dir + "/out/response/patches.csv");
  ASSERT_EQ(patches.size(), 12u);
  std::set<std::string> from;
  for (const auto& p : patches) from.insert(p.orientation);
  EXPECT_EQ(from, (std::set<std::string>{"x", "y", "z"}));
  const tidesurf::Json table = tidesurf::read_json_file(dir + "/out/response/response.json");
  const std::string digest = table.at("dem_digest").get<std::string>();
  EXPECT_EQ(digest.size(), 16u);
  EXPECT_EQ(table.at("dem_parameters").at("particles").get<std::string>(), "50");
  EXPECT_THAT(table.at("engine").get<std::string>(), HasSubstr("git"));
  EXPECT_THAT(read(dir + "/out/response/bins.csv"), HasSubstr("count,mean_pct,std_pct,se_pct"));

  // The three orientations name the same table and carry the maps with their errors.
  std::vector<std::vector<double>> pct;
  for (const char* c : {"x", "y", "z"}) {
    const tidesurf::Json s = tidesurf::read_json_file(dir + "/out/" + c + "/summary.json");
    EXPECT_EQ(s.at("response_table").at("dem_digest").get<std::string>(), digest) << c;
    EXPECT_EQ(s.at("global_expected_resurfacing_pct_95").size(), 2u) << c;
    EXPECT_TRUE(s.contains("global_expected_resurfacing_pct")) << c;
    EXPECT_TRUE(s.at("binning").contains("facets_zero_filled")) << c;
    const auto a = tidesurf::read_cell_arrays(dir + "/out/" + c + "/surface.vtp",
                                              {"expected_resurfacing_pct", "expected_resurfacing_se_pct", "slope_deg"});
    ASSERT_EQ(a[0].size(), 3996u);
    pct.push_back(a[0]);
  }
  // Per facet across the orientations, against a hand count of the three maps.
  const auto across = tidesurf::read_cell_arrays(dir + "/out/surface.vtp",
                                                 {"probability_ge3_pct", "mean_expected_resurfacing_pct", "orientations_counted"});
  for (std::size_t f = 0; f < 3996; ++f) {
    int n = 0, ge = 0;
    double sum = 0;
    for (const auto& o : pct)
      if (!std::isnan(o[f])) ++n, sum += o[f], ge += o[f] >= 3.0;
    ASSERT_EQ(across[2][f], n) << f;
    if (n == 0) continue;
    ASSERT_NEAR(across[0][f], 100.0 * ge / n, 1e-9) << f;
    ASSERT_NEAR(across[1][f], sum / n, 1e-9 * (1 + std::fabs(sum))) << f;
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/out/orientations.csv"));
  // The seed's statements beside the run (scripts/plots/seed_statements.py; skipped, with a
  // note, where the plotting Python is missing).
  if (tidesurf::find_plot_python("").empty()) {
    EXPECT_THAT(r.output, HasSubstr("figure skipped"));
  } else {
    EXPECT_THAT(read(dir + "/out/seed_statements.md"), HasSubstr("| about 1 % of the whole surface resurfaced |"));
  }

  // The same scenario again: the finished table is not recomputed.
  r = run("run " + scenario + " --out " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("finished earlier (DEM digest " + digest + "): 12 patches, 0 computed"));

  // Another scenario of the same DEM parameters names the table: 0 patches computed.
  const std::string reuse = write(dir + "/reuse.yaml",
                                  study_yaml(dir, "    response_table: " + dir + "/out/response\n", false));
  r = run("run " + reuse + " --out " + dir + "/reuse");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("12 patches, 0 computed"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/reuse/response"));
  EXPECT_EQ(tidesurf::read_json_file(dir + "/reuse/summary.json").at("response_table").at("dem_digest"), digest);

  // One of other DEM parameters is refused before any work, naming the parameter.
  const std::string other = write(dir + "/other.yaml", study_yaml(dir, "    mu_s: 0.9\n    response_table: " + dir +
                                                                    "/out/response/response.json\n", false));
  r = run("run " + other + " --out " + dir + "/other");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("mu_s (table 1, scenario 0.90000000000000002)"));
  EXPECT_THAT(r.output, HasSubstr("response_table"));
}

TEST(Study, ThreadedAndMpiRunsAgreeAndALostUnitIsRecomputedAlone) {
  std::string dir = temp_dir("study");
  std::string scenario = tiny_study(dir);
  Result r = run("run " + scenario + " --out " + dir + "/threads");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("global expected resurfaced fraction"));
  for (const char* f : {"summary.json", "response/bins.csv", "response/patches.csv", "response/response.json"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/threads/" + f)) << f;
  const std::string bins = read(dir + "/threads/response/bins.csv");
  const std::string patches = without_wall_time(dir + "/threads/response/patches.csv");
  ASSERT_GT(moved_in(dir + "/threads/response/patches.csv"), 0) << "the patches compared below moved nothing";
  // The run's values use summary.json's name for the global fraction (one name, issue 17).
  const std::string values = read(dir + "/threads/values.csv");
  EXPECT_THAT(values, HasSubstr("\nstudy.global_expected_resurfacing_pct,"));
  EXPECT_THAT(values, HasSubstr("\nstudy.global_expected_resurfacing_pct_95_lo,"));
  EXPECT_THAT(values, HasSubstr("\nstudy.global_expected_resurfacing_pct_95_hi,"));
  EXPECT_THAT(values, Not(HasSubstr("global_pct")));

  // Lose the table and one finished unit (as a kill mid-study would): the rerun computes that one.
  std::string victim;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir + "/threads/response/units"))
    if (e.path().filename() == "result.json") victim = e.path().string();
  ASSERT_FALSE(victim.empty());
  std::filesystem::remove(victim);
  std::filesystem::remove(dir + "/threads/response/response.json");
  r = run("run " + scenario + " --out " + dir + "/threads");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("round 0: 3 patches, 2 finished earlier or on other ranks, 1 to run here"));
  EXPECT_EQ(read(dir + "/threads/response/bins.csv"), bins);
  EXPECT_EQ(without_wall_time(dir + "/threads/response/patches.csv"), patches);

  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed (scripts/setup installs openmpi-bin)";
  r = run_command("mpirun --allow-run-as-root --oversubscribe -np 2 " + std::string(TIDESURF_BINARY) + " run " +
                  scenario + " --out " + dir + "/mpi");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read(dir + "/mpi/response/bins.csv"), bins);
  EXPECT_EQ(without_wall_time(dir + "/mpi/response/patches.csv"), patches);
  // The summaries agree but for the bookkeeping of who computed what and where.
  auto figures = [](const std::string& path) {
    tidesurf::Json j = tidesurf::read_json_file(path);
    j.erase("orientation");
    j.erase("response_table");
    return j;
  };
  EXPECT_EQ(figures(dir + "/threads/summary.json"), figures(dir + "/mpi/summary.json"));
}

TEST(Study, KilledMidwayResumesRecomputingOnlyUnfinishedUnits) {
  std::string dir = temp_dir("study_kill");
  std::string scenario = tiny_study(dir);
  Result r = run("run " + scenario + " --out " + dir + "/whole --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_GT(moved_in(dir + "/whole/response/patches.csv"), 0) << "the patches compared below moved nothing";
  // Killed (SIGKILL, as kill -9) right after its first unit finished: a deterministic point.
  const std::string out = dir + "/killed";
  r = run_command("TIDESURF_TEST_KILL_AFTER_UNITS=1 " + std::string(TIDESURF_BINARY) + " run " + scenario +
                  " --out " + out + " --set components.study.unit_threads=1 --quiet");
  EXPECT_NE(r.exit_code, 0) << r.output;
  ASSERT_TRUE(have_result(out + "/response/units"));
  ASSERT_FALSE(std::filesystem::exists(out + "/response/response.json"));
  r = run("run " + scenario + " --out " + out + " --set components.study.unit_threads=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("round 0: 3 patches, 1 finished earlier or on other ranks, 2 to run here"));
  EXPECT_EQ(read(out + "/response/bins.csv"), read(dir + "/whole/response/bins.csv"));
  EXPECT_EQ(without_wall_time(out + "/response/patches.csv"), without_wall_time(dir + "/whole/response/patches.csv"));
}

TEST(Study, PatchStoreKeepsFinishedPatchesForARunInAnotherFolder) {
  const std::string dir = temp_dir("study_store");
  const std::string scenario = three_patch_store_study(dir, "stored.yaml");
  Result r = run("run " + scenario + " --out " + dir + "/first");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("3 patches, 3 computed in this run"));
  // The store holds each patch's small files (under its orientation, the sweep case) and its
  // own store.json, nothing else.
  std::set<std::string> keys, names;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir + "/store"))
    if (e.is_regular_file()) {
      names.insert(e.path().filename().string());
      if (e.path().filename() == "result.json")
        keys.insert(tidesurf::read_json_file(e.path().string()).at("inputs_key").get<std::string>());
    }
  EXPECT_EQ(names, (std::set<std::string>{"result.json", "moved.csv", "store.json"}));
  std::set<std::string> table_keys;
  for (const auto& p : tidesurf::read_patches_csv(dir + "/first/response/patches.csv")) table_keys.insert(p.unit_key);
  ASSERT_EQ(table_keys.size(), 3u);
  EXPECT_EQ(keys, table_keys);
  ASSERT_GT(moved_in(dir + "/first/response/patches.csv"), 0) << "the patches compared below moved nothing";

  // A run into a fresh folder (a new session: out/ is gone) computes nothing and gives the same table.
  r = run("run " + scenario + " --out " + dir + "/second");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("round 0: 3 patches, 3 finished earlier or on other ranks, 0 to run here"));
  EXPECT_THAT(r.output, HasSubstr("3 patches, 0 computed in this run"));
  EXPECT_EQ(read(dir + "/second/response/bins.csv"), read(dir + "/first/response/bins.csv"));
  EXPECT_EQ(without_wall_time(dir + "/second/response/patches.csv"),
            without_wall_time(dir + "/first/response/patches.csv"));

  // The store belongs to one set of DEM parameters: another is refused before any work, naming it.
  r = run("run " + scenario + " --out " + dir + "/third --set components.study.mu_s=0.7");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("patch_store"));
  EXPECT_THAT(r.output, HasSubstr("mu_s (table"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/third/response/units"));

  // Spot checks (issue 16 item 4): the table read from the store, two of its patches from its
  // most active bins rerun live beside it. Same inputs, same engine: the same bits.
  r = run("run " + scenario + " --out " + dir + "/fourth --set components.study.spot_checks=2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("3 patches, 0 computed in this run"));
  EXPECT_THAT(r.output, HasSubstr("spot checks: 2 of the table's patches rerun live from its most active bins"));
  EXPECT_THAT(r.output, HasSubstr(", the same; bin mean"));
  const std::string csv = read(dir + "/fourth/response/spot_checks/spot_checks.csv");
  std::istringstream rows(csv);
  std::string line;
  std::getline(rows, line);  // header
  int checks = 0;
  double first_pct = -1;
  while (std::getline(rows, line)) {
    ++checks;
    EXPECT_THAT(line, ::testing::EndsWith(",same")) << line;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 17u) << line;
    if (checks == 1) first_pct = std::stod(f[12]);
    EXPECT_EQ(f[12], f[14]) << "table and live resurfaced % differ: " << line;
    EXPECT_EQ(f[11], f[13]) << "table and live moved counts differ: " << line;
  }
  EXPECT_EQ(checks, 2) << csv;
  EXPECT_GT(first_pct, 0) << "the most active bin's patch resurfaced nothing: the equality above shows little";
  // Live: each rerun wrote its own unit folder (never read back from the store or the table).
  EXPECT_TRUE(have_result(dir + "/fourth/response/spot_checks"));
}


// finished_only: an interim table from the finished patches of the pilot (a table built across
// sessions, viewed before it is done), marked as such, never taken as the finished table.
TEST(Study, FinishedOnlyGivesAnInterimTableOfTheFinishedPatchesThatALaterRunCompletes) {
  const std::string dir = temp_dir("study_interim");
  const std::string scenario = three_patch_store_study(dir, "interim.yaml");
  // Nothing finished yet: refused, saying what to do.
  const Result refused = run("run " + scenario + " --out " + dir + "/empty --set components.study.finished_only=true");
  EXPECT_THAT(refused.output, HasSubstr("finished_only: none of the pilot's 3 patches is finished"));
  EXPECT_NE(refused.exit_code, 0) << refused.output;
  Result r = run("run " + scenario + " --out " + dir + "/full");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto full = tidesurf::read_patches_csv(dir + "/full/response/patches.csv");
  ASSERT_EQ(full.size(), 3u);
  ASSERT_GT(moved_in(dir + "/full/response/patches.csv"), 0) << "the patches compared below moved nothing";
  // Take one patch out of the store (a session cut short): the interim table holds the other two.
  const auto& gone = full.back();
  std::filesystem::remove_all(dir + "/store/" + gone.orientation + "/patch_" + std::to_string(gone.facet));
  r = run("run " + scenario + " --out " + dir + "/view --set components.study.finished_only=true");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("interim (finished_only): 2 of the pilot's 3 patches are finished; none is computed"));
  EXPECT_THAT(r.output, HasSubstr("an interim table, the pilot's finished patches only, 0 computed now"));
  const auto interim = tidesurf::read_patches_csv(dir + "/view/response/patches.csv");
  ASSERT_EQ(interim.size(), 2u);
  for (const auto& p : interim) {
    const auto same = std::find_if(full.begin(), full.end(), [&](const auto& f) { return f.unit_key == p.unit_key; });
    ASSERT_NE(same, full.end()) << "an interim patch that the full table does not have";
    EXPECT_EQ(p.resurfaced_pct, same->resurfaced_pct);
    EXPECT_NE(p.unit_key, gone.unit_key);
  }
  // Slope rows without a patch are 0 by the empty-bin rule: where the summary counts such area,
  // the console line says that the global mean holds unmeasured zeros.
  if (tidesurf::read_json_file(dir + "/view/x/summary.json").value("frac_area_zero_filled", 0.0) > 0) EXPECT_THAT(r.output, HasSubstr("% of the area in slope rows without a patch (0 there, not measured)"));
  const tidesurf::Json j = tidesurf::read_json_file(dir + "/view/response/response.json");
  EXPECT_TRUE(j.value("interim", false));
  EXPECT_THAT(j.at("protocol").at("interim").get<std::string>(), HasSubstr("2 of the pilot's 3 patches"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/view/response/units/" + gone.orientation + "/patch_" +
                                       std::to_string(gone.facet) + "/result.json"))
      << "finished_only computed a patch";
  // A scenario naming that interim table (as the README default names the committed one) says it
  // is interim wherever it prints the table's numbers, and the seed's statements find the table.
  r = run("run " + scenario + " --out " + dir + "/named --set components.study.response_table=" + dir + "/view/response");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("0 computed; an interim table (finished_only: 2 of the pilot's 3 patches"));
  EXPECT_THAT(r.output, HasSubstr("an interim table, the pilot's finished patches only, 0 computed now"));
  EXPECT_TRUE(tidesurf::read_json_file(dir + "/named/x/summary.json").at("response_table").value("interim", false));
  if (!tidesurf::find_plot_python("").empty())
    EXPECT_THAT(read(dir + "/named/seed_statements.md"), HasSubstr("**An interim table**"));
  // The same folder without finished_only: the interim table is not taken; the missing patch is
  // computed (the same bits as before) and the table is whole.
  r = run("run " + scenario + " --out " + dir + "/view");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("an interim table of an earlier run, not taken"));
  EXPECT_THAT(r.output, HasSubstr("3 patches, 1 computed in this run"));
  EXPECT_FALSE(tidesurf::read_json_file(dir + "/view/response/response.json").value("interim", false));
  EXPECT_EQ(without_wall_time(dir + "/view/response/patches.csv"), without_wall_time(dir + "/full/response/patches.csv"));
}

// bed_seeds: the table's patches spread over several beds, each facet on the bed patch_bed_seed
// gives it (result.json says which), each bed built once in the cache; a spot check reruns a
// patch on its own bed and gets the table's bits.
TEST(Study, BedSeedsSpreadTheTableOverBedsThatSpotChecksFindAgain) {
  const std::string dir = temp_dir("study_bed_seeds");
  const std::string scenario = write(
      dir + "/beds.yaml", study_yaml(dir, "    patches: 6\n    bed_seeds: 3\n    patch_store: " + dir + "/store\n", true));
  Result r = run("run " + scenario + " --out " + dir + "/first");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::ContainsRegex("patch [a-z]+/[0-9]+ \\(bed [1-3]\\)")) << "the progress names the bed";
  std::set<long> seeds;
  int results = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir + "/store")) {
    if (e.path().filename() != "result.json") continue;
    const tidesurf::Json j = tidesurf::read_json_file(e.path().string());
    const std::string orientation = e.path().parent_path().parent_path().filename().string();
    const std::size_t facet = j.at("facet").get<std::size_t>();
    EXPECT_EQ(j.at("bed_seed").get<long>(), static_cast<long>(tidesurf::patch_bed_seed(1, 3, orientation, facet)))
        << e.path();
    seeds.insert(j.at("bed_seed").get<long>());
    ++results;
  }
  EXPECT_EQ(results, 6);
  EXPECT_GE(seeds.size(), 2u) << "six patches on three beds all landed on one";
  int beds = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/beds")) beds += e.path().extension() == ".bed" &&
                                                                                 e.path().filename().string().rfind("bed_", 0) == 0;
  // One base bed per seed used, and the seed's own (built before the units start) if unused.
  EXPECT_GE(beds, static_cast<int>(seeds.size()));
  EXPECT_LE(beds, static_cast<int>(seeds.size()) + (seeds.count(1) ? 0 : 1));
  r = run("run " + scenario + " --out " + dir + "/second --set components.study.spot_checks=1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("6 patches, 0 computed in this run"));
  EXPECT_THAT(r.output, HasSubstr(", the same; bin mean"));
}
