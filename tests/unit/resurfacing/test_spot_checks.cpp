// spot_checks.hpp: which patches of a table a study reruns live, and how they are reported.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "components/resurfacing/spot_checks.hpp"

using namespace tidesurf;
using ::testing::HasSubstr;
using ::testing::Not;

namespace {

ResponsePatch patch(const char* orientation, std::size_t facet, double slope, double variation, double pct, long moved) {
  return ResponsePatch{orientation, facet, slope, variation, /*a0_mps2=*/0.0, moved, pct};
}

ResponseTable table_of(const std::vector<ResponsePatch>& patches) {
  ResponseTable t;
  t.patches = patches;
  t.bins = bin_response(patches, BinEdges::study());
  return t;
}

}  // namespace

TEST(SpotChecks, OnePatchFromEachOfTheMostActiveBinsTheOneNearestItsMean) {
  // Bin A (32 deg, +0.7 deg): 2, 5, 9 % (mean 5.33: the 5 % patch); bin B (27 deg, +1.2 deg): 1, 3 %
  // (mean 2: both 1 away, the first); bin C (12 deg, -0.3 deg): 0 %; a patch beyond the grid
  // (slope 40 deg) is clamped into the top slope row, its own bin D at 0.5 %.
  const ResponseTable t = table_of({patch("x", 10, 32, 0.7, 2, 4), patch("y", 11, 33, 0.8, 5, 9),
                                    patch("z", 12, 31, 0.6, 9, 20), patch("x", 20, 27, 1.2, 1, 2),
                                    patch("x", 21, 28, 1.3, 3, 6), patch("y", 30, 12, -0.3, 0, 0),
                                    patch("z", 40, 40, 0.1, 0.5, 1)});
  EXPECT_EQ(spot_check_patches(t, 2), (std::vector<std::size_t>{1, 3}));
  EXPECT_EQ(spot_check_patches(t, 3), (std::vector<std::size_t>{1, 3, 6}));
  EXPECT_EQ(spot_check_patches(t, 10).size(), 4u) << "no more checks than bins holding patches";
  EXPECT_TRUE(spot_check_patches(t, 0).empty());
  EXPECT_TRUE(spot_check_patches(table_of({}), 2).empty());
  // A run of orientation x only can rerun patches 0, 3, 4: bin A's usable patch is 0 (the only x
  // one), bin B's still 3; bins without an x patch are passed over, not reported as unrunnable.
  auto only_x = [](const ResponsePatch& p) { return p.orientation == "x"; };
  EXPECT_EQ(spot_check_patches(t, 2, only_x), (std::vector<std::size_t>{0, 3}));
  EXPECT_EQ(spot_check_patches(t, 10, only_x).size(), 2u) << "bins C and D hold no x patch";
  EXPECT_TRUE(spot_check_patches(t, 2, [](const ResponsePatch&) { return false; }).empty());
  // The bin reported beside patch 6 is the edge bin it was clamped into (30-35 deg).
  const BinStats& b = t.bins.bins[response_bin(t.bins, t.patches[6])];
  EXPECT_EQ(b.slope_lo_deg, 30);
  EXPECT_EQ(b.count, 1u);
}

TEST(SpotChecks, TheLineAndTheCsvSayWhetherTheLiveRerunGaveTheTablesBits) {
  SpotCheck c;
  c.patch = patch("random_3", 1718, 32.04, 0.71, 2.25, 31);
  c.bin.slope_lo_deg = 30, c.bin.slope_hi_deg = 35, c.bin.dslope_lo_deg = 0.5, c.bin.dslope_hi_deg = 1;
  c.bin.count = 4, c.bin.mean_pct = 1.9, c.bin.se_pct = 0.61;
  c.ran = true, c.live_moved = 31, c.live_resurfaced_pct = 2.25, c.live_wall_s = 812;
  EXPECT_EQ(spot_check_line(c),
            "spot check random_3/1718 (slope 32.0 deg, variation +0.71 deg; bin 30-35 deg, +0.5..+1 deg): live 2.25 % "
            "(31 grains moved, 812 s), table 2.25 % (31), the same; bin mean 1.9 +- 0.61 % (standard error, 4 patches)");
  SpotCheck d = c;
  d.live_resurfaced_pct = 2.2500000001;
  EXPECT_THAT(spot_check_line(d), HasSubstr("DIFFERENT from the table's result for the same inputs"));
  SpotCheck e = c;
  e.same_inputs = false;
  EXPECT_THAT(spot_check_line(e), HasSubstr("from other inputs than the table's patch"));
  SpotCheck z = c;  // equal zeros say nothing about grain motion, and the line says so
  z.patch.moved = 0, z.patch.resurfaced_pct = 0, z.live_moved = 0, z.live_resurfaced_pct = 0;
  EXPECT_THAT(spot_check_line(z), HasSubstr("the same (no grain moved in either: this checks the inputs and the determinism"));
  EXPECT_THAT(spot_check_line(c), Not(HasSubstr("no grain moved")));
  SpotCheck n = c;
  n.ran = false, n.why_not = "its orientation 'q' is not among this run's, for now";
  EXPECT_THAT(spot_check_line(n), HasSubstr("not rerun: its orientation 'q'"));
  const std::string csv = spot_checks_csv({c, d, e, n});
  EXPECT_THAT(csv, HasSubstr("\nrandom_3,1718,32.04,0.71,30,35,0.5,1,4,1.9,0.61,31,2.25,31,2.25,812.0,same\n"));
  EXPECT_THAT(csv, HasSubstr(",different\n"));
  EXPECT_THAT(csv, HasSubstr(",other inputs\n"));
  EXPECT_THAT(csv, HasSubstr(",,,not rerun: its orientation 'q' is not among this run's; for now\n"));
}

// The committed table's patches.csv is what a spot check compares with: it must give back the
// patch's own double (x/929 of the Apophis table, 1 grain, 0.0689089760101208 %, was reported
// DIFFERENT when the file kept 10 digits).
TEST(SpotChecks, PatchesCsvGivesBackTheSameDoublesForTheBitwiseComparison) {
  ResponsePatch p = patch("x", 929, 22.8674499636744, 0.6155528465992188, 0.0689089760101208, 1);
  p.first_motion_s = -1199.9939375727554;
  p.unit_key = "fb1b390e11b6752e";
  const std::string path = (std::filesystem::temp_directory_path() / "tidesurf_spot_patches.csv").string();
  std::ofstream(path) << patches_csv({p});
  const auto back = read_patches_csv(path);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].resurfaced_pct, p.resurfaced_pct);
  EXPECT_EQ(back[0].initial_slope_deg, p.initial_slope_deg);
  EXPECT_EQ(back[0].first_motion_s, p.first_motion_s);
  EXPECT_EQ(back[0].moved, 1);
  std::filesystem::remove(path);
}
