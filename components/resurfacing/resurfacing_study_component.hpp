// study.resurfacing: the second stage of the tidal resurfacing model, in two steps with files
// between them (components/resurfacing/response_table.hpp):
//  1. the response table: DEM patches sampled over the plane of (initial slope, slope
//     variation) from the pooled facets of every orientation of the scenario (a sweep's cases;
//     a run without a sweep is one orientation), allocated adaptively (adaptive_sampling.hpp),
//     run as work units over threads and ranks (framework/work_units.hpp), resumable;
//     DIR/response/{patches.csv, bins.csv, response.json}. Computed once per DEM digest;
//     `response_table` names an existing one instead.
//  2. the maps: every facet of every orientation takes the table's value for its bin (summary,
//     surface arrays, figures), and across orientations the probability of >= 3 % per facet.
// In a sweep, each case only collects its facets and drive (study_facets.vtp, study_tape.bin);
// both steps run after the last case (ComponentInfo::after_sweep).
#pragma once

#include <memory>

#include "components/body/body_channels.hpp"
#include "components/channels/shared_channels.hpp"
#include "components/surface/surface_channels.hpp"
#include "components/resurfacing/resurfacing_statistics.hpp"
#include "framework/component.hpp"

namespace tidesurf {

class ResurfacingStudy : public Component {
 public:
  ResurfacingStudy(const Parameters& params, const RunContext& ctx);
  static ComponentInfo info();
  void connect(Bus& bus) override;
  void finalize() override;
  std::vector<std::string> summary() const override;
  std::vector<std::pair<std::string, double>> summary_values() const override;
  /// For `tidesurf validate`: the table's units, beds and estimated core-hours (study_cost.hpp).
  std::vector<std::string> plan(const std::vector<int>& cores) const override;
  /// After a sweep: the response table from every case's facets, then every case's maps, and
  /// DIR/orientations.csv/png, DIR/surface.vtp and DIR/resurfacing_probability.png.
  static void after_sweep(const SweepOutcome& outcome);

 private:
  void collect(const std::string& dir) const;
  Input<BodyModelPtr> body_;
  Input<FacetField<Vec3>> accel_;
  Input<SlopeStatisticsPtr> stats_;
  std::shared_ptr<ConstantSignal<FacetField<double>>> resurfacing_signal_, class_signal_;
  std::vector<std::string> summary_lines_;
  std::vector<std::pair<std::string, double>> values_;
};

}  // namespace tidesurf
