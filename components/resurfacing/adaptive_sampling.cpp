#include "components/resurfacing/adaptive_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "framework/errors.hpp"

namespace tidesurf {

namespace {

/// Uniform in (0, 1) from the top 53 bits: mt19937_64's sequence is fixed by the standard,
/// std::uniform_real_distribution's algorithm is not.
double uniform_open(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; }

/// Uniform integer in [0, n) by rejection (same reason).
std::size_t draw_below(std::mt19937_64& rng, std::size_t n) {
  const std::uint64_t bound = static_cast<std::uint64_t>(n);
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % bound;
  std::uint64_t x;
  do {
    x = rng();
  } while (x >= limit);
  return static_cast<std::size_t>(x % bound);
}

int clamped_bin(const std::vector<double>& e, double v) {
  const int k = bin_index(e, std::clamp(v, e.front(), e.back()));
  return k;  // -1 only for NaN
}

double sample_std(const std::vector<double>& v) {
  if (v.size() < 2) return std::nan("");
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

}  // namespace

PatchSampler::PatchSampler(const std::vector<PoolFacet>& pool, const SamplingOptions& o) : options_(o) {
  const std::size_t ns = o.edges.slope_deg.size() - 1, nd = o.edges.dslope_deg.size() - 1;
  if (o.edges.slope_deg.size() < 2 || o.edges.dslope_deg.size() < 2)
    throw RunError("patch sampler: the bin grid needs at least two edges per axis");
  weight_.assign(ns * nd, 0.0);
  members_.assign(ns * nd, {});
  bin_.assign(pool.size(), -1);
  std::vector<std::vector<std::pair<double, std::size_t>>> keyed(ns * nd);
  std::mt19937_64 rng(o.seed);
  double total = 0;
  for (std::size_t f = 0; f < pool.size(); ++f) {
    const PoolFacet& p = pool[f];
    const double u = uniform_open(rng);  // drawn for every facet, so the order is fixed by the pool
    if (!std::isfinite(p.initial_slope_deg) || !std::isfinite(p.slope_variation_deg) || !(p.area_m2 > 0)) continue;
    const int i = clamped_bin(o.edges.slope_deg, p.initial_slope_deg);
    const int j = clamped_bin(o.edges.dslope_deg, p.slope_variation_deg);
    const std::size_t k = static_cast<std::size_t>(i) * nd + static_cast<std::size_t>(j);
    bin_[f] = static_cast<int>(k);
    weight_[k] += p.area_m2;
    total += p.area_m2;
    keyed[k].emplace_back(std::log(u) / p.area_m2, f);  // Efraimidis-Spirakis: largest keys first
  }
  for (double& w : weight_) w = total > 0 ? w / total : 0.0;
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    std::sort(keyed[k].begin(), keyed[k].end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    for (const auto& [key, f] : keyed[k]) members_[k].push_back(f);
  }
}

std::size_t PatchSampler::pilot_count() const {
  // At least two per bin (as far as its facets allow), so that round 1 knows every spread.
  std::size_t two_each = 0;
  for (const auto& m : members_) two_each += std::min<std::size_t>(2, m.size());
  const std::size_t p = static_cast<std::size_t>(std::ceil(options_.pilot_fraction * options_.budget));
  return std::min(options_.budget, std::max<std::size_t>({p, two_each, 1}));
}

std::vector<std::size_t> PatchSampler::allocate(std::size_t total, const std::vector<double>& spread,
                                                const std::vector<std::size_t>& have) const {
  std::vector<std::size_t> n = have;
  n.resize(bins(), 0);
  bool any_spread = false;
  for (std::size_t b = 0; b < bins(); ++b) any_spread = any_spread || (weight_[b] > 0 && spread[b] > 0);
  for (std::size_t step = 0; step < total; ++step) {
    int best = -1;
    int best_level = -1;
    double best_score = -1;
    for (std::size_t b = 0; b < bins(); ++b) {
      if (n[b] >= members_[b].size() || !(weight_[b] > 0)) continue;
      // Level 2: bins without a patch, level 1: with one (each by area); level 0: the variance
      // term a patch removes. So every bin gets one before any gets a second, two before a third.
      const int level = n[b] < 2 ? 2 - static_cast<int>(n[b]) : 0;
      const double s = any_spread ? spread[b] : 1.0;
      const double nb = static_cast<double>(n[b]);
      const double score = level ? weight_[b] : weight_[b] * weight_[b] * s * s * (1.0 / nb - 1.0 / (nb + 1.0));
      if (level > best_level || (level == best_level && score > best_score)) {
        best = static_cast<int>(b), best_level = level, best_score = score;
      }
    }
    if (best < 0) break;  // every facet taken
    ++n[best];
  }
  return n;
}

std::vector<std::size_t> PatchSampler::even(std::size_t total) const {
  std::vector<std::size_t> n(bins(), 0);
  for (std::size_t given = 0; given < total;) {
    bool any = false;
    for (std::size_t b = 0; b < bins() && given < total; ++b)
      if (n[b] < members_[b].size()) ++n[b], ++given, any = true;
    if (!any) break;
  }
  return n;
}

std::vector<std::size_t> PatchSampler::take(const std::vector<std::size_t>& count) const {
  std::vector<std::size_t> out;
  for (std::size_t b = 0; b < bins(); ++b)
    for (std::size_t k = 0; k < std::min(count[b], members_[b].size()); ++k) out.push_back(members_[b][k]);
  return out;
}

std::vector<std::size_t> PatchSampler::round(int r, const std::vector<double>& results) const {
  const std::vector<std::size_t> zero(bins(), 0);
  const std::vector<std::size_t> pilot = allocate(pilot_count(), std::vector<double>(bins(), 1.0), zero);
  if (r == 0) return take(pilot);
  const std::vector<std::size_t> first = take(pilot);
  if (results.size() != first.size())
    throw RunError("patch sampler: round 1 needs the " + std::to_string(first.size()) + " results of round 0, got " +
                   std::to_string(results.size()));
  std::vector<std::vector<double>> per_bin(bins());
  for (std::size_t k = 0; k < first.size(); ++k) per_bin[bin_[first[k]]].push_back(results[k]);
  // A bin's spread is the pooled within-bin spread of its slope row (the response's scatter
  // follows the slope): a row's pilot has a dozen patches where a bin has two, and spreads from
  // two patches steer the allocation by their noise (bins that happened to agree get few more
  // patches and keep their too-small spread, which narrows the interval: measured). Floored at
  // a tenth of the all-bin pooled spread; a row without two patches in a bin takes that pooled one.
  const std::size_t nd = options_.edges.dslope_deg.size() - 1, ns = bins() / nd;
  auto pooled_within = [&](std::size_t row_lo, std::size_t row_hi) {
    double within = 0, dof = 0;
    for (std::size_t b = row_lo * nd; b < row_hi * nd; ++b)
      if (per_bin[b].size() >= 2) {
        const double sb = sample_std(per_bin[b]);
        within += (static_cast<double>(per_bin[b].size()) - 1) * sb * sb;
        dof += static_cast<double>(per_bin[b].size()) - 1;
      }
    return dof > 0 ? std::sqrt(within / dof) : std::nan("");
  };
  double prior = pooled_within(0, ns);
  if (!std::isfinite(prior)) prior = 1.0;
  std::vector<double> spread(bins(), prior);
  for (std::size_t i = 0; i < ns; ++i) {
    const double row = pooled_within(i, i + 1);
    for (std::size_t j = 0; j < nd; ++j) spread[i * nd + j] = std::isfinite(row) ? std::max(row, 0.1 * prior) : prior;
  }
  std::size_t used = first.size();
  const std::vector<std::size_t> all = allocate(options_.budget - std::min(options_.budget, used), spread, pilot);
  std::vector<std::size_t> out;
  for (std::size_t b = 0; b < bins(); ++b)
    for (std::size_t k = pilot[b]; k < std::min(all[b], members_[b].size()); ++k) out.push_back(members_[b][k]);
  return out;
}

std::string format_interval(const Interval& i) {
  // Three significant digits of the estimate, the interval's ends to the same decimals.
  const double mag = std::fabs(i.value) > 1e-9 ? std::floor(std::log10(std::fabs(i.value))) : 0.0;
  const int decimals = static_cast<int>(std::clamp(2.0 - mag, 0.0, 9.0));
  char b[200];
  if (!std::isfinite(i.lo) || !std::isfinite(i.hi))
    std::snprintf(b, sizeof b, "%.*f %% (95 %% interval not measured: a single bin holds patches)", decimals, i.value);
  else
    std::snprintf(b, sizeof b, "%.*f %% (95 %%: %.*f-%.*f %%)", decimals, i.value, decimals, i.lo, decimals, i.hi);
  return b;
}

BinSamples samples_by_bin(const BinTable& layout, const std::vector<PatchResult>& results) {
  BinSamples s(layout.bins.size());
  const std::size_t nd = layout.n_dslope();
  for (const PatchResult& r : results) {
    const int i = clamped_bin(layout.edges.slope_deg, r.initial_slope_deg);
    const int j = clamped_bin(layout.edges.dslope_deg, r.slope_change_deg);
    if (i < 0 || j < 0 || !std::isfinite(r.resurfaced_pct)) continue;
    s[static_cast<std::size_t>(i) * nd + static_cast<std::size_t>(j)].push_back(r.resurfaced_pct);
  }
  return s;
}

std::vector<double> bin_weights(const ResurfacingSummary& s, const std::vector<double>& area, int cls) {
  std::size_t nb = 0;
  for (int b : s.facet_bin) nb = std::max<std::size_t>(nb, static_cast<std::size_t>(b + 1));
  std::vector<double> w(nb, 0.0);
  double total = 0;
  for (std::size_t f = 0; f < s.facet_bin.size(); ++f) {
    if (s.facet_bin[f] < 0 || (cls >= 0 && s.facet_class[f] != cls)) continue;
    w[s.facet_bin[f]] += area[f];
    total += area[f];
  }
  for (double& x : w) x = total > 0 ? x / total : 0.0;
  return w;
}

namespace {

/// Per bin of one patch, the deviations its bootstrap replicates add to its patch:
/// +-(x - x')/sqrt(2), x' the mean of the nearest other bin holding patches (its slope row
/// first). The collapsed-strata estimate of a one-unit stratum's variance (Hansen, Hurwitz &
/// Madow 1953), conservative: the difference of the two bins' means counts as spread. Empty
/// when the table has one occupied bin only.
std::vector<std::vector<double>> one_patch_deviations(const BinTable& layout, const BinSamples& samples,
                                                      const std::vector<double>& means) {
  const std::size_t nd = layout.n_dslope(), nb = std::min(layout.bins.size(), samples.size());
  std::vector<std::vector<double>> pools(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    if (samples[b].size() != 1) continue;
    std::size_t best = nb;
    double best_d = 0;
    for (std::size_t c = 0; c < nb; ++c) {
      if (c == b || samples[c].empty()) continue;
      const double di = std::fabs(double(c / nd) - double(b / nd)), dj = std::fabs(double(c % nd) - double(b % nd));
      const double d = 100 * di + dj;  // rows apart count more than columns apart
      if (best == nb || d < best_d) best = c, best_d = d;
    }
    if (best == nb) continue;
    const double half = (means[b] - means[best]) / std::sqrt(2.0);
    pools[b] = {half, -half};
  }
  return pools;
}

}  // namespace

std::vector<Interval> bootstrap_weighted_means(const BinTable& layout, const BinSamples& samples,
                                               const std::vector<std::vector<double>>& weights,
                                               std::size_t replicates, std::uint64_t seed) {
  auto table_of = [&](const std::vector<double>& means, const std::vector<std::size_t>& counts) {
    BinTable t = layout;
    for (std::size_t b = 0; b < t.bins.size(); ++b) {
      t.bins[b].count = counts[b];
      t.bins[b].mean_pct = counts[b] ? means[b] : std::nan("");
      t.bins[b].se_pct = 0;
    }
    return t;
  };
  auto weighted = [](const std::vector<double>& v, const std::vector<double>& w) {
    double g = 0;
    bool any = false;
    for (std::size_t b = 0; b < std::min(v.size(), w.size()); ++b)
      if (w[b] > 0) g += w[b] * v[b], any = true;
    return any ? g : std::nan("");
  };
  const std::size_t nb = layout.bins.size();
  std::vector<std::size_t> counts(nb);
  std::vector<double> means(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    counts[b] = samples[b].size();
    for (double x : samples[b]) means[b] += x;
    if (counts[b]) means[b] /= static_cast<double>(counts[b]);
  }
  const std::vector<double> point = filled_bin_values(table_of(means, counts));
  const std::vector<std::vector<double>> one_patch = one_patch_deviations(layout, samples, means);
  std::vector<std::vector<double>> reps(weights.size());
  std::mt19937_64 rng(seed);
  std::vector<double> m(nb);
  bool unmeasured = false;  // a one-patch bin with no other bin to pair with
  for (std::size_t r = 0; r < replicates; ++r) {
    for (std::size_t b = 0; b < nb; ++b) {
      m[b] = 0;
      for (std::size_t k = 0; k < counts[b]; ++k) m[b] += samples[b][draw_below(rng, counts[b])];
      if (counts[b]) m[b] /= static_cast<double>(counts[b]);
      // Rescaled (Rao-Wu) so that a replicate's variance is s^2 / n, not (n - 1) / n of it:
      // with two or three patches in a bin the plain bootstrap is far too narrow.
      if (counts[b] >= 2) {
        const double nb = static_cast<double>(counts[b]);
        m[b] = means[b] + std::sqrt(nb / (nb - 1)) * (m[b] - means[b]);
      } else if (counts[b] == 1) {
        // One patch: a deviation from the collapsed pair it forms with its nearest neighbour.
        const std::vector<double>& pool = one_patch[b];
        if (pool.empty())
          unmeasured = true;
        else
          m[b] += pool[draw_below(rng, pool.size())];
      }
      m[b] = std::max(0.0, m[b]);  // a resurfaced fraction is never negative
    }
    const std::vector<double> v = filled_bin_values(table_of(m, counts));
    for (std::size_t w = 0; w < weights.size(); ++w) reps[w].push_back(weighted(v, weights[w]));
  }
  std::vector<Interval> out;
  for (std::size_t w = 0; w < weights.size(); ++w) {
    Interval iv;
    iv.value = weighted(point, weights[w]);
    std::vector<double>& x = reps[w];
    x.erase(std::remove_if(x.begin(), x.end(), [](double d) { return !std::isfinite(d); }), x.end());
    if (x.empty() || unmeasured) {
      iv.lo = iv.hi = std::nan("");
    } else {
      std::sort(x.begin(), x.end());
      auto at = [&](double q) { return x[std::min(x.size() - 1, static_cast<std::size_t>(q * (x.size() - 1) + 0.5))]; };
      iv.lo = at(0.025), iv.hi = at(0.975);
    }
    out.push_back(iv);
  }
  return out;
}

}  // namespace tidesurf
