#include "components/surface/acceleration_component.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "components/surface/effective_acceleration.hpp"
#include "components/surface/roche_limit.hpp"
#include "framework/angles.hpp"
#include "framework/registry.hpp"

namespace tidesurf {

namespace {
/// si / per to four significant digits ("3.417 Earth radii", "173.2 m"), whole numbers from
/// 10,000 on ("21797 km", not "2.18e+04 km"), then the unit.
std::string short_quantity(double si, double per, const char* unit) {
  const double v = si / per;
  char buf[64];
  std::snprintf(buf, sizeof buf, std::fabs(v) >= 1e4 && std::fabs(v) < 1e12 ? "%.0f %s" : "%.4g %s", v, unit);
  return buf;
}
}  // namespace

ComponentInfo SurfaceAcceleration::info() {
  ComponentInfo i;
  i.type = "surface.acceleration";
  i.summary = "Net acceleration and slope at every facet: self-gravity + Earth's tide + rotation (docs/design.md).";
  i.description =
      "a_net = a_g + a_t - w_dot x r - w x (w x r) at each facet centroid (body frame), Coriolis zero for grains at "
      "rest. Slope theta = acos(-n . a_net/|a_net|); a facet where n . a_net > 0 is lofting (reported, not a slope). "
      "The tide is the exact differential one, GM_E [(R - r)/|R - r|^3 - R/|R|^3], or its quadrupole form; it is "
      "applied when an ephemeris produces earth.position (none in a static scene). Statistics per facet: initial "
      "slope, signed maximum slope change and its time, minimum and maximum slope, lofting.";
  i.parameters.choice("tide", {"exact", "quadrupole", "none"}, "exact",
                      "Tidal acceleration model (used when an ephemeris is in the scenario).");
  i.inputs = {
      Port::reads(channels::body_model, "Centroids and normals"),
      Port::reads(channels::surface_gravity),
      Port::reads(channels::body_omega),
      Port::reads(channels::body_omega_dot),
      Port::reads_optional(channels::body_attitude, "Attitude inertial -> body (for Earth's direction)"),
      Port::reads_optional(channels::earth_position, "Earth relative to the asteroid, inertial (for the tide)"),
      Port::reads_optional(channels::earth_gm, "Earth's GM (for the tide)"),
  };
  i.outputs = {Port::writes(channels::surface_acceleration), Port::writes(channels::surface_slope),
               Port::writes(channels::surface_slope_stats)};
  return i;
}

SurfaceAcceleration::SurfaceAcceleration(const Parameters& params, const RunContext& ctx) : Component(params, ctx) {
  const std::string& t = params.string("tide");
  tide_model_ = t == "quadrupole" ? TideModel::quadrupole : TideModel::exact;
}

void SurfaceAcceleration::connect(Bus& bus) {
  body_ = bus.input(channel(channels::body_model), name());
  gravity_ = bus.input(channel(channels::surface_gravity), name());
  omega_ = bus.input(channel(channels::body_omega), name());
  omega_dot_ = bus.input(channel(channels::body_omega_dot), name());
  attitude_ = bus.input(channel(channels::body_attitude), name());
  earth_ = bus.input(channel(channels::earth_position), name());
  earth_gm_ = bus.input(channel(channels::earth_gm), name());
  use_tide_ = params_.string("tide") != "none" && earth_.linked();
  if (use_tide_ && !(attitude_.linked() && earth_gm_.linked()))
    params_.fail("tide", "the tide needs body.attitude and earth.gm as well as earth.position; add a spin and an "
                         "ephemeris component, or set tide: none");
  if (params_.given("tide") && params_.string("tide") != "none" && !earth_.linked())
    params_.fail("tide", "tide: " + params_.string("tide") +
                             " needs Earth's position, but no ephemeris component produces earth.position; add "
                             "ephemeris.hyperbola or set tide: none");
  accel_signal_ = std::make_shared<SampledSignal<FacetField<Vec3>>>();
  slope_signal_ = std::make_shared<SampledSignal<FacetField<double>>>();
  stats_signal_ = std::make_shared<ConstantSignal<SlopeStatisticsPtr>>(nullptr);
  bus.publish(channel(channels::surface_acceleration), name(), accel_signal_);
  bus.publish(channel(channels::surface_slope), name(), slope_signal_);
  bus.publish(channel(channels::surface_slope_stats), name(), stats_signal_);
}

void SurfaceAcceleration::initialize(double t0) {
  stats_ = std::make_shared<SlopeStatistics>(body_.value()->facet_count());
  stats_signal_->set(stats_);
  if (use_tide_) check_closest_approach();
  sample(t0);
}

void SurfaceAcceleration::check_closest_approach() {
  const BodyModel& body = *body_.value();
  // Earth's distance at the times the run samples (the sync times; at most 100,000 of them,
  // evenly spaced beyond that). A table read outside its span is skipped here: the run stops
  // there with its own message.
  const double span = ctx_.t_stop - ctx_.t_start;
  const long n = span > 0 ? std::min(100000L, std::max(1L, long(std::ceil(span / ctx_.sync)))) : 0;
  double d_min = std::numeric_limits<double>::infinity(), t_min = ctx_.t_start;
  for (long k = 0; k <= n; ++k) {
    const double t = n > 0 ? ctx_.t_start + span * double(k) / double(n) : ctx_.t_start;
    try {
      const double d = earth_.at(t).norm();
      if (d < d_min) d_min = d, t_min = t;
    } catch (const RunError&) {
    }
  }
  if (!std::isfinite(d_min)) return;
  double r_body = 0;
  for (const Vec3& v : body.mesh.vertices) r_body = std::max(r_body, v.norm());
  if (!(d_min > r_body))
    params_.fail("tide", "Earth's centre comes within " + short_quantity(d_min, 1e3, "km") + " of the body's centre at t = " +
                             short_quantity(t_min, 3600, "h") + ", inside the body (its farthest vertex is at " +
                             short_quantity(r_body, 1, "m") + "): this is no flyby; check the ephemeris (perigee_radius, "
                             "the table's units) or set tide: none");
  const double roche = fluid_roche_limit(earth_gm_.value(), body.density);
  if (d_min < roche) {
    warn("Earth comes within " + short_quantity(d_min, 1e3, "km") + " (" +
         short_quantity(d_min, constants::R_earth, "Earth radii") + ") at t = " + short_quantity(t_min, 3600, "h") +
         ", inside the fluid Roche limit " + short_quantity(roche, 1e3, "km") + " (" +
         short_quantity(roche, constants::R_earth, "Earth radii") + "; 2.44 (3 GM_E / (4 pi G rho))^(1/3) at the body's "
         "bulk density " + short_quantity(body.density, 1, "kg/m^3") +
         "): a strengthless rubble pile is torn apart there, which a fixed shape does not follow; slopes and "
         "resurfacing inside it are not a prediction");
  }
}

void SurfaceAcceleration::advance(double, double t_to) { sample(t_to); }

void SurfaceAcceleration::sample(double t) {
  const BodyModel& body = *body_.value();
  const FacetField<Vec3> g = gravity_.value();
  const size_t n = body.facet_count();
  FacetField<Vec3> tide(n, Vec3::Zero());
  if (use_tide_) {
    // Earth in the body frame: R_body = q R_inertial (q maps inertial -> body).
    Vec3 R = attitude_.at(t) * earth_.at(t);
    double gm = earth_gm_.value();
#pragma omp parallel for schedule(static) if (n > 50000)  // 4k facets: threads cost more than they save
    for (long i = 0; i < static_cast<long>(n); ++i)
      tide[i] = tidesurf::tide(tide_model_, R, body.centroids[i], gm);
  }
  FacetField<Vec3> a(n);
  std::vector<FacetSlope> slopes(n);
  effective_acceleration_field(n, body.centroids.data(), body.normals.data(), g.data(), tide.data(), omega_.at(t),
                               omega_dot_.at(t), a.data(), slopes.data());
  FacetField<double> theta(n);
  lofting_now_ = 0;
  for (size_t i = 0; i < n; ++i) {
    theta[i] = slopes[i].lofting ? std::nan("") : slopes[i].slope;
    lofting_now_ += slopes[i].lofting;
  }
  if (lofting_now_ > 0 && lofting_most_ == 0) lofting_first_t_ = t;
  if (lofting_now_ > lofting_most_) lofting_most_ = lofting_now_, lofting_most_t_ = t;
  stats_->add(t, slopes);
  accel_signal_->append(t, std::move(a));
  slope_signal_->append(t, std::move(theta));
}

void SurfaceAcceleration::finalize() {
  size_t ever = 0;
  for (const auto& f : stats_->summaries()) ever += f.lofting_ever;
  if (ever == 0) return;
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%zu of %zu facets are lofting at some time (negative effective normal gravity, n . a_net > 0: grains "
                "there leave the surface), first at t = %s, most at once %zu at t = %s; their slopes are undefined and "
                "they are left out of the slope statistics and of resurfacing",
                ever, stats_->summaries().size(), short_quantity(lofting_first_t_, 3600, "h").c_str(), lofting_most_,
                short_quantity(lofting_most_t_, 3600, "h").c_str());
  warn(buf);
}

namespace {
/// The whole-body figures of the facets' slope statistics (area-weighted over facets with a
/// slope; lofting counted over all), shared by the console summary and the manifest values.
struct SlopeFigures {
  double mean = 0, max_slope = 0, up = 0, down = 0, t_up = 0, t_down = 0, big_area_fraction = 0;
  std::size_t lofting = 0;
};

SlopeFigures slope_figures(const std::vector<FacetSlopeSummary>& s, const BodyModel& body) {
  SlopeFigures f;
  double area = 0, mean = 0, big_area = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    f.lofting += s[i].lofting_ever;
    if (std::isnan(s[i].initial_slope)) continue;
    area += body.areas[i];
    mean += body.areas[i] * s[i].initial_slope;
    f.max_slope = std::max(f.max_slope, s[i].initial_slope);
    if (std::fabs(rad_to_deg(s[i].max_change)) > 0.5) big_area += body.areas[i];
    if (s[i].max_change > f.up) f.up = s[i].max_change, f.t_up = s[i].t_max_change;
    if (s[i].max_change < f.down) f.down = s[i].max_change, f.t_down = s[i].t_max_change;
  }
  f.mean = mean / area;
  f.big_area_fraction = big_area / area;
  return f;
}
}  // namespace

std::vector<std::pair<std::string, double>> SurfaceAcceleration::summary_values() const {
  const SlopeFigures f = slope_figures(stats_->summaries(), *body_.value());
  return {{"mean_slope_deg", rad_to_deg(f.mean)},
          {"max_slope_change_max_deg", rad_to_deg(f.up)},
          {"max_slope_change_min_deg", rad_to_deg(f.down)},
          {"time_of_largest_rise_s", f.t_up},
          {"time_of_largest_drop_s", f.t_down},
          {"area_fraction_change_above_0.5deg", f.big_area_fraction},
          {"lofting_facets", double(f.lofting)}};
}

std::vector<std::string> SurfaceAcceleration::summary() const {
  const SlopeFigures f = slope_figures(stats_->summaries(), *body_.value());
  char buf[300];
  std::snprintf(buf, sizeof buf, "%s: area-weighted mean slope %.2f deg, maximum slope %.2f deg, %zu lofting facets%s",
                name().c_str(), rad_to_deg(f.mean), rad_to_deg(f.max_slope), f.lofting, use_tide_ ? "" : " (no tide)");
  std::vector<std::string> out{buf};
  if (stats_->samples() > 1) {
    std::snprintf(buf, sizeof buf, "%s: maximum slope change %+.3f .. %+.3f deg over the window", name().c_str(),
                  rad_to_deg(f.down), rad_to_deg(f.up));
    out.push_back(buf);
  }
  return out;
}

TIDESURF_REGISTER(SurfaceAcceleration)

}  // namespace tidesurf
