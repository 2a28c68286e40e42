#include "components/ephemeris/table_component.hpp"

#include <cstdio>
#include <limits>

#include "components/ephemeris/ephemeris_ports.hpp"
#include "framework/registry.hpp"
#include "framework/units.hpp"

namespace tidesurf {

ComponentInfo TableEphemeris::info() {
  ComponentInfo i;
  i.type = "ephemeris.table";
  i.summary = "Earth relative to the asteroid from a vector table (JPL Horizons text or CSV), Hermite-interpolated.";
  i.description =
      "Accepts Horizons' text output (rows between $$SOE and $$EOE, default multi-line or CSV_FORMAT=YES layout, "
      "units from its 'Output units' line) or a CSV whose header names columns with units "
      "(jd_tdb|t_j2000_s|t_s, x_km|x_m|x_au, ..., vx_kmps|vx_mps|vx_aupd, ...). Interpolation matches positions "
      "and velocities at every row; reading outside the table's span stops the run (exit 1) naming the span. "
      "See docs/ephemeris.md.";
  auto& p = i.parameters;
  p.path("file", "", "The vector table.").existing();
  p.choice("interpolation", {"hermite7", "cubic"}, "hermite7",
           "hermite7: degree 7 through 4 rows (2 mm at 10 min steps); cubic: 2 rows (9 m at 10 min).");
  p.choice("units", {"from_file", "km_s", "km_d", "au_d", "m_s"}, "from_file",
           "Units of a Horizons file without an 'Output units' line.");
  p.boolean("negate", "false", "The table holds the asteroid relative to Earth: negate it.");
  declare_earth_gm(p);
  p.real("planet_radius", "km", "6378.137 km",
         "Radius of the planet (Earth's equatorial radius, WGS-84); a table row inside it is refused.")
      .above(0);
  i.outputs = ephemeris_outputs();
  return i;
}

TableEphemeris::TableEphemeris(const Parameters& params, const RunContext& ctx) : Component(params, ctx) {}

StateVector TableEphemeris::state(double t) const {
  try {
    return table_->state(t);
  } catch (const EphemerisError& e) {
    throw RunError(name() + ": " + e.what());
  }
}

void TableEphemeris::connect(Bus& bus) {
  earth_.publish(bus, *this, [this](double t) { return state(t); }, params_.real("gm"));
  for (const char* c : {channels::earth_position.name, channels::earth_velocity.name, channels::earth_distance.name})
    bus.set_origin(channel(c), "table " + params_.string("file"));
}

void TableEphemeris::initialize(double) {
  VectorTableOptions opt;
  opt.interpolation = params_.string("interpolation") == "cubic" ? TableInterpolation::cubic : TableInterpolation::hermite7;
  const std::string& u = params_.string("units");
  opt.units = u == "km_s"   ? TableUnits::km_s
              : u == "km_d" ? TableUnits::km_d
              : u == "au_d" ? TableUnits::au_d
              : u == "m_s"  ? TableUnits::m_s
                            : TableUnits::from_file;
  opt.negate = params_.boolean("negate");
  try {
    table_ = VectorTable::load(params_.string("file"), ctx_.epoch_tdb, opt);
  } catch (const EphemerisError& e) {
    params_.fail("file", e.what());
  }
  // Physical sanity: a row inside the planet is a collision (or a table in the wrong units),
  // not a flyby.
  const double planet = params_.real("planet_radius");
  double d_min = std::numeric_limits<double>::infinity(), t_min = 0;
  for (double t : table_->times()) {
    const double d = table_->state(t).r.norm();
    if (!(d >= d_min)) d_min = d, t_min = t;  // NaN rows are refused by the reader
  }
  if (!(d_min > planet)) {
    char buf[240];
    std::snprintf(buf, sizeof buf, "the closest row, at t = %.6g h, puts Earth %.6g km from the asteroid, inside the "
                  "planet (planet_radius %.6g km): the body would hit it; check the table's units or its centre and "
                  "target", t_min / 3600, d_min / 1e3, planet / 1e3);
    params_.fail("file", buf);
  }
  // The table has produced exactly its span: reads outside it are errors (exit 1), not extrapolation.
  earth_.produced(table_->t_begin(), table_->t_end());
  if (table_->t_begin() > ctx_.t_start || table_->t_end() < ctx_.t_stop)
    warn("the table covers " + format_quantity(table_->t_begin(), "h") + " .. " +
        format_quantity(table_->t_end(), "h") + " but the window is " + format_quantity(ctx_.t_start, "h") + " .. " +
        format_quantity(ctx_.t_stop, "h") + "; the run will stop where the table ends");
}

std::vector<std::string> TableEphemeris::summary() const {
  return {name() + ": " + table_->description()};
}

TIDESURF_REGISTER(TableEphemeris)

}  // namespace tidesurf
