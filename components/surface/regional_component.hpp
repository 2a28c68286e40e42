// surface.regional: area-weighted regional statistics over facet k-rings (CGAL), e.g. the
// regional slope a lander-sized or patch-sized region sees rather than one facet's.
#pragma once

#include <memory>

#include "components/body/body_channels.hpp"
#include "components/surface/surface_channels.hpp"
#include "framework/component.hpp"

namespace tidesurf {

class RegionalStatistics : public Component {
 public:
  using Component::Component;
  static ComponentInfo info();
  void connect(Bus& bus) override;
  void initialize(double t0) override;
  std::vector<std::string> summary() const override;

 private:
  Input<BodyModelPtr> body_;
  Input<FacetField<double>> slope_;
  std::shared_ptr<ConstantSignal<FacetField<double>>> regional_, ring_area_;
  double mean_ring_facets_ = 0;
};

}  // namespace tidesurf
