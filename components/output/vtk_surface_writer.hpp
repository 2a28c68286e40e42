// output.vtk_surface: the shape in the body frame with per-facet cell data, for ParaView:
// DIR/surface.vtp at the end of the run, and optionally DIR/slopes.pvd, a time series of slope
// and slope variation (one .vtp per sync time, for ParaView's time controls).
#pragma once

#include <string>
#include <vector>

#include "components/output/facet_columns.hpp"
#include "framework/component.hpp"

namespace tidesurf {

/// Write a mesh with cell data as VTK XML PolyData (binary, zlib-compressed).
void write_surface_vtp(const std::string& path, const BodyModel& body, const std::vector<FacetColumn>& columns);

class VtkSurfaceWriter : public Component {
 public:
  VtkSurfaceWriter(const Parameters& params, const RunContext& ctx);
  static ComponentInfo info();
  void connect(Bus& bus) override;
  void initialize(double t0) override;
  void advance(double t_from, double t_to) override;
  void finalize() override;
  std::vector<std::string> summary() const override;
  std::vector<std::string> output_files() const override;

 private:
  void write_step(double t);
  FacetColumnSource source_;
  bool series_ = false;
  double series_interval_ = 0.0;
  double next_step_ = 0.0;
  std::vector<std::pair<double, std::string>> steps_;  ///< (t, file relative to DIR)
};

}  // namespace tidesurf
