// dem.patch: one soft-sphere DEM patch driven by a facet's acceleration history from a tape
// written by a dynamics run (output.tape). Rerunning DEM never recomputes the dynamics.
#pragma once

#include "components/dem/patch/patch_unit.hpp"
#include "framework/component.hpp"

namespace tidesurf {

class DemPatch : public Component {
 public:
  DemPatch(const Parameters& params, const RunContext& ctx);
  static ComponentInfo info();
  void connect(Bus&) override {}
  void finalize() override;
  std::vector<std::string> summary() const override;
  std::vector<std::pair<std::string, double>> summary_values() const override;

 private:
  PatchUnitResult result_;
  std::size_t facet_ = 0;
};

/// A facet's slope history on a tape, deg (patch_slope of every sample).
struct TapeFacetSlopes {
  double initial_slope_deg = 0;
  /// Signed change of largest magnitude from the initial slope: the max_slope_change_deg of
  /// facets.csv, surface.vtp and result.json (one meaning everywhere).
  double max_slope_change_deg = 0;
  double max_slope_rise_deg = 0;  ///< largest rise above the initial slope (>= 0): how facet -1 is chosen
};
TapeFacetSlopes tape_facet_slopes(const Tape& tape, std::size_t facet);

/// The facet of a tape with the largest max_slope_rise_deg among those (pressed on the surface)
/// whose initial slope is below `max_slope_deg`.
std::size_t pick_facet(const Tape& tape, double max_slope_deg);

}  // namespace tidesurf
