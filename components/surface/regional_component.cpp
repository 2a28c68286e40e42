#include "components/surface/regional_component.hpp"

#include <cstdio>

#include "components/surface/facet_neighbourhoods.hpp"
#include "framework/registry.hpp"

namespace tidesurf {

ComponentInfo RegionalStatistics::info() {
  ComponentInfo i;
  i.type = "surface.regional";
  i.summary = "Area-weighted regional slope over each facet's k-ring of neighbours (CGAL Surface_mesh).";
  i.description =
      "The k-ring of a facet is the facet and, k times over, every facet sharing a vertex with the ring so far. "
      "surface.regional_slope is the area-weighted mean of the window-start slope over it (lofting facets left "
      "out); surface.ring_area the ring's area. On Apophis (mean facet 97 m^2) k = 1 covers about 13 facets.";
  i.parameters.integer("rings", "1", "k: number of vertex-neighbour rings around each facet.").range(0, 50);
  i.inputs = {Port::reads(channels::body_model, "Mesh and facet areas"), Port::reads(channels::surface_slope)};
  i.outputs = {Port::writes(channels::surface_regional_slope), Port::writes(channels::surface_ring_area)};
  return i;
}

void RegionalStatistics::connect(Bus& bus) {
  body_ = bus.input(channel(channels::body_model), name());
  slope_ = bus.input(channel(channels::surface_slope), name());
  regional_ = std::make_shared<ConstantSignal<FacetField<double>>>(FacetField<double>{});
  ring_area_ = std::make_shared<ConstantSignal<FacetField<double>>>(FacetField<double>{});
  bus.publish(channel(channels::surface_regional_slope), name(), regional_);
  bus.publish(channel(channels::surface_ring_area), name(), ring_area_);
}

void RegionalStatistics::initialize(double t0) {
  const BodyModel& b = *body_.value();
  auto rings = facet_k_rings(b.mesh, static_cast<int>(params_.integer("rings")));
  regional_->set(ring_average(rings, b.areas, slope_.at(t0)));
  FacetField<double> area(rings.size(), 0.0);
  double count = 0;
  for (size_t f = 0; f < rings.size(); ++f) {
    for (int g : rings[f]) area[f] += b.areas[g];
    count += rings[f].size();
  }
  mean_ring_facets_ = count / rings.size();
  ring_area_->set(std::move(area));
}

std::vector<std::string> RegionalStatistics::summary() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s: %ld-rings of %.1f facets on average", name().c_str(), params_.integer("rings"),
                mean_ring_facets_);
  return {buf};
}

TIDESURF_REGISTER(RegionalStatistics)

}  // namespace tidesurf
