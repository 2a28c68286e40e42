// Statistics of the patch results and their extrapolation to every facet (docs/design.md
// "Resurfacing observer", issue 6 items 4-6).
//
// 1. Bins: patch results (initial slope, maximum slope change, resurfaced %) are binned on a
//    2-D grid (seed: slope 0-35 deg by 5, change -2 to 1.5 deg by 0.5). A value on an inner
//    edge goes to the upper bin; a value on the last edge goes to the last bin; values outside
//    are not binned (counted in `outside`). Per bin: count, mean and population std (ddof 0).
// 2. Extrapolation: each facet takes the mean of its bin. Facets outside the grid are clamped
//    to the edge bins; an empty bin borrows the nearest non-empty bin in the same slope row
//    (equidistant on both sides: their average), else 0. Lofting facets (or facets without a
//    slope) get NaN and are left out of every mean; their count and area are reported.
// 3. Summary: area-weighted global mean; per slope class (low < 15, mid 15-30, high > 30 deg,
//    by initial slope) the area-weighted mean and std, and the fraction of facets (by count)
//    and of area at >= 3 %.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "framework/json.hpp"

namespace tidesurf {

struct BinEdges {
  std::vector<double> slope_deg;   ///< ascending, >= 2 edges
  std::vector<double> dslope_deg;  ///< ascending, >= 2 edges
  /// The seed's bins: slope 0, 5, ..., 35 deg; slope change -2, -1.5, ..., 1.5 deg.
  static BinEdges seed();
  /// The study's bins: the seed's slopes, slope variation -2 to +2 deg by 0.5 (the seed's grid
  /// ends at +1.5 deg; the random orientations reach +1.87 deg).
  static BinEdges study();
};

/// Bin of v on ascending edges: k with e[k] <= v < e[k+1]; v == e.back() gives the last bin;
/// -1 below the first edge, above the last, or NaN.
int bin_index(const std::vector<double>& edges, double v);

struct PatchResult {
  double initial_slope_deg = 0.0;
  double slope_change_deg = 0.0;  ///< the facet's maximum (signed) slope change
  double resurfaced_pct = 0.0;
};

struct BinStats {
  double slope_lo_deg = 0, slope_hi_deg = 0, dslope_lo_deg = 0, dslope_hi_deg = 0;
  std::size_t count = 0;
  double mean_pct = 0.0;  ///< NaN when empty
  double std_pct = 0.0;   ///< population std (ddof 0); NaN when empty
  double se_pct = 0.0;    ///< standard error of the mean, sample std (ddof 1) / sqrt(count); NaN below 2
};

struct BinTable {
  BinEdges edges;
  std::vector<BinStats> bins;  ///< row-major: bins[i * n_dslope() + j], i slope, j change
  std::size_t outside = 0;     ///< results outside the grid (not binned)
  std::size_t clamped = 0;     ///< results beyond the grid clamped into its edge bins (bin_response)
  std::size_t n_slope() const { return edges.slope_deg.size() - 1; }
  std::size_t n_dslope() const { return edges.dslope_deg.size() - 1; }
  const BinStats& at(std::size_t i, std::size_t j) const { return bins[i * n_dslope() + j]; }
};

/// Throws RunError for edges that are not ascending or too few, and for non-finite results.
BinTable bin_patch_results(const std::vector<PatchResult>& results,
                           const BinEdges& edges = BinEdges::seed());

/// The CSV text: header `slope_lo_deg,slope_hi_deg,dslope_lo_deg,dslope_hi_deg,count,mean_pct,std_pct,se_pct`,
/// one row per bin in row-major order; empty bins write `nan` for mean, std and standard error.
std::string bins_csv(const BinTable& table);
/// Writes bins_csv atomically (temporary file, then rename).
void write_bins_csv(const std::string& path, const BinTable& table);

enum SlopeClass : int { kSlopeLow = 0, kSlopeMid = 1, kSlopeHigh = 2 };
/// "low", "mid", "high".
const char* slope_class_name(int cls);

struct ExtrapolationOptions {
  double low_below_deg = 15.0;   ///< low: initial slope < 15
  double high_above_deg = 30.0;  ///< high: initial slope > 30; mid: 15 <= slope <= 30
  double threshold_pct = 3.0;    ///< the "resurfaced at >= 3 %" figure
};

/// Class of an initial slope (deg): 0 low, 1 mid, 2 high; -1 for NaN.
int slope_class(double initial_slope_deg, const ExtrapolationOptions& opt = {});

struct ClassSummary {
  std::size_t facets = 0;      ///< non-lofting facets of the class
  double area_m2 = 0.0;
  double mean_pct = 0.0;       ///< area-weighted; NaN when the class is empty
  double std_pct = 0.0;        ///< area-weighted population std; NaN when empty
  double frac_ge_threshold = 0.0;       ///< fraction of facets (by count) at >= threshold
  double area_frac_ge_threshold = 0.0;  ///< the same by area
  /// Share of the class's area whose slope row holds no patch (set to 0 by the empty-bin rule:
  /// no measurement; large in an interim or small table).
  double area_frac_zero_filled = 0.0;
};

struct ResurfacingSummary {
  std::vector<double> facet_pct;  ///< expected resurfacing per facet, %; NaN for lofting
  /// Standard error of facet_pct: its bin's (a neighbour-filled bin: that of the mean of its
  /// sources); NaN for lofting facets, zero-filled bins and bins of a single patch.
  std::vector<double> facet_se_pct;
  std::vector<int> facet_class;   ///< slope class per facet, -1 without a slope
  std::vector<int> facet_bin;     ///< bin (row-major index) each facet took its value from, -1 lofting
  double global_expected_resurfacing_pct = 0.0;  ///< area-weighted mean over non-lofting facets, %
  double area_m2 = 0.0;           ///< area of the non-lofting facets
  std::array<ClassSummary, 3> classes;
  double threshold_pct = 3.0;
  std::size_t lofting = 0;        ///< facets left out (lofting or no slope)
  double lofting_area_m2 = 0.0;
  std::size_t clamped = 0;        ///< facets outside the bin grid, clamped to edge bins
  std::size_t from_neighbour = 0; ///< facets whose bin was empty and borrowed a neighbour
  std::size_t zero_filled = 0;    ///< facets whose whole slope row was empty (set to 0)
  double area_frac_zero_filled = 0.0;  ///< their share of area_m2 (the global mean counts them as 0)
  /// {"global_expected_resurfacing_pct", "global_expected_resurfaced_fraction", "classes":
  ///  {"low": {...}, ...}, "facets", "lofting_facets", ...}; NaN becomes null.
  Json to_json() const;
};

/// The value each bin hands to its facets (row-major like BinTable::bins): its own mean, else
/// the nearest non-empty bin of the same slope row (the average of both when two are equally
/// near), else 0. `se` gets each value's standard error, `source` 0 (own), 1 (neighbour), 2 (zero).
std::vector<double> filled_bin_values(const BinTable& table, std::vector<double>* se = nullptr,
                                      std::vector<int>* source = nullptr);

/// Every facet takes its bin's mean. Arrays have one entry per facet; `lofting` may be empty.
/// Throws RunError on inconsistent sizes or negative/non-finite areas.
ResurfacingSummary extrapolate(const BinTable& table, const std::vector<double>& initial_slope_deg,
                               const std::vector<double>& max_slope_change_deg,
                               const std::vector<double>& area_m2,
                               const std::vector<std::uint8_t>& lofting,
                               const ExtrapolationOptions& opt = {});

/// Per facet over the orientations of a study (facets are the same mesh's in every one).
struct AcrossOrientations {
  std::vector<double> probability_ge_threshold;  ///< fraction of orientations at >= threshold; NaN: none counted
  std::vector<double> mean_pct;                  ///< mean expected resurfacing; NaN: none counted
  std::vector<int> orientations_counted;         ///< orientations where the facet has a value (not lofting)
};
/// `facet_pct[o][f]`: orientation o's expected resurfacing of facet f (NaN: lofting, left out).
/// Throws RunError when the orientations have different facet counts.
AcrossOrientations across_orientations(const std::vector<std::vector<double>>& facet_pct, double threshold_pct);

/// The orientations table (one study, many encounter orientations) read by
/// scripts/plots/plot_orientations.py: header `orientation,class,mean_pct,std_pct,frac_ge3`
/// and three rows per orientation (classes low, mid, high, in that order):
/// orientation = label (no commas), mean_pct/std_pct = the class's area-weighted mean and std
/// (%), frac_ge3 = fraction (0..1) of the class's facets at >= threshold_pct.
std::string orientations_csv_header();
std::string orientations_csv_rows(const std::string& orientation, const ResurfacingSummary& s);

}  // namespace tidesurf
