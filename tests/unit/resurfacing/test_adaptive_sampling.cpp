// Adaptive allocation and bootstrap intervals on a synthetic response: a known function of
// initial slope and slope variation plus noise whose spread grows with slope (no DEM; zero
// below 18 deg, as nothing moves on gentle slopes), on a
// pool of facets distributed like a body's (most at low slopes). The true global expected
// fraction is the area-weighted mean of the function over the pool.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "components/resurfacing/adaptive_sampling.hpp"

using namespace tidesurf;

namespace {

// Like the DEM's: nothing moves on gentle slopes; near the friction angle the result grows and
// scatters from patch to patch.
double mean_response(double s, double v) { return s > 18 ? 0.25 * (s - 18) + 0.3 * (v + 2) : 0.0; }
double spread(double s) { return s > 18 ? 0.15 * (s - 18) : 0.0; }

struct Synthetic {
  std::vector<PoolFacet> pool;
  double truth = 0;
  Synthetic() {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    double a = 0, g = 0;
    for (int f = 0; f < 4000; ++f) {
      PoolFacet p{34.9 * std::pow(u(rng), 1.6), -2 + 3.9 * u(rng), 1.0 + 0.1 * u(rng)};
      pool.push_back(p);
      a += p.area_m2;
      g += p.area_m2 * mean_response(p.initial_slope_deg, p.slope_variation_deg);
    }
    truth = g / a;
  }
  double patch(std::size_t f, std::mt19937_64& noise) const {
    std::normal_distribution<double> n(0, 1);
    const PoolFacet& p = pool[f];
    return mean_response(p.initial_slope_deg, p.slope_variation_deg) + spread(p.initial_slope_deg) * n(noise);
  }
};

const Synthetic& synthetic() {
  static const Synthetic s;
  return s;
}

std::vector<PatchResult> results_of(const std::vector<std::size_t>& chosen, std::mt19937_64& noise,
                                    std::vector<double>* values = nullptr) {
  const Synthetic& s = synthetic();
  std::vector<PatchResult> out;
  for (std::size_t f : chosen) {
    const double v = s.patch(f, noise);
    out.push_back({s.pool[f].initial_slope_deg, s.pool[f].slope_variation_deg, v});
    if (values) values->push_back(v);
  }
  return out;
}

BinTable layout() { return bin_patch_results({}, BinEdges::study()); }

// One adaptive study: pilot, then the rest with the pilot's spreads. Returns the global estimate.
Interval adaptive_study(std::uint64_t seed, std::size_t budget, std::size_t replicates, std::size_t* patches) {
  SamplingOptions o;
  o.budget = budget;
  o.seed = seed;
  PatchSampler sampler(synthetic().pool, o);
  std::mt19937_64 noise(1000 + seed);
  std::vector<double> pilot_values;
  std::vector<PatchResult> all = results_of(sampler.round(0, {}), noise, &pilot_values);
  for (const PatchResult& r : results_of(sampler.round(1, pilot_values), noise)) all.push_back(r);
  *patches = all.size();
  return bootstrap_weighted_means(layout(), samples_by_bin(layout(), all), {sampler.weight()}, replicates, seed)[0];
}

}  // namespace

TEST(AdaptiveSampling, TheBudgetIsSpentExactlyAndEveryOccupiedBinGetsOneThenTwo) {
  SamplingOptions o;
  o.budget = 300;
  PatchSampler sampler(synthetic().pool, o);
  const auto pilot = sampler.round(0, {});
  EXPECT_EQ(pilot.size(), std::max<std::size_t>(90, sampler.pilot_count()));  // 30 % of 300, or two per bin
  std::mt19937_64 noise(1);
  std::vector<double> values;
  results_of(pilot, noise, &values);
  const auto rest = sampler.round(1, values);
  EXPECT_EQ(pilot.size() + rest.size(), 300u);
  std::vector<std::size_t> in_pilot(sampler.bins(), 0), in_all(sampler.bins(), 0);
  for (std::size_t f : pilot) ++in_pilot[sampler.bin_of(f)], ++in_all[sampler.bin_of(f)];
  for (std::size_t f : rest) ++in_all[sampler.bin_of(f)];
  std::size_t occupied = 0;
  for (std::size_t b = 0; b < sampler.bins(); ++b) {
    if (sampler.capacity(b) == 0) {
      EXPECT_EQ(in_all[b], 0u) << "bin " << b << " has no facet";
      continue;
    }
    ++occupied;
    EXPECT_GE(in_pilot[b], std::min<std::size_t>(2, sampler.capacity(b))) << "bin " << b;
  }
  ASSERT_GT(occupied, 30u);  // the synthetic pool fills most of the grid
  ASSERT_LE(2 * occupied, 300u);  // so the pilot can reach them all twice
  // Reproducible from the seed and the pilot's results (what a resumed run recomputes).
  EXPECT_EQ(sampler.round(1, values), rest);
  EXPECT_EQ(PatchSampler(synthetic().pool, o).round(0, {}), pilot);
}

TEST(AdaptiveSampling, AdaptiveAllocationHasASmallerErrorThanEvenAtTheSameBudget) {
  const std::size_t budget = 240;
  double se_adaptive = 0, se_even = 0;
  const int repeats = 150;
  for (int r = 0; r < repeats; ++r) {
    std::size_t n = 0;
    const double g = adaptive_study(static_cast<std::uint64_t>(r + 1), budget, 0, &n).value;
    ASSERT_EQ(n, budget);
    se_adaptive += (g - synthetic().truth) * (g - synthetic().truth);

    SamplingOptions o;
    o.budget = budget;
    o.seed = static_cast<std::uint64_t>(r + 1);
    PatchSampler sampler(synthetic().pool, o);
    std::mt19937_64 noise(1000 + r + 1);
    const auto even = results_of(sampler.take(sampler.even(budget)), noise);
    ASSERT_EQ(even.size(), budget);
    const double e = bootstrap_weighted_means(layout(), samples_by_bin(layout(), even), {sampler.weight()}, 0)[0].value;
    se_even += (e - synthetic().truth) * (e - synthetic().truth);
  }
  const double rmse_adaptive = std::sqrt(se_adaptive / repeats), rmse_even = std::sqrt(se_even / repeats);
  RecordProperty("rmse_adaptive", std::to_string(rmse_adaptive));
  RecordProperty("rmse_even", std::to_string(rmse_even));
  EXPECT_GT(synthetic().truth, 0.5);  // a response that is not all zero
  EXPECT_LT(rmse_adaptive, 0.9 * rmse_even) << "adaptive " << rmse_adaptive << " even " << rmse_even;
  std::printf("global truth %.4f %%: rmse adaptive %.4f, even %.4f (%d repeats of %zu patches)\n", synthetic().truth,
              rmse_adaptive, rmse_even, repeats, budget);
}

TEST(AdaptiveSampling, TheBootstrapIntervalCoversTheTruthInAtLeast90Of100Repeats) {
  int covered = 0;
  double width = 0, bias = 0;
  for (int r = 0; r < 100; ++r) {
    std::size_t n = 0;
    const Interval i = adaptive_study(static_cast<std::uint64_t>(500 + r), 240, 1000, &n);
    ASSERT_LE(i.lo, i.value);
    ASSERT_GE(i.hi, i.value);
    covered += i.lo <= synthetic().truth && synthetic().truth <= i.hi;
    bias += i.value - synthetic().truth;
    width += i.hi - i.lo;
  }
  std::printf("95 %% interval covered the truth in %d of 100 repeats (mean width %.3f %%, mean error %.4f %%)\n", covered,
              width / 100, bias / 100);
  EXPECT_GE(covered, 90);
  EXPECT_GT(width / 100, 0.0);  // intervals that are not points
}

// Budgets below two per occupied bin (the quick scenario's case): a bin of one patch takes
// the spread of the pair it forms with its nearest neighbour (collapsed strata), so the
// interval still covers the truth; before, such bins added no spread (39 of 100 at 1.5 per bin).
TEST(AdaptiveSampling, BinsOfOnePatchArePairedAndTheIntervalStillCovers) {
  SamplingOptions o;
  PatchSampler probe(synthetic().pool, o);
  std::size_t occupied = 0;
  for (std::size_t b = 0; b < probe.bins(); ++b) occupied += probe.capacity(b) > 0;
  for (const std::size_t budget : {occupied, occupied + occupied / 2}) {
    int covered = 0;
    double width = 0;
    for (int r = 0; r < 100; ++r) {
      std::size_t n = 0;
      const Interval i = adaptive_study(static_cast<std::uint64_t>(900 + r), budget, 1000, &n);
      ASSERT_EQ(n, budget);
      ASSERT_TRUE(std::isfinite(i.lo) && std::isfinite(i.hi));
      covered += i.lo <= synthetic().truth && synthetic().truth <= i.hi;
      width += i.hi - i.lo;
    }
    std::printf("%zu patches in %zu bins: the interval covered the truth in %d of 100 repeats (mean width %.3f %%)\n",
                budget, occupied, covered, width / 100);
    EXPECT_GE(covered, 90) << budget << " patches";
  }
}

TEST(AdaptiveSampling, ATableOfOneOccupiedBinHasNoIntervalRatherThanAPoint) {
  const BinTable l = layout();
  BinSamples one(l.bins.size());
  one[30] = {1.5};
  std::vector<double> w(l.bins.size(), 0.0);
  w[30] = 0.5, w[31] = 0.5;  // the empty neighbour is filled from bin 30
  const Interval i = bootstrap_weighted_means(l, one, {w}, 500, 1)[0];
  EXPECT_DOUBLE_EQ(i.value, 1.5);
  EXPECT_TRUE(std::isnan(i.lo) && std::isnan(i.hi));
  EXPECT_EQ(format_interval(i), "1.50 % (95 % interval not measured: a single bin holds patches)");
}

TEST(AdaptiveSampling, FormatsTheIntervalAsTheConsoleShowsIt) {
  EXPECT_EQ(format_interval({1.02, 0.81, 1.30}), "1.02 % (95 %: 0.81-1.30 %)");
  EXPECT_EQ(format_interval({0.0512, 0.04, 0.061}), "0.0512 % (95 %: 0.0400-0.0610 %)");
}
