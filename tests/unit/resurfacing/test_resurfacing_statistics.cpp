// Bins, extrapolation and the summary on a synthetic set of patch results whose means were
// computed by hand (the numbers in the comments are the hand computation).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "components/resurfacing/resurfacing_statistics.hpp"
#include "framework/errors.hpp"

using namespace tidesurf;

namespace {

// Means of a handful of small decimals: a few ulps; 1e-12 absolute is ample and still tight.
constexpr double kTol = 1e-12;

std::vector<PatchResult> synthetic_results() {
  return {
      {1.0, -2.0, 1.0}, {2.0, -1.9, 2.0}, {4.99, -1.51, 3.0},  // bin (0,0): mean 2, std sqrt(2/3)
      {35.0, 1.5, 10.0}, {30.0, 1.0, 6.0},  // last edges -> bin (6,6): mean 8, std 2
      {32.0, -1.6, 1.0},                     // bin (6,0): 1
      {16.0, -0.9, 1.0}, {18.0, 0.0, 5.0},   // bins (3,2): 1 and (3,4): 5 (0.0 is an inner edge)
      {22.0, 0.5, 4.0},                      // bin (4,5): 4 (0.5 is an inner edge)
      {5.0, -2.0, 7.0},                      // bin (1,0): 7 (5 is an inner edge)
      {40.0, 0.0, 99.0},                     // beyond 35 deg: not binned
  };
}

}  // namespace

TEST(ResurfacingStatistics, BinIndexEdgesGoUpExceptTheLast) {
  const auto e = BinEdges::seed();
  ASSERT_EQ(e.slope_deg, (std::vector<double>{0, 5, 10, 15, 20, 25, 30, 35}));
  ASSERT_EQ(e.dslope_deg, (std::vector<double>{-2, -1.5, -1, -0.5, 0, 0.5, 1, 1.5}));
  EXPECT_EQ(bin_index(e.slope_deg, 0.0), 0);
  EXPECT_EQ(bin_index(e.slope_deg, 4.999), 0);
  EXPECT_EQ(bin_index(e.slope_deg, 5.0), 1);
  EXPECT_EQ(bin_index(e.slope_deg, 30.0), 6);
  EXPECT_EQ(bin_index(e.slope_deg, 35.0), 6);  // the last edge closes the last bin
  EXPECT_EQ(bin_index(e.slope_deg, 35.0001), -1);
  EXPECT_EQ(bin_index(e.slope_deg, -0.1), -1);
  EXPECT_EQ(bin_index(e.slope_deg, NAN), -1);
  EXPECT_EQ(bin_index(e.dslope_deg, -2.0), 0);
  EXPECT_EQ(bin_index(e.dslope_deg, -0.5), 3);
  EXPECT_EQ(bin_index(e.dslope_deg, 0.0), 4);
  EXPECT_EQ(bin_index(e.dslope_deg, 1.5), 6);
}

TEST(ResurfacingStatistics, BinMeansCountsAndSpreads) {
  const auto t = bin_patch_results(synthetic_results());
  ASSERT_EQ(t.bins.size(), 49u);
  EXPECT_EQ(t.outside, 1u);
  EXPECT_EQ(t.at(0, 0).count, 3u);
  EXPECT_NEAR(t.at(0, 0).mean_pct, 2.0, kTol);
  EXPECT_NEAR(t.at(0, 0).std_pct, std::sqrt(2.0 / 3.0), kTol);  // population std of 1, 2, 3
  EXPECT_EQ(t.at(6, 6).count, 2u);
  EXPECT_NEAR(t.at(6, 6).mean_pct, 8.0, kTol);
  EXPECT_NEAR(t.at(6, 6).std_pct, 2.0, kTol);
  EXPECT_EQ(t.at(3, 4).count, 1u);
  EXPECT_EQ(t.at(3, 3).count, 0u);
  EXPECT_EQ(t.at(4, 5).count, 1u);
  EXPECT_EQ(t.at(1, 0).count, 1u);
  EXPECT_NEAR(t.at(1, 0).mean_pct, 7.0, kTol);
  EXPECT_TRUE(std::isnan(t.at(2, 2).mean_pct));
  std::size_t total = 0;
  for (const auto& b : t.bins) total += b.count;
  EXPECT_EQ(total, 10u);
  EXPECT_EQ(t.at(6, 6).slope_lo_deg, 30.0);
  EXPECT_EQ(t.at(6, 6).dslope_hi_deg, 1.5);
}

TEST(ResurfacingStatistics, BinsCsvHasTheExactHeaderAndRows) {
  const auto t = bin_patch_results(synthetic_results());
  const std::string csv = bins_csv(t);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "slope_lo_deg,slope_hi_deg,dslope_lo_deg,dslope_hi_deg,count,mean_pct,std_pct,se_pct");
  std::getline(in, line);
  EXPECT_EQ(line, "0,5,-2,-1.5,3,2,0.816496580928,0.57735026919");  // se: sqrt(2 / 2 / 3)
  std::getline(in, line);
  EXPECT_EQ(line, "0,5,-1.5,-1,0,nan,nan,nan");
  std::size_t rows = 2;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 49u);
  EXPECT_NE(csv.find("30,35,1,1.5,2,8,2,2\n"), std::string::npos);  // se: sqrt(8 / 1 / 2)

  const std::string path = ::testing::TempDir() + "resurf_bins_test.csv";
  write_bins_csv(path, t);
  std::ifstream f(path);
  std::stringstream back;
  back << f.rdbuf();
  EXPECT_EQ(back.str(), csv);
}

TEST(ResurfacingStatistics, SlopeClassBoundaries) {
  EXPECT_EQ(slope_class(14.99), kSlopeLow);
  EXPECT_EQ(slope_class(15.0), kSlopeMid);
  EXPECT_EQ(slope_class(30.0), kSlopeMid);
  EXPECT_EQ(slope_class(30.0001), kSlopeHigh);
  EXPECT_EQ(slope_class(NAN), -1);
  EXPECT_STREQ(slope_class_name(kSlopeHigh), "high");
}

TEST(ResurfacingStatistics, ExtrapolationAndClassFigures) {
  const auto t = bin_patch_results(synthetic_results());
  //            facet:  f0    f1   f2    f3    f4   f5   f6    f7   f9    f10
  const std::vector<double> slope{2.0, 33.0, 40.0, 2.0, 12.0, 20.0, 17.0, 22.0, 3.0, 31.0};
  const std::vector<double> change{-1.8, 1.2, 1.4, -1.2, 0.0, 0.0, -0.2, 0.7, -5.0, -1.9};
  const std::vector<double> area{1, 2, 1, 1, 1, 5, 2, 1, 1, 1};
  const std::vector<std::uint8_t> loft{0, 0, 0, 0, 0, 1, 0, 0, 0, 0};
  const auto s = extrapolate(t, slope, change, area, loft);
  // f0 (0,0) 2 | f1 (6,6) 8 | f2 slope 40 clamped to (6,6) 8 | f3 (0,1) empty -> nearest in
  // row 0 is (0,0): 2 | f4 row 2 all empty -> 0 | f5 lofting: NaN | f6 (3,3) empty, (3,2) = 1
  // and (3,4) = 5 equally near -> 3 | f7 (4,5) 4 | f9 change -5 clamped to (0,0) 2 |
  // f10 (6,0) 1.
  const std::vector<double> want{2, 8, 8, 2, 0, NAN, 3, 4, 2, 1};
  for (std::size_t f = 0; f < want.size(); ++f) {
    if (std::isnan(want[f])) {
      EXPECT_TRUE(std::isnan(s.facet_pct[f])) << "facet " << f;
    } else {
      EXPECT_NEAR(s.facet_pct[f], want[f], kTol) << "facet " << f;
    }
  }
  EXPECT_EQ(s.facet_class, (std::vector<int>{0, 2, 2, 0, 0, 1, 1, 1, 0, 2}));
  // Global: non-lofting area 11 m^2, sum a p = 2 + 16 + 8 + 2 + 0 + 6 + 4 + 2 + 1 = 41.
  EXPECT_NEAR(s.global_expected_resurfacing_pct, 41.0 / 11.0, kTol);
  EXPECT_NEAR(s.area_m2, 11.0, kTol);
  EXPECT_EQ(s.lofting, 1u);
  EXPECT_NEAR(s.lofting_area_m2, 5.0, kTol);
  EXPECT_EQ(s.clamped, 2u);
  EXPECT_EQ(s.from_neighbour, 2u);
  EXPECT_EQ(s.zero_filled, 1u);
  EXPECT_NEAR(s.area_frac_zero_filled, 1.0 / 11.0, kTol);  // f4: 1 of the 11 m^2
  // Low: f0 f3 f4 f9 = 2, 2, 0, 2 (areas 1): mean 1.5, std sqrt((3 * 0.25 + 2.25) / 4).
  const auto& low = s.classes[kSlopeLow];
  EXPECT_EQ(low.facets, 4u);
  EXPECT_NEAR(low.mean_pct, 1.5, kTol);
  EXPECT_NEAR(low.std_pct, std::sqrt(0.75), kTol);
  EXPECT_EQ(low.frac_ge_threshold, 0.0);
  // f4 (area 1 of the class's 4) is the one zero-filled facet: a quarter, unmeasured.
  EXPECT_NEAR(low.area_frac_zero_filled, 0.25, kTol);
  EXPECT_EQ(s.classes[kSlopeMid].area_frac_zero_filled, 0.0);
  EXPECT_EQ(s.classes[kSlopeHigh].area_frac_zero_filled, 0.0);
  // Mid: f6 = 3 (area 2), f7 = 4 (area 1): mean 10/3, std sqrt((2/9 + 4/9) / 3) = sqrt(2/9);
  // both at >= 3 % (3 itself counts).
  const auto& mid = s.classes[kSlopeMid];
  EXPECT_EQ(mid.facets, 2u);
  EXPECT_NEAR(mid.mean_pct, 10.0 / 3.0, kTol);
  EXPECT_NEAR(mid.std_pct, std::sqrt(2.0 / 9.0), kTol);
  EXPECT_EQ(mid.frac_ge_threshold, 1.0);
  // High: f1 = 8 (area 2), f2 = 8, f10 = 1: mean 25/4, std sqrt(36.75 / 4); 2 of 3 facets,
  // 3 of 4 m^2 at >= 3 %.
  const auto& high = s.classes[kSlopeHigh];
  EXPECT_EQ(high.facets, 3u);
  EXPECT_NEAR(high.mean_pct, 6.25, kTol);
  EXPECT_NEAR(high.std_pct, std::sqrt(36.75 / 4.0), kTol);
  EXPECT_NEAR(high.frac_ge_threshold, 2.0 / 3.0, kTol);
  EXPECT_NEAR(high.area_frac_ge_threshold, 0.75, kTol);

  const Json json = s.to_json();
  EXPECT_NEAR(json.at("global_expected_resurfacing_pct").get<double>(), 41.0 / 11.0, kTol) << json_text(json);
  EXPECT_NEAR(json.at("classes").at("high").at("frac_facets_ge_threshold").get<double>(), 2.0 / 3.0, kTol);
  EXPECT_EQ(json.at("lofting_facets").get<int>(), 1);

  const std::string rows = orientations_csv_rows("r07", s);
  EXPECT_EQ(orientations_csv_header(), "orientation,class,mean_pct,std_pct,frac_ge3\n");
  EXPECT_EQ(rows.substr(0, rows.find('\n')), "r07,low,1.5,0.866025403784,0");
  EXPECT_NE(rows.find("r07,high,6.25,3.03108891325,0.666666666667\n"), std::string::npos) << rows;
}

TEST(ResurfacingStatistics, EmptyClassesAndBadInput) {
  const auto t = bin_patch_results({{1.0, 0.0, 2.0}});
  const auto s = extrapolate(t, {3.0}, {0.0}, {1.0}, {});
  EXPECT_NEAR(s.global_expected_resurfacing_pct, 2.0, kTol);
  EXPECT_TRUE(std::isnan(s.classes[kSlopeHigh].mean_pct));
  EXPECT_TRUE(s.to_json().at("classes").at("high").at("mean_pct").is_null());
  try {
    extrapolate(t, {3.0, 4.0}, {0.0}, {1.0, 1.0}, {});
    FAIL() << "no throw";
  } catch (const RunError& e) {
    EXPECT_STREQ(e.what(), "extrapolate: max_slope_change_deg has 1 entries, expected one per facet (2)");
  }
  EXPECT_THROW(extrapolate(t, {3.0}, {0.0}, {-1.0}, {}), RunError);
  EXPECT_THROW(bin_patch_results({{NAN, 0.0, 1.0}}), RunError);
  EXPECT_THROW(bin_patch_results({}, BinEdges{{0, 5, 5}, {0, 1}}), RunError);
  EXPECT_THROW(orientations_csv_rows("a,b", s), RunError);
}
