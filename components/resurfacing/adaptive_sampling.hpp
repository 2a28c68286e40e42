// Where to put the DEM patches of a response table, and how sure the result is.
//
// The quantity of interest is the global expected resurfaced fraction, G = sum_b W_b m_b over
// the bins b of (initial slope, slope variation): W_b the bin's share of the body's area
// (pooled over the orientations), m_b the mean patch result in the bin. With n_b patches in a
// bin of spread S_b the variance of the estimate is sum_b W_b^2 S_b^2 / n_b; for a budget of
// patches it is smallest for n_b proportional to W_b S_b (Neyman allocation). The spreads are
// not known in advance, so the budget is spent in two rounds: a pilot (pilot_fraction of the
// budget, and at least two patches per bin as far as the budget and the bin's facets allow)
// with every spread taken equal, then the rest allocated greedily (one patch at a time to the
// bin whose variance term it lowers most) with the spreads the pilot measured. A bin's spread
// is the pooled within-bin spread of its slope row (the scatter follows the slope; a row has
// a dozen pilot patches where a bin has two, and per-bin spreads from two patches let their
// noise steer the allocation and narrow the interval: 84 of 100 synthetic intervals covered
// the truth against 90+ with row spreads), floored at a tenth of the pooled spread of all
// bins (a flat-looking row is not starved). Bins with no facet get nothing; every bin gets
// one patch before any gets a second and two before any gets a third (a spread needs two).
// Within a bin, facets are taken in an area-weighted random order (Efraimidis-Spirakis keys
// from std::mt19937_64 seeded by `seed`), so the bin's patch mean estimates its area-weighted
// mean and the draw is the same on every platform.
//
// Intervals: a stratified bootstrap over patches (each bin's patches resampled with
// replacement, the replicate's bin mean rescaled by sqrt(n_b / (n_b - 1)) about the bin mean
// (Rao and Wu 1988), so that its variance is s_b^2 / n_b; the empty-bin fill rule applied to
// every replicate), percentile 95 %. A bin of one patch has no spread of its own: it is
// paired with its nearest occupied bin (its slope row first) and its replicates add
// +-(x - x')/sqrt(2), the collapsed-strata variance (Hansen, Hurwitz & Madow 1953; wider than
// the truth, since the two bins' difference counts as spread). A table of one occupied bin
// has an interval that is NaN ("not measured"), never one of zero width. Replicate bin means
// are floored at 0 (a resurfaced fraction is never negative).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "components/resurfacing/resurfacing_statistics.hpp"

namespace tidesurf {

/// A facet of the pooled orientations that can be simulated.
struct PoolFacet {
  double initial_slope_deg = 0;
  double slope_variation_deg = 0;
  double area_m2 = 0;
};

struct SamplingOptions {
  std::size_t budget = 655;
  double pilot_fraction = 0.3;
  std::uint64_t seed = 1;
  BinEdges edges = BinEdges::study();
};

class PatchSampler {
 public:
  /// Facets beyond the grid are clamped into its edge bins (as in extrapolate()).
  PatchSampler(const std::vector<PoolFacet>& pool, const SamplingOptions& options);
  std::size_t bins() const { return weight_.size(); }
  int bin_of(std::size_t pool_index) const { return bin_[pool_index]; }
  const std::vector<double>& weight() const { return weight_; }  ///< W_b (sums to 1)
  std::size_t capacity(std::size_t bin) const { return members_[bin].size(); }
  /// How many patches the pilot round takes (the budget, at most, when it is that small).
  std::size_t pilot_count() const;
  /// The patches of round 0 (pilot) and round 1 (the rest of the budget, allocated with the
  /// spreads of `results`: resurfaced % of every patch of round 0, in the order returned).
  /// Round 1 with results of round 0 is fixed by them and the seed: a resumed run repeats it.
  std::vector<std::size_t> round(int r, const std::vector<double>& results_so_far) const;
  /// Counts per bin for `total` patches with the given spreads (greedy Neyman), on top of `have`.
  std::vector<std::size_t> allocate(std::size_t total, const std::vector<double>& spread,
                                    const std::vector<std::size_t>& have) const;
  /// Even allocation (the seed's way): the same count in every non-empty bin, round-robin.
  std::vector<std::size_t> even(std::size_t total) const;
  /// The first `count[b]` members of each bin (pool indices, in draw order).
  std::vector<std::size_t> take(const std::vector<std::size_t>& count) const;

 private:
  SamplingOptions options_;
  std::vector<int> bin_;
  std::vector<double> weight_;
  std::vector<std::vector<std::size_t>> members_;  ///< per bin, pool indices in draw order
};

/// An estimate with its 95 % interval.
struct Interval {
  double value = 0, lo = 0, hi = 0;
};
/// "1.02 % (95 %: 0.81-1.30 %)".
std::string format_interval(const Interval& i);

/// Patch results grouped by bin (row-major, BinTable::bins' order).
using BinSamples = std::vector<std::vector<double>>;
BinSamples samples_by_bin(const BinTable& layout, const std::vector<PatchResult>& results);

/// Area weights of facets per bin, for the whole (class < 0) or one slope class: from a
/// ResurfacingSummary's facet_bin and facet_class.
std::vector<double> bin_weights(const ResurfacingSummary& s, const std::vector<double>& area_m2, int slope_class);

/// G = sum_b W_b v_b with v the filled bin values of `samples` (bins laid out as `layout`),
/// and its stratified-bootstrap 95 % interval (`replicates` resamples from `seed`).
/// Several weight vectors share the replicates: one Interval per weight vector.
std::vector<Interval> bootstrap_weighted_means(const BinTable& layout, const BinSamples& samples,
                                               const std::vector<std::vector<double>>& weights,
                                               std::size_t replicates = 2000, std::uint64_t seed = 1);

}  // namespace tidesurf
