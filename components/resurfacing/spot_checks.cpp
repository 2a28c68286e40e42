#include "components/resurfacing/spot_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "framework/units.hpp"

namespace tidesurf {

namespace {

std::string fmt(const char* f, double v) { return format_number(f, v); }

}  // namespace

std::size_t response_bin(const BinTable& t, const ResponsePatch& p) {
  const auto& e = t.edges;
  const int i = bin_index(e.slope_deg, std::clamp(p.initial_slope_deg, e.slope_deg.front(), e.slope_deg.back()));
  const int j = bin_index(e.dslope_deg, std::clamp(p.slope_variation_deg, e.dslope_deg.front(), e.dslope_deg.back()));
  return static_cast<std::size_t>(i) * t.n_dslope() + static_cast<std::size_t>(j);
}

std::vector<std::size_t> spot_check_patches(const ResponseTable& table, std::size_t count,
                                            const std::function<bool(const ResponsePatch&)>& runnable) {
  const BinTable& t = table.bins;
  auto usable = [&](std::size_t k) { return !runnable || runnable(table.patches[k]); };
  // Per bin, the usable patch nearest the bin's mean (ties: the first in the table).
  std::vector<std::size_t> nearest(t.bins.size(), table.patches.size());
  for (std::size_t k = 0; k < table.patches.size(); ++k) {
    if (!usable(k)) continue;
    const std::size_t b = response_bin(t, table.patches[k]);
    const double d = std::fabs(table.patches[k].resurfaced_pct - t.bins[b].mean_pct);
    if (nearest[b] == table.patches.size() || d < std::fabs(table.patches[nearest[b]].resurfaced_pct - t.bins[b].mean_pct))
      nearest[b] = k;
  }
  std::vector<std::size_t> bins;
  for (std::size_t b = 0; b < t.bins.size(); ++b)
    if (t.bins[b].count >= 1 && std::isfinite(t.bins[b].mean_pct) && nearest[b] < table.patches.size()) bins.push_back(b);
  std::stable_sort(bins.begin(), bins.end(), [&](std::size_t a, std::size_t b) {
    if (t.bins[a].mean_pct != t.bins[b].mean_pct) return t.bins[a].mean_pct > t.bins[b].mean_pct;
    return t.bins[a].count > t.bins[b].count;
  });
  bins.resize(std::min(bins.size(), count));
  std::vector<std::size_t> chosen;
  for (std::size_t b : bins) chosen.push_back(nearest[b]);
  return chosen;
}

std::string spot_check_line(const SpotCheck& s) {
  const ResponsePatch& p = s.patch;
  std::string line = "spot check " + p.orientation + "/" + std::to_string(p.facet) + " (slope " +
                     fmt("%.1f", p.initial_slope_deg) + " deg, variation " + fmt("%+.2f", p.slope_variation_deg) +
                     " deg; bin " + fmt("%g", s.bin.slope_lo_deg) + "-" + fmt("%g", s.bin.slope_hi_deg) + " deg, " +
                     fmt("%+g", s.bin.dslope_lo_deg) + ".." + fmt("%+g", s.bin.dslope_hi_deg) + " deg): ";
  const std::string bin = s.bin.count >= 2 ? "bin mean " + fmt("%.3g", s.bin.mean_pct) + " +- " +
                                                  fmt("%.2g", s.bin.se_pct) + " % (standard error, " +
                                                  std::to_string(s.bin.count) + " patches)"
                                            : "bin mean " + fmt("%.3g", s.bin.mean_pct) +
                                                  " % (its only patch: no standard error)";
  if (!s.ran) return line + "not rerun: " + s.why_not + "; table " + fmt("%.4g", p.resurfaced_pct) + " %, " + bin;
  const bool same = s.live_resurfaced_pct == p.resurfaced_pct && s.live_moved == p.moved;
  const std::string verdict = !s.same_inputs ? ", from other inputs than the table's patch (its drive or parameters changed)"
                              : same && p.moved == 0
                                  ? ", the same (no grain moved in either: this checks the inputs and the determinism, "
                                    "not grain motion)"
                              : same ? ", the same"
                                             : ", DIFFERENT from the table's result for the same inputs";
  return line + "live " + fmt("%.4g", s.live_resurfaced_pct) + " % (" + std::to_string(s.live_moved) +
         " grains moved, " + fmt("%.0f", s.live_wall_s) + " s), table " + fmt("%.4g", p.resurfaced_pct) + " % (" +
         std::to_string(p.moved) + ")" + verdict + "; " + bin;
}

std::string spot_checks_csv(const std::vector<SpotCheck>& checks) {
  std::string s =
      "orientation,facet,initial_slope_deg,slope_variation_deg,bin_slope_lo_deg,bin_slope_hi_deg,bin_dslope_lo_deg,"
      "bin_dslope_hi_deg,bin_count,bin_mean_pct,bin_se_pct,table_moved,table_resurfaced_pct,live_moved,"
      "live_resurfaced_pct,live_wall_s,status\n";
  for (const auto& c : checks) {
    char row[512];
    std::snprintf(row, sizeof row, "%s,%zu,%.6g,%.6g,%g,%g,%g,%g,%zu,%.6g,%.6g,%ld,%.17g,", c.patch.orientation.c_str(),
                  c.patch.facet, c.patch.initial_slope_deg, c.patch.slope_variation_deg, c.bin.slope_lo_deg,
                  c.bin.slope_hi_deg, c.bin.dslope_lo_deg, c.bin.dslope_hi_deg, c.bin.count, c.bin.mean_pct,
                  c.bin.se_pct, c.patch.moved, c.patch.resurfaced_pct);
    s += row;
    if (c.ran) {
      const bool same = c.live_resurfaced_pct == c.patch.resurfaced_pct && c.live_moved == c.patch.moved;
      std::snprintf(row, sizeof row, "%ld,%.17g,%.1f,%s\n", c.live_moved, c.live_resurfaced_pct, c.live_wall_s,
                    !c.same_inputs ? "other inputs" : same ? "same" : "different");
      s += row;
    } else {
      std::string why = c.why_not;  // one CSV field
      std::replace(why.begin(), why.end(), ',', ';');
      s += ",,,not rerun: " + why + "\n";
    }
  }
  return s;
}

}  // namespace tidesurf
