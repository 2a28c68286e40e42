// surface.acceleration: the net acceleration felt by grains at rest at every facet centroid,
//   a_net = a_g + a_t - w_dot x r - w x (w x r),
// its slope against the facet, and the per-facet slope statistics over the window.
#pragma once

#include <memory>

#include "components/body/body_channels.hpp"
#include "components/channels/shared_channels.hpp"
#include "components/surface/surface_channels.hpp"
#include "components/surface/tide.hpp"
#include "framework/component.hpp"

namespace tidesurf {

class SurfaceAcceleration : public Component {
 public:
  SurfaceAcceleration(const Parameters& params, const RunContext& ctx);
  static ComponentInfo info();
  void connect(Bus& bus) override;
  void initialize(double t0) override;
  void advance(double t_from, double t_to) override;
  void finalize() override;
  std::vector<std::string> summary() const override;
  std::vector<std::pair<std::string, double>> summary_values() const override;

 private:
  void sample(double t);
  /// Earth's closest approach over the window: exit 2 inside the body, a warning inside the
  /// Roche limit (roche_limit.hpp).
  void check_closest_approach();
  Input<BodyModelPtr> body_;
  Input<FacetField<Vec3>> gravity_;
  Input<Quat> attitude_;
  Input<Vec3> omega_, omega_dot_, earth_;
  Input<double> earth_gm_;
  bool use_tide_ = false;
  TideModel tide_model_ = TideModel::exact;
  std::shared_ptr<SampledSignal<FacetField<Vec3>>> accel_signal_;
  std::shared_ptr<SampledSignal<FacetField<double>>> slope_signal_;
  std::shared_ptr<SlopeStatistics> stats_;
  std::shared_ptr<ConstantSignal<SlopeStatisticsPtr>> stats_signal_;
  size_t lofting_now_ = 0;
  size_t lofting_most_ = 0;                       ///< most facets lofting at one sample
  double lofting_first_t_ = 0, lofting_most_t_ = 0;  ///< s, when lofting began, when it peaked
};

}  // namespace tidesurf
