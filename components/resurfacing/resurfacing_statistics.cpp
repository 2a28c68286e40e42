#include "components/resurfacing/resurfacing_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "framework/errors.hpp"

namespace tidesurf {

namespace {

std::vector<double> range_edges(double lo, double step, int n) {
  std::vector<double> e;
  for (int k = 0; k <= n; ++k) e.push_back(lo + step * k);  // exact: steps are binary fractions
  return e;
}

void check_edges(const std::vector<double>& e, const char* what) {
  if (e.size() < 2)
    throw RunError(std::string("resurfacing statistics: ") + what + " bin edges: " +
                   std::to_string(e.size()) + " given, need at least 2");
  for (std::size_t k = 0; k < e.size(); ++k) {
    if (!std::isfinite(e[k]))
      throw RunError(std::string("resurfacing statistics: ") + what + " bin edge " +
                     std::to_string(k) + " is not finite");
    if (k > 0 && !(e[k] > e[k - 1]))
      throw RunError(std::string("resurfacing statistics: ") + what + " bin edges must be strictly "
                     "ascending; edge " + std::to_string(k) + " (" + std::to_string(e[k]) +
                     ") is not above edge " + std::to_string(k - 1) + " (" + std::to_string(e[k - 1]) + ")");
  }
}

/// Bin of v, clamped into [0, n-1] (values beyond the grid go to the edge bins).
int clamped_bin(const std::vector<double>& e, double v, bool* clamped) {
  const int k = bin_index(e, v);
  if (k >= 0) return k;
  *clamped = true;
  return v < e.front() ? 0 : static_cast<int>(e.size()) - 2;
}

std::string fmt(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

Json number_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

BinEdges BinEdges::seed() { return {range_edges(0.0, 5.0, 7), range_edges(-2.0, 0.5, 7)}; }
BinEdges BinEdges::study() { return {range_edges(0.0, 5.0, 7), range_edges(-2.0, 0.5, 8)}; }

int bin_index(const std::vector<double>& e, double v) {
  if (e.size() < 2 || !(v >= e.front()) || !(v <= e.back())) return -1;  // NaN fails both
  if (v == e.back()) return static_cast<int>(e.size()) - 2;
  // upper_bound: first edge > v, so v on an inner edge lands in the bin above it.
  const auto it = std::upper_bound(e.begin(), e.end(), v);
  return static_cast<int>(it - e.begin()) - 1;
}

BinTable bin_patch_results(const std::vector<PatchResult>& results, const BinEdges& edges) {
  check_edges(edges.slope_deg, "slope");
  check_edges(edges.dslope_deg, "slope change");
  BinTable t;
  t.edges = edges;
  const std::size_t ns = t.n_slope(), nd = t.n_dslope();
  t.bins.resize(ns * nd);
  std::vector<double> sum(ns * nd, 0.0);
  std::vector<std::vector<double>> values(ns * nd);
  for (std::size_t k = 0; k < results.size(); ++k) {
    const PatchResult& r = results[k];
    if (!std::isfinite(r.initial_slope_deg) || !std::isfinite(r.slope_change_deg) ||
        !std::isfinite(r.resurfaced_pct))
      throw RunError("bin_patch_results: patch result " + std::to_string(k) + " is not finite (slope " +
                     fmt(r.initial_slope_deg) + " deg, change " + fmt(r.slope_change_deg) +
                     " deg, resurfaced " + fmt(r.resurfaced_pct) + " %)");
    const int i = bin_index(edges.slope_deg, r.initial_slope_deg);
    const int j = bin_index(edges.dslope_deg, r.slope_change_deg);
    if (i < 0 || j < 0) {
      ++t.outside;
      continue;
    }
    values[i * nd + j].push_back(r.resurfaced_pct);
  }
  for (std::size_t i = 0; i < ns; ++i)
    for (std::size_t j = 0; j < nd; ++j) {
      BinStats& b = t.bins[i * nd + j];
      b.slope_lo_deg = edges.slope_deg[i];
      b.slope_hi_deg = edges.slope_deg[i + 1];
      b.dslope_lo_deg = edges.dslope_deg[j];
      b.dslope_hi_deg = edges.dslope_deg[j + 1];
      const auto& v = values[i * nd + j];
      b.count = v.size();
      if (v.empty()) {
        b.mean_pct = b.std_pct = b.se_pct = std::nan("");
        continue;
      }
      double m = 0.0;
      for (double x : v) m += x;
      m /= static_cast<double>(v.size());
      double ss = 0.0;  // two-pass: no cancellation for nearly equal values
      for (double x : v) ss += (x - m) * (x - m);
      b.mean_pct = m;
      b.std_pct = std::sqrt(ss / static_cast<double>(v.size()));
      b.se_pct = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()))
                              : std::nan("");
    }
  return t;
}

std::string bins_csv(const BinTable& t) {
  std::string s = "slope_lo_deg,slope_hi_deg,dslope_lo_deg,dslope_hi_deg,count,mean_pct,std_pct,se_pct\n";
  for (const BinStats& b : t.bins)
    s += fmt(b.slope_lo_deg) + "," + fmt(b.slope_hi_deg) + "," + fmt(b.dslope_lo_deg) + "," +
         fmt(b.dslope_hi_deg) + "," + std::to_string(b.count) + "," + fmt(b.mean_pct) + "," +
         fmt(b.std_pct) + "," + fmt(b.se_pct) + "\n";
  return s;
}

void write_bins_csv(const std::string& path, const BinTable& table) {
  write_file_atomic(path, bins_csv(table));
}

const char* slope_class_name(int cls) {
  switch (cls) {
    case kSlopeLow: return "low";
    case kSlopeMid: return "mid";
    case kSlopeHigh: return "high";
    default: return "none";
  }
}

int slope_class(double s, const ExtrapolationOptions& opt) {
  if (std::isnan(s)) return -1;
  if (s < opt.low_below_deg) return kSlopeLow;
  if (s > opt.high_above_deg) return kSlopeHigh;
  return kSlopeMid;
}

std::vector<double> filled_bin_values(const BinTable& t, std::vector<double>* se, std::vector<int>* source_out) {
  // The value each bin hands to its facets: its own mean, else the nearest non-empty bin of
  // the same slope row (the average of both when two are equally near), else 0.
  const std::size_t ns = t.n_slope(), nd = t.n_dslope();
  std::vector<double> value(ns * nd, 0.0), value_se(ns * nd, std::nan(""));
  std::vector<int> source(ns * nd, 0);  // 0 own, 1 neighbour, 2 zero
  for (std::size_t i = 0; i < ns; ++i)
    for (std::size_t j = 0; j < nd; ++j) {
      const std::size_t k = i * nd + j;
      if (t.bins[k].count > 0) {
        value[k] = t.bins[k].mean_pct;
        value_se[k] = t.bins[k].se_pct;
        continue;
      }
      source[k] = 2;
      for (std::size_t dist = 1; dist < nd; ++dist) {
        double sum = 0.0, var = 0.0;
        int found = 0;
        for (const std::size_t jj : {j - dist, j + dist}) {  // j - dist wraps above nd if j < dist
          if (jj < nd && t.at(i, jj).count > 0) {
            sum += t.at(i, jj).mean_pct;
            var += t.at(i, jj).se_pct * t.at(i, jj).se_pct;
            ++found;
          }
        }
        if (found) {
          value[k] = sum / found;
          value_se[k] = std::sqrt(var) / found;  // se of the mean of independent bins
          source[k] = 1;
          break;
        }
      }
    }

  if (se) *se = value_se;
  if (source_out) *source_out = source;
  return value;
}

ResurfacingSummary extrapolate(const BinTable& t, const std::vector<double>& slope,
                               const std::vector<double>& change, const std::vector<double>& area,
                               const std::vector<std::uint8_t>& lofting,
                               const ExtrapolationOptions& opt) {
  const std::size_t n = slope.size();
  auto size_error = [&](const char* what, std::size_t m) {
    return RunError("extrapolate: " + std::string(what) + " has " + std::to_string(m) +
                    " entries, expected one per facet (" + std::to_string(n) + ")");
  };
  if (change.size() != n) throw size_error("max_slope_change_deg", change.size());
  if (area.size() != n) throw size_error("area_m2", area.size());
  if (!lofting.empty() && lofting.size() != n) throw size_error("lofting", lofting.size());
  if (t.bins.size() != t.n_slope() * t.n_dslope() || t.bins.empty())
    throw RunError("extrapolate: the bin table is empty or inconsistent with its edges");
  for (std::size_t f = 0; f < n; ++f)
    if (!std::isfinite(area[f]) || area[f] < 0.0)
      throw RunError("extrapolate: facet " + std::to_string(f) + " has area " + fmt(area[f]) +
                     " m^2 (must be finite and >= 0)");

  const std::size_t nd = t.n_dslope();
  std::vector<double> value_se;
  std::vector<int> source;
  const std::vector<double> value = filled_bin_values(t, &value_se, &source);

  ResurfacingSummary s;
  s.threshold_pct = opt.threshold_pct;
  s.facet_pct.assign(n, std::nan(""));
  s.facet_se_pct.assign(n, std::nan(""));
  s.facet_class.assign(n, -1);
  s.facet_bin.assign(n, -1);
  double weighted = 0.0, zero_area = 0.0;
  std::vector<char> zero_filled(n, 0);
  for (std::size_t f = 0; f < n; ++f) {
    s.facet_class[f] = slope_class(slope[f], opt);
    if ((!lofting.empty() && lofting[f]) || !std::isfinite(slope[f]) || !std::isfinite(change[f])) {
      ++s.lofting;
      s.lofting_area_m2 += area[f];
      continue;
    }
    bool clamped = false;
    const int i = clamped_bin(t.edges.slope_deg, slope[f], &clamped);
    const int j = clamped_bin(t.edges.dslope_deg, change[f], &clamped);
    const std::size_t k = static_cast<std::size_t>(i) * nd + static_cast<std::size_t>(j);
    s.clamped += clamped;
    s.from_neighbour += source[k] == 1;
    s.zero_filled += source[k] == 2;
    zero_filled[f] = source[k] == 2;
    if (zero_filled[f]) zero_area += area[f];
    s.facet_pct[f] = value[k];
    s.facet_se_pct[f] = value_se[k];
    s.facet_bin[f] = static_cast<int>(k);
    s.area_m2 += area[f];
    weighted += area[f] * value[k];
  }
  s.global_expected_resurfacing_pct = s.area_m2 > 0.0 ? weighted / s.area_m2 : std::nan("");
  s.area_frac_zero_filled = s.area_m2 > 0.0 ? zero_area / s.area_m2 : 0.0;

  // Per class: area-weighted mean, then the area-weighted spread about it (two passes).
  for (int c = 0; c < 3; ++c) {
    ClassSummary& cs = s.classes[c];
    double sum = 0.0, n_ge = 0.0, a_ge = 0.0, a_zero = 0.0;
    for (std::size_t f = 0; f < n; ++f) {
      if (s.facet_class[f] != c || std::isnan(s.facet_pct[f])) continue;
      ++cs.facets;
      cs.area_m2 += area[f];
      if (zero_filled[f]) a_zero += area[f];
      sum += area[f] * s.facet_pct[f];
      if (s.facet_pct[f] >= opt.threshold_pct) {
        n_ge += 1.0;
        a_ge += area[f];
      }
    }
    if (cs.facets == 0 || !(cs.area_m2 > 0.0)) {
      cs.mean_pct = cs.std_pct = std::nan("");
      cs.frac_ge_threshold = cs.facets ? n_ge / cs.facets : std::nan("");
      cs.area_frac_ge_threshold = std::nan("");
      continue;
    }
    cs.mean_pct = sum / cs.area_m2;
    cs.area_frac_zero_filled = a_zero / cs.area_m2;
    double ss = 0.0;
    for (std::size_t f = 0; f < n; ++f) {
      if (s.facet_class[f] != c || std::isnan(s.facet_pct[f])) continue;
      const double d = s.facet_pct[f] - cs.mean_pct;
      ss += area[f] * d * d;
    }
    cs.std_pct = std::sqrt(ss / cs.area_m2);
    cs.frac_ge_threshold = n_ge / static_cast<double>(cs.facets);
    cs.area_frac_ge_threshold = a_ge / cs.area_m2;
  }
  return s;
}

Json ResurfacingSummary::to_json() const {
  Json j = Json::object();
  j["global_expected_resurfacing_pct"] = number_or_null(global_expected_resurfacing_pct);
  j["global_expected_resurfaced_fraction"] = number_or_null(global_expected_resurfacing_pct / 100.0);
  j["threshold_pct"] = threshold_pct;
  j["facets"] = facet_pct.size();
  j["area_m2"] = area_m2;
  j["lofting_facets"] = lofting;
  j["lofting_area_m2"] = lofting_area_m2;
  j["clamped_facets"] = clamped;
  j["facets_from_neighbour_bin"] = from_neighbour;
  j["facets_zero_filled"] = zero_filled;
  j["frac_area_zero_filled"] = area_frac_zero_filled;
  Json cls = Json::object();
  for (int c = 0; c < 3; ++c) {
    const ClassSummary& x = classes[c];
    Json o = Json::object();
    o["facets"] = x.facets;
    o["area_m2"] = x.area_m2;
    o["mean_pct"] = number_or_null(x.mean_pct);
    o["std_pct"] = number_or_null(x.std_pct);
    o["frac_facets_ge_threshold"] = number_or_null(x.frac_ge_threshold);
    o["frac_area_ge_threshold"] = number_or_null(x.area_frac_ge_threshold);
    o["frac_area_zero_filled"] = number_or_null(x.area_frac_zero_filled);
    cls[slope_class_name(c)] = o;
  }
  j["classes"] = cls;
  return j;
}

AcrossOrientations across_orientations(const std::vector<std::vector<double>>& pct, double threshold) {
  AcrossOrientations a;
  const std::size_t n = pct.empty() ? 0 : pct.front().size();
  for (std::size_t o = 0; o < pct.size(); ++o)
    if (pct[o].size() != n)
      throw RunError("across_orientations: orientation " + std::to_string(o) + " has " + std::to_string(pct[o].size()) +
                     " facets, the first has " + std::to_string(n));
  a.probability_ge_threshold.assign(n, std::nan(""));
  a.mean_pct.assign(n, std::nan(""));
  a.orientations_counted.assign(n, 0);
  for (std::size_t f = 0; f < n; ++f) {
    double sum = 0, ge = 0;
    int k = 0;
    for (const auto& v : pct) {
      if (std::isnan(v[f])) continue;
      ++k;
      sum += v[f];
      ge += v[f] >= threshold ? 1 : 0;
    }
    a.orientations_counted[f] = k;
    if (k) a.probability_ge_threshold[f] = ge / k, a.mean_pct[f] = sum / k;
  }
  return a;
}

std::string orientations_csv_header() { return "orientation,class,mean_pct,std_pct,frac_ge3\n"; }

std::string orientations_csv_rows(const std::string& orientation, const ResurfacingSummary& s) {
  if (orientation.find_first_of(",\n\"") != std::string::npos)
    throw RunError("orientations_csv_rows: orientation label '" + orientation +
                   "' contains a comma, quote or newline (use a plain label such as 'r07' or '+x')");
  std::string out;
  for (int c = 0; c < 3; ++c) {
    const ClassSummary& x = s.classes[c];
    out += orientation + "," + slope_class_name(c) + "," + fmt(x.mean_pct) + "," + fmt(x.std_pct) +
           "," + fmt(x.frac_ge_threshold) + "\n";
  }
  return out;
}

}  // namespace tidesurf
