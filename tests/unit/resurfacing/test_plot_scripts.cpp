// The three resurfacing plot scripts run on tiny synthetic inputs (written by the C++ writers
// where one exists, so the file formats are checked end to end) and write a PNG. Skipped
// when no python3 with matplotlib and numpy is found ($TIDESURF_PYTHON, python3,
// /usr/bin/python3, the first that has both).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "components/resurfacing/response_table.hpp"
#include "components/resurfacing/resurfacing_statistics.hpp"

using namespace tidesurf;
namespace fs = std::filesystem;

namespace {

std::string find_python() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("TIDESURF_PYTHON")) candidates.emplace_back(env);
  candidates.emplace_back("python3");
  candidates.emplace_back("/usr/bin/python3");
  for (const auto& py : candidates)
    if (std::system(("'" + py + "' -c 'import matplotlib, numpy' >/dev/null 2>&1").c_str()) == 0)
      return py;
  return "";
}

bool is_png(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  return f.gcount() == 8 && std::string(sig + 1, 3) == "PNG" && fs::file_size(p) > 1000;
}

class PlotScripts : public ::testing::Test {
 protected:
  void SetUp() override {
    py_ = find_python();
    if (py_.empty()) GTEST_SKIP() << "no python3 with matplotlib and numpy (install python3-matplotlib)";
    dir_ = fs::path(::testing::TempDir()) / ("tidesurf_resurf_plots_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  int run(const std::string& script, const std::string& args) const {
    const std::string cmd = "'" + py_ + "' '" + std::string(TIDESURF_SOURCE_DIR) + "/scripts/plots/" +
                            script + "' " + args + " > '" + (dir_ / "log.txt").string() + "' 2>&1";
    return std::system(cmd.c_str());
  }
  std::string log() const {
    std::ifstream f(dir_ / "log.txt");
    return std::string(std::istreambuf_iterator<char>(f), {});
  }
  std::string py_;
  fs::path dir_;
};

}  // namespace

TEST_F(PlotScripts, BinsHeatMap) {
  const auto t = bin_patch_results({{2, -1.8, 0.5}, {12, 0.2, 1.5}, {32, 1.2, 6.0}, {33, 1.4, 4.0}});
  write_bins_csv((dir_ / "bins.csv").string(), t);
  ASSERT_EQ(run("plot_bins.py", "'" + (dir_ / "bins.csv").string() + "' '" + (dir_ / "bins.png").string() + "'"), 0) << log();
  EXPECT_TRUE(is_png(dir_ / "bins.png"));
  // A wrong header is refused with a message, not a traceback.
  std::ofstream(dir_ / "bad.csv") << "a,b\n1,2\n";
  EXPECT_NE(run("plot_bins.py", "'" + (dir_ / "bad.csv").string() + "' '" + (dir_ / "bad.png").string() + "'"), 0);
  EXPECT_NE(log().find("header must be"), std::string::npos) << log();
}

TEST_F(PlotScripts, ResurfacingMapBothHemispheres) {
  std::ofstream f(dir_ / "facets.csv");
  f << "facet,cx_m,cy_m,cz_m,area_m2,slope_deg,expected_resurfacing_pct\n";
  for (int k = 0; k < 200; ++k) {  // a Fibonacci sphere, resurfacing rising toward +z
    const double z = -1 + 2 * (k + 0.5) / 200, phi = 2.39996 * k, r = std::sqrt(1 - z * z);
    f << k << "," << 180 * r * std::cos(phi) << "," << 150 * r * std::sin(phi) << "," << 120 * z
      << "," << 90 + k % 5 << ",10," << (k % 40 == 0 ? std::string("nan") : std::to_string(std::max(0.0, 4 * z)))
      << "\n";
  }
  f.close();
  ASSERT_EQ(run("plot_resurfacing_map.py", "'" + (dir_ / "facets.csv").string() + "' '" +
                                               (dir_ / "map.png").string() + "' --axis y"), 0) << log();
  EXPECT_TRUE(is_png(dir_ / "map.png"));
}

// A probability map with no facet at the threshold (an interim or quiet table) still draws, and
// says so in its title, with its own colour-bar label.
TEST_F(PlotScripts, AllZeroProbabilityMapSaysSo) {
  std::ofstream f(dir_ / "prob.csv");
  f << "facet,cx_m,cy_m,cz_m,area_m2,probability_ge3_pct\n";
  for (int k = 0; k < 50; ++k) {
    const double z = -1 + 2 * (k + 0.5) / 50, phi = 2.39996 * k, r = std::sqrt(1 - z * z);
    f << k << "," << 100 * r * std::cos(phi) << "," << 100 * r * std::sin(phi) << "," << 100 * z << ",90,0\n";
  }
  f.close();
  ASSERT_EQ(run("plot_resurfacing_map.py", "'" + (dir_ / "prob.csv").string() + "' '" + (dir_ / "prob.png").string() +
                                               "' --column probability_ge3_pct --label 'orientations (%)'"),
            0) << log();
  EXPECT_TRUE(is_png(dir_ / "prob.png"));
  EXPECT_NE(log().find("0 on every facet"), std::string::npos) << log();
}

TEST_F(PlotScripts, OrientationsFigure) {
  // Rows from the C++ writer for three orientations with different class figures.
  std::string csv = orientations_csv_header();
  const auto t = bin_patch_results({{2, 0.1, 0.2}, {20, 0.7, 3.5}, {32, 0.2, 5.0}});
  for (int o = 0; o < 3; ++o) {
    const double shift = 0.4 * o;
    const auto s = extrapolate(t, {1, 4, 18, 22, 31, 33}, {0.1, 0.2, 0.6 + shift, 0.8, 0.1, 0.3},
                               {1, 1, 1, 1, 1, 1}, {});
    csv += orientations_csv_rows("r0" + std::to_string(o), s);
  }
  std::ofstream(dir_ / "orientations.csv") << csv;
  ASSERT_EQ(run("plot_orientations.py", "'" + (dir_ / "orientations.csv").string() + "' '" +
                                            (dir_ / "orientations.png").string() + "'"), 0) << log();
  EXPECT_TRUE(is_png(dir_ / "orientations.png"));
}

TEST_F(PlotScripts, MotionTimesFromTheResponseTable) {
  // patches.csv from the C++ writer: three patches moved (first motion -25, -40 and -10 min;
  // most moving -20, -5 and +15 min), one did not (NaN times).
  std::vector<ResponsePatch> p(4);
  const double first[] = {-1500, -2400, -600, std::nan("")}, most[] = {-1200, -300, 900, std::nan("")};
  for (int k = 0; k < 4; ++k) {
    p[k].orientation = "x";
    p[k].facet = 10 + k;
    p[k].moved = k < 3 ? 5 : 0;
    p[k].first_motion_s = first[k];
    p[k].most_moving_s = most[k];
  }
  std::ofstream(dir_ / "patches.csv") << patches_csv(p);
  ASSERT_EQ(run("plot_motion_times.py", "'" + (dir_ / "patches.csv").string() + "' '" +
                                            (dir_ / "times.png").string() + "'"), 0) << log();
  EXPECT_TRUE(is_png(dir_ / "times.png"));
  // The printed summary is the figure's numbers: 2 of the 3 first motions and 2 of the 3 peaks
  // fall within the half hour before perigee.
  EXPECT_NE(log().find("first grain moved: 3 of 4 patches; median -25 min; 67 % in [-30, 0] min"), std::string::npos) << log();
  EXPECT_NE(log().find("most grains moving: 3 of 4 patches; median -5 min; 67 % in [-30, 0] min"), std::string::npos) << log();
  std::ofstream(dir_ / "bad.csv") << "a,b\n1,2\n";
  EXPECT_NE(run("plot_motion_times.py", "'" + (dir_ / "bad.csv").string() + "' '" + (dir_ / "bad.png").string() + "'"), 0);
  EXPECT_NE(log().find("header must hold"), std::string::npos) << log();
}
