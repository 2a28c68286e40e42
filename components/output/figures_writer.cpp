#include "components/output/figures_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "components/output/plot_script.hpp"
#include "framework/angles.hpp"
#include "framework/output_file.hpp"
#include "framework/registry.hpp"

namespace tidesurf {

namespace {

}  // namespace

ComponentInfo FiguresOutput::info() {
  ComponentInfo i;
  i.type = "output.figures";
  i.summary = "PNG maps of the maximum slope change (both hemispheres) and slope histories of the extreme facets.";
  i.description =
      "Writes DIR/slope_change_map.csv (per facet: centroid, lon/lat, vertices, initial slope, signed maximum slope "
      "change and its time, lofting) and DIR/slope_history.csv (slope of the `top` facets with the largest positive "
      "and the `top` with the largest negative change at every sync time), then runs scripts/plots/slope_figures.py "
      "(python3 + matplotlib) on the run folder: DIR/max_slope_change_map.png (orthographic views along `views` and "
      "an equal-area longitude-latitude map, diverging colour scale symmetric about 0) and DIR/slope_history.png. "
      "If python3 or matplotlib is missing the figures are skipped with a warning, never failing the run.";
  auto& p = i.parameters;
  p.integer("top", "3", "Facets with the largest positive (and negative) maximum change in the history plot.").range(1, 20);
  p.strings("views", "[+x, -x]", "Orthographic views of the map: body axes the viewer looks from (+x, -x, +y, ...).");
  p.string("python", "", "Python interpreter (default: $TIDESURF_PYTHON, python3, /usr/bin/python3, the first with matplotlib).")
      .optional_value();
  p.path("script", "", "Plot script (default: scripts/plots/slope_figures.py of the tidesurf sources).").optional_value();
  p.boolean("required", "false", "Fail the run (exit 1) when the figures cannot be made, instead of warning.");
  i.inputs = {
      Port::reads(channels::body_model, "mesh and facet geometry"),
      Port::reads(channels::surface_slope, "slope at every sync time"),
      Port::reads(channels::surface_slope_stats, "per-facet maximum slope change and its time"),
  };
  i.is_output = true;
  return i;
}

FiguresOutput::FiguresOutput(const Parameters& params, const RunContext& ctx) : Component(params, ctx) {
  for (const auto& v : params.strings("views")) {
    std::string s = v;
    if (!s.empty() && s[0] != '+' && s[0] != '-') s = "+" + s;
    if (s.size() != 2 || (s[1] != 'x' && s[1] != 'y' && s[1] != 'z'))
      params.fail("views", "'" + v + "' is not a body axis; use +x, -x, +y, -y, +z or -z");
  }
}

void FiguresOutput::connect(Bus& bus) {
  body_ = bus.input(channel(channels::body_model), name());
  slope_ = bus.input(channel(channels::surface_slope), name());
  stats_ = bus.input(channel(channels::surface_slope_stats), name());
}

void FiguresOutput::initialize(double t0) {
  n_ = body_.value()->facet_count();
  record(t0);
}

void FiguresOutput::advance(double, double t_to) { record(t_to); }

void FiguresOutput::record(double t) {
  const FacetField<double> s = slope_.at(t);
  if (s.size() != n_)
    throw RunError(name() + ": surface.slope has " + std::to_string(s.size()) + " facets, body.model " + std::to_string(n_));
  times_.push_back(t);
  for (double v : s) slopes_.push_back(std::isfinite(v) && v <= constants::pi / 2 ? float(v) : NAN);
}

std::string FiguresOutput::default_script() { return plots_dir() + "/slope_figures.py"; }

void FiguresOutput::write_map_csv(const std::string& path) const {
  const BodyModel& b = *body_.value();
  const SlopeStatistics& st = *stats_.value();
  std::ofstream f(path + ".tmp");
  if (!f) throw RunError(name() + ": cannot write " + path);
  f << "facet,cx_m,cy_m,cz_m,lon_deg,lat_deg,area_m2,v0x_m,v0y_m,v0z_m,v1x_m,v1y_m,v1z_m,v2x_m,v2y_m,v2z_m,"
       "initial_slope_deg,max_slope_change_deg,time_of_max_change_s,lofting\n";
  char buf[128];
  auto num = [&](double v) {
    if (std::isfinite(v)) std::snprintf(buf, sizeof buf, ",%.9g", v);
    else std::snprintf(buf, sizeof buf, ",nan");
    f << buf;
  };
  for (std::size_t i = 0; i < n_; ++i) {
    const Vec3& c = b.centroids[i];
    f << i;
    num(c.x());
    num(c.y());
    num(c.z());
    num(rad_to_deg(std::atan2(c.y(), c.x())));
    num(rad_to_deg(std::asin(std::clamp(c.z() / c.norm(), -1.0, 1.0))));
    num(b.areas[i]);
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = b.mesh.vertices[b.mesh.facets[i][k]];
      num(v.x());
      num(v.y());
      num(v.z());
    }
    const FacetSlopeSummary& s = st[i];
    num(rad_to_deg(s.initial_slope));
    num(rad_to_deg(s.max_change));
    num(s.t_max_change);
    f << "," << (s.lofting_ever ? 1 : 0) << "\n";
  }
  commit_stream(f, path);
}

void FiguresOutput::write_history_csv(const std::string& path, const std::vector<std::size_t>& facets) const {
  std::ofstream f(path + ".tmp");
  if (!f) throw RunError(name() + ": cannot write " + path);
  f << "t_s";
  for (auto i : facets) f << ",facet_" << i << "_slope_deg";
  f << "\n";
  char buf[64];
  for (std::size_t k = 0; k < times_.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.10g", times_[k]);
    f << buf;
    for (auto i : facets) {
      const float v = slopes_[k * n_ + i];
      if (std::isfinite(v)) {
        std::snprintf(buf, sizeof buf, ",%.9g", rad_to_deg(double(v)));
        f << buf;
      } else {
        f << ",";
      }
    }
    f << "\n";
  }
  commit_stream(f, path);
}

void FiguresOutput::finalize() {
  const SlopeStatistics& st = *stats_.value();
  // The `top` facets of each sign by maximum change (ties broken by facet index: reproducible).
  const std::size_t top = std::size_t(params_.integer("top"));
  std::vector<std::size_t> idx(n_);
  for (std::size_t i = 0; i < n_; ++i) idx[i] = i;
  auto change = [&](std::size_t i) { return std::isfinite(st[i].max_change) ? st[i].max_change : 0.0; };
  std::vector<std::size_t> pos = idx, neg = idx;
  std::stable_sort(pos.begin(), pos.end(), [&](auto a, auto b) { return change(a) > change(b); });
  std::stable_sort(neg.begin(), neg.end(), [&](auto a, auto b) { return change(a) < change(b); });
  std::vector<std::size_t> chosen;
  for (std::size_t k = 0; k < std::min(top, n_); ++k)
    if (change(pos[k]) > 0) chosen.push_back(pos[k]);
  for (std::size_t k = 0; k < std::min(top, n_); ++k)
    if (change(neg[k]) < 0 && std::find(chosen.begin(), chosen.end(), neg[k]) == chosen.end()) chosen.push_back(neg[k]);

  const std::string dir = ctx_.out_dir;
  write_map_csv(dir + "/slope_change_map.csv");
  write_history_csv(dir + "/slope_history.csv", chosen);
  notes_.push_back(name() + ": wrote " + dir + "/slope_change_map.csv and slope_history.csv");

  const bool required = params_.boolean("required");
  auto skip = [&](const std::string& why) {
    if (required) throw RunError(name() + ": " + why);
    warn(why + "; figures skipped (the CSV files are written)");
    notes_.push_back(name() + ": figures skipped: " + why);
  };
  const std::string script = params_.has("script") ? params_.string("script") : default_script();
  // One "--views=+x,-x" argument: a bare "-x" would read as an option.
  std::string views;
  for (const auto& v : params_.strings("views")) views += (views.empty() ? "" : ",") + v;
  const std::string why = run_plot_script(script, {dir, "--views=" + views}, dir + "/figures.log",
                                          params_.has("python") ? params_.string("python") : "");
  if (!why.empty()) return skip(why);
  notes_.push_back(name() + ": wrote " + dir + "/max_slope_change_map.png and slope_history.png");
}

std::vector<std::string> FiguresOutput::summary() const { return notes_; }

TIDESURF_REGISTER(FiguresOutput)

}  // namespace tidesurf
