// The per-facet quantities a run has produced, gathered once as named columns, so that the VTK
// surface and the facets CSV write the same numbers under the same names.
#pragma once

#include <string>
#include <vector>

#include "components/body/body_channels.hpp"
#include "components/channels/shared_channels.hpp"
#include "components/surface/surface_channels.hpp"
#include "framework/component.hpp"

namespace tidesurf {

struct FacetColumn {
  std::string name;            ///< "slope_deg", "gravity_mps2"
  int components = 1;          ///< 1 or 3
  std::vector<double> values;  ///< facets x components, row-major
};

/// The optional per-facet inputs of a surface writer, read at the end of the run.
class FacetColumnSource {
 public:
  /// Ports (all optional but body.model) a writer declares.
  static std::vector<Port> ports();
  void connect(Bus& bus, const std::string& reader, const Component& owner);
  const BodyModel& body() const { return *body_.value(); }
  /// Columns available at time t (the static ones and the statistics complete at finalize).
  std::vector<FacetColumn> columns(double t_start) const;
  /// Slope and slope variation from the start at time t (for time series), degrees.
  bool has_slopes() const { return slope_.linked(); }
  std::vector<FacetColumn> slope_columns(double t, double t_start) const;

 private:
  Input<BodyModelPtr> body_;
  Input<FacetField<double>> slope_, potential_, resurfacing_, slope_class_, regional_;
  Input<FacetField<Vec3>> gravity_;
  Input<SlopeStatisticsPtr> stats_;
};

}  // namespace tidesurf
