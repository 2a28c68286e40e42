// output.figures: the standard PNG figures of a dynamics run, drawn by a thin python3 +
// matplotlib script (scripts/plots/slope_figures.py) from two CSV files this component writes:
//   DIR/slope_change_map.csv  one row per facet: centroid, longitude/latitude, vertices,
//                             initial slope, signed maximum slope change and its time, lofting;
//   DIR/slope_history.csv     slope of the facets with the largest positive and negative
//                             maximum change at every sync time (deg; empty while lofting).
// Figures: DIR/max_slope_change_map.png (two orthographic hemispheres and an equal-area
// longitude-latitude map, diverging colours) and DIR/slope_history.png. Without python3 or
// matplotlib the CSVs are still written and the figures skipped with a warning: a missing
// plotting stack never fails a run (unless `required: true`).
#pragma once

#include <string>
#include <vector>

#include "components/body/body_channels.hpp"
#include "components/surface/surface_channels.hpp"
#include "framework/component.hpp"

namespace tidesurf {

class FiguresOutput : public Component {
 public:
  FiguresOutput(const Parameters& params, const RunContext& ctx);
  static ComponentInfo info();
  void connect(Bus& bus) override;
  void initialize(double t0) override;
  void advance(double t_from, double t_to) override;
  void finalize() override;
  std::vector<std::string> summary() const override;

  /// scripts/plots/slope_figures.py of this source tree (or $TIDESURF_PLOTS_DIR/slope_figures.py).
  static std::string default_script();

 private:
  void record(double t);
  void write_map_csv(const std::string& path) const;
  void write_history_csv(const std::string& path, const std::vector<std::size_t>& facets) const;
  Input<BodyModelPtr> body_;
  Input<FacetField<double>> slope_;
  Input<SlopeStatisticsPtr> stats_;
  std::vector<double> times_;
  std::vector<float> slopes_;  // time-major, rad (NaN while lofting)
  std::size_t n_ = 0;
  std::vector<std::string> notes_;
};

}  // namespace tidesurf
