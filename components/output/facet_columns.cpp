#include "components/output/facet_columns.hpp"

#include <cmath>

#include "framework/angles.hpp"

namespace tidesurf {

namespace {
FacetColumn scalar(const std::string& name, const std::vector<double>& v) { return {name, 1, v}; }

/// A column of angles, radians in, degrees out.
FacetColumn degrees(const std::string& name, const std::vector<double>& rad) {
  FacetColumn c{name, 1, rad};
  for (auto& x : c.values) x = rad_to_deg(x);
  return c;
}
}  // namespace

std::vector<Port> FacetColumnSource::ports() {
  return {
      Port::reads(channels::body_model, "Mesh, centroids, normals, areas"),
      Port::reads_optional(channels::surface_slope),
      Port::reads_optional(channels::surface_gravity),
      Port::reads_optional(channels::surface_potential),
      Port::reads_optional(channels::surface_slope_stats),
      Port::reads_optional(channels::surface_expected_resurfacing),
      Port::reads_optional(channels::surface_slope_class),
      Port::reads_optional(channels::surface_regional_slope),
  };
}

void FacetColumnSource::connect(Bus& bus, const std::string& reader, const Component& owner) {
  body_ = bus.input(owner.channel(channels::body_model), reader);
  slope_ = bus.input(owner.channel(channels::surface_slope), reader);
  potential_ = bus.input(owner.channel(channels::surface_potential), reader);
  gravity_ = bus.input(owner.channel(channels::surface_gravity), reader);
  stats_ = bus.input(owner.channel(channels::surface_slope_stats), reader);
  resurfacing_ = bus.input(owner.channel(channels::surface_expected_resurfacing), reader);
  slope_class_ = bus.input(owner.channel(channels::surface_slope_class), reader);
  regional_ = bus.input(owner.channel(channels::surface_regional_slope), reader);
}

std::vector<FacetColumn> FacetColumnSource::columns(double t_start) const {
  const BodyModel& b = body();
  std::vector<FacetColumn> out;
  out.push_back(scalar("area_m2", b.areas));
  if (slope_.linked()) out.push_back(degrees("slope_deg", slope_.at(t_start)));
  if (gravity_.linked()) {
    FacetColumn g{"gravity_mps2", 3, {}};
    for (const auto& v : gravity_.value()) g.values.insert(g.values.end(), {v.x(), v.y(), v.z()});
    out.push_back(std::move(g));
  }
  if (potential_.linked()) out.push_back(scalar("potential_m2ps2", potential_.value()));
  if (regional_.linked()) out.push_back(degrees("regional_slope_deg", regional_.value()));
  if (stats_.linked() && stats_.value() && stats_.value()->samples() > 1) {
    const auto& s = stats_.value()->summaries();
    FacetColumn init{"initial_slope_deg", 1, {}}, change{"max_slope_change_deg", 1, {}},
        when{"time_of_max_change_s", 1, {}}, lo{"min_slope_deg", 1, {}}, hi{"max_slope_deg", 1, {}},
        loft{"lofting", 1, {}};
    for (const auto& f : s) {
      init.values.push_back(rad_to_deg(f.initial_slope));
      change.values.push_back(rad_to_deg(f.max_change));
      when.values.push_back(f.t_max_change);
      lo.values.push_back(rad_to_deg(f.min_slope));
      hi.values.push_back(rad_to_deg(f.max_slope));
      loft.values.push_back(f.lofting_ever ? 1.0 : 0.0);
    }
    for (auto* c : {&init, &change, &when, &lo, &hi, &loft}) out.push_back(std::move(*c));
  }
  if (resurfacing_.linked()) out.push_back(scalar("expected_resurfacing_pct", resurfacing_.value()));
  if (slope_class_.linked()) out.push_back(scalar("slope_class", slope_class_.value()));
  return out;
}

std::vector<FacetColumn> FacetColumnSource::slope_columns(double t, double t_start) const {
  FacetColumn now = degrees("slope_deg", slope_.at(t));
  FacetColumn start = degrees("slope_variation_deg", slope_.at(t_start));
  for (size_t i = 0; i < now.values.size(); ++i) start.values[i] = now.values[i] - start.values[i];
  return {now, start};
}

}  // namespace tidesurf
