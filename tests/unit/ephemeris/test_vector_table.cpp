// VectorTable: tables sampled from the analytic hyperbola (tidesurf CSV, Horizons multi-line,
// Horizons CSV, au/day units, the synthetic fixture) read back and compared with the hyperbola;
// error messages for times outside the span and for malformed files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>

#include "components/ephemeris/hyperbola_orbit.hpp"
#include "components/ephemeris/vector_table.hpp"
#include "framework/angles.hpp"
#include "framework/time_scales.hpp"

using namespace tidesurf;

namespace {

constexpr double kStep = 600.0, kSpan = 3 * 3600.0;
const char* kPerigeeJd = "2462240.407091969";  // JPL CAD, orbit solution 220

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "tidesurf_ephem_" + name; }

HyperbolaOrbit tilted_orbit() {
  HyperbolaParams p;  // Apophis 2029, an arbitrary tilt so that all components are exercised
  p.inclination = deg_to_rad(30.0);
  p.node = deg_to_rad(45.0);
  p.arg_perigee = deg_to_rad(60.0);
  return HyperbolaOrbit(p);
}

TdbInstant perigee_ref() { return parse_epoch_instant(std::string("JD ") + kPerigeeJd + " TDB"); }

/// "2462240.xxxxxxxxxxxxxxx" for perigee + t (|t| < 0.4 day keeps the same integer day), with
/// 15 decimals so the text carries the time to ~1e-10 s.
std::string jd_text(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.15f", 0.407091969 + t / 86400.0);
  return std::string("2462240") + (buf + 1);  // drop the leading "0"
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

std::string horizons_header(const std::string& units, const std::string& labels) {
  return "*******************************************************************************\n"
         "Target body name: Earth (399)                     {source: test}\n"
         "Center body name: 99942 Apophis (2004 MN4)        {source: test}\n"
         "*******************************************************************************\n"
         "Output units    : " + units + "\n"
         "Output type     : GEOMETRIC cartesian states\n"
         "Reference frame : ICRF\n"
         "*******************************************************************************\n" +
         labels +
         "*******************************************************************************\n"
         "$$SOE\n";
}

/// Rows every kStep over +-kSpan, each written by `row(t, state)`.
std::string rows(const HyperbolaOrbit& orbit, const std::function<std::string(double, const StateVector&)>& row) {
  std::string s;
  for (double t = -kSpan; t <= kSpan + 1e-9; t += kStep) s += row(t, orbit.state(t));
  return s;
}

std::string e16(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%22.15E", x);
  return buf;
}

/// Max |r_table - r_orbit| (m) and |v_table - v_orbit| (m/s) on a 10 s grid over the span.
std::pair<double, double> max_error(const VectorTable& tab, const HyperbolaOrbit& orbit, double span = kSpan) {
  double er = 0, ev = 0;
  for (double t = -span; t <= span; t += 10.0) {
    const StateVector a = tab.state(t), b = orbit.state(t);
    er = std::max(er, (a.r - b.r).norm());
    ev = std::max(ev, (a.v - b.v).norm());
  }
  return {er, ev};
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const EphemerisError& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST(VectorTable, CsvInMetresReproducesHyperbola) {
  const HyperbolaOrbit orbit = tilted_orbit();
  const std::string path = temp_path("hyperbola_m.csv");
  write_file(path, "# sampled from HyperbolaOrbit every 10 min\nt_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps\n" +
                       rows(orbit, [](double t, const StateVector& s) {
                         char b[300];
                         std::snprintf(b, sizeof b, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t, s.r.x(),
                                       s.r.y(), s.r.z(), s.v.x(), s.v.y(), s.v.z());
                         return std::string(b);
                       }));
  const VectorTable tab = VectorTable::load(path, perigee_ref());
  EXPECT_EQ(tab.size(), 37u);
  EXPECT_EQ(tab.t_begin(), -kSpan);
  EXPECT_EQ(tab.t_end(), kSpan);
  const auto [er, ev] = max_error(tab, orbit);
  std::printf("[ measured ] hermite7, 10 min step, +-3 h: max position error %.3g m, velocity %.3g m/s\n", er, ev);
  // Brief: within 1 m. Degree-7 Hermite error ~ h^8 |r^(8)| / 8! ~ 2 mm here (measured 1.9 mm
  // with an independent Python check), so 1 cm also pins the scheme.
  EXPECT_LT(er, 1.0);
  EXPECT_LT(er, 0.01);
  EXPECT_LT(ev, 1e-5);
  // At the rows the interpolant returns the table values.
  const StateVector at = tab.state(1200.0), ref = orbit.state(1200.0);
  EXPECT_NEAR((at.r - ref.r).norm(), 0.0, 1e-7);
  EXPECT_NEAR((at.v - ref.v).norm(), 0.0, 1e-10);
}

TEST(VectorTable, CubicHermiteErrorIsTheMeasuredH4Level) {
  const HyperbolaOrbit orbit = tilted_orbit();
  auto sample = [&](double step) {
    std::vector<double> t;
    std::vector<Vec3> r, v;
    for (double x = -kSpan; x <= kSpan + 1e-9; x += step) {
      const StateVector s = orbit.state(x);
      t.push_back(x);
      r.push_back(s.r);
      v.push_back(s.v);
    }
    return VectorTable::from_samples(t, r, v, "samples", 0.0, TableInterpolation::cubic);
  };
  const double e10 = max_error(sample(600.0), orbit).first;
  const double e5 = max_error(sample(300.0), orbit).first;
  std::printf("[ measured ] cubic Hermite: max position error %.3g m at 10 min, %.3g m at 5 min\n", e10, e5);
  // Error bound h^4/384 |r''''| with |r''''| ~ 3e-8 m/s^4 near perigee: 10 m at 10 min; measured
  // 9.2 m (independent Python check). Halving the step divides it by 2^4 = 16.
  EXPECT_GT(e10, 5.0);
  EXPECT_LT(e10, 12.0);
  EXPECT_LT(e5, 1.0);
  EXPECT_NEAR(e10 / e5, 16.0, 1.5);
}

TEST(VectorTable, C1ContinuityAtRows) {
  const HyperbolaOrbit orbit = tilted_orbit();
  std::vector<double> t;
  std::vector<Vec3> r, v;
  for (double x = -kSpan; x <= kSpan + 1e-9; x += kStep) {
    t.push_back(x);
    r.push_back(orbit.state(x).r);
    v.push_back(orbit.state(x).v);
  }
  const VectorTable tab = VectorTable::from_samples(t, r, v, "samples", 0.0);
  for (double node : {-3000.0, 0.0, 4200.0}) {
    const double d = 1e-6;
    const StateVector lo = tab.state(node - d), hi = tab.state(node + d);
    // Across a row: position jump <= 2 d |v| = 1.5e-2 m, velocity jump <= 2 d |a| ~ 1e-6 m/s.
    EXPECT_NEAR((hi.r - lo.r).norm(), 2 * d * orbit.state(node).v.norm(), 1e-6);
    EXPECT_NEAR((hi.v - lo.v).norm(), 0.0, 1e-6);
  }
}

TEST(VectorTable, HorizonsMultiLineAndCsvLayoutsReproduceHyperbola) {
  const HyperbolaOrbit orbit = tilted_orbit();
  const std::string ml = temp_path("hyperbola_horizons.txt");
  write_file(ml, horizons_header("KM-S", "JDTDB\n   X     Y     Z\n   VX    VY    VZ\n") +
                     rows(orbit, [](double t, const StateVector& s) {
                       return jd_text(t) + " = A.D. 2029-Apr-13 00:00:00.0000 TDB [del_T=     69.18 s]\n" +
                              " X =" + e16(s.r.x() / 1e3) + " Y =" + e16(s.r.y() / 1e3) + " Z =" + e16(s.r.z() / 1e3) +
                              "\n VX=" + e16(s.v.x() / 1e3) + " VY=" + e16(s.v.y() / 1e3) + " VZ=" + e16(s.v.z() / 1e3) +
                              "\n LT=" + e16(0.1) + " RG=" + e16(s.r.norm() / 1e3) + " RR=" + e16(0.0) + "\n";
                     }) +
                     "$$EOE\n");
  const VectorTable a = VectorTable::load(ml, perigee_ref());
  EXPECT_EQ(a.description(), "Horizons multi-line, KM-S, JDTDB, 37 rows");
  EXPECT_EQ(a.target_name(), "Earth (399)");
  EXPECT_EQ(a.center_name(), "99942 Apophis (2004 MN4)");
  // 16 printed digits of ~8e4 km (1e-8 m) and the 15-decimal JD (~1e-10 s) add nothing visible.
  EXPECT_LT(max_error(a, orbit).first, 0.01);

  const std::string csv = temp_path("hyperbola_horizons_csv.txt");
  write_file(csv, horizons_header("KM-S",
                                  "            JDTDB,            Calendar Date (TDB),                      X,"
                                  "                      Y,                      Z,                     VX,"
                                  "                     VY,                     VZ,\n") +
                      rows(orbit, [](double t, const StateVector& s) {
                        return jd_text(t) + ", A.D. 2029-Apr-13 00:00:00.0000, " + e16(s.r.x() / 1e3) + ", " +
                               e16(s.r.y() / 1e3) + ", " + e16(s.r.z() / 1e3) + ", " + e16(s.v.x() / 1e3) + ", " +
                               e16(s.v.y() / 1e3) + ", " + e16(s.v.z() / 1e3) + ",\n";
                      }) +
                      "$$EOE\n");
  const VectorTable b = VectorTable::load(csv, perigee_ref());
  EXPECT_EQ(b.description(), "Horizons CSV, KM-S, JDTDB, 37 rows");
  EXPECT_LT(max_error(b, orbit).first, 0.01);
}

TEST(VectorTable, AuPerDayUnitsAndNegation) {
  const HyperbolaOrbit orbit = tilted_orbit();
  // Horizons default for target Apophis, centre Earth: the asteroid relative to Earth, i.e. the
  // negative of our vector; in au and au/day.
  const std::string path = temp_path("hyperbola_au.txt");
  const double au = constants::au, aud = constants::au / 86400.0;
  write_file(path, horizons_header("AU-D", "JDTDB\n   X     Y     Z\n   VX    VY    VZ\n") +
                       rows(orbit, [&](double t, const StateVector& s) {
                         return jd_text(t) + " = A.D. 2029-Apr-13 00:00:00.0000 TDB\n" + " X =" + e16(-s.r.x() / au) +
                                " Y =" + e16(-s.r.y() / au) + " Z =" + e16(-s.r.z() / au) + "\n VX=" +
                                e16(-s.v.x() / aud) + " VY=" + e16(-s.v.y() / aud) + " VZ=" + e16(-s.v.z() / aud) + "\n";
                       }) +
                       "$$EOE\n");
  VectorTableOptions opt;
  opt.negate = true;
  const VectorTable tab = VectorTable::load(path, perigee_ref(), opt);
  EXPECT_EQ(tab.description(), "Horizons multi-line, AU-D, JDTDB, 37 rows, negated");
  EXPECT_LT(max_error(tab, orbit).first, 0.01);
}

TEST(VectorTable, JulianDateCsvInKilometres) {
  const HyperbolaOrbit orbit = tilted_orbit();
  const std::string path = temp_path("hyperbola_jd.csv");
  write_file(path, "jd_tdb,x_km,y_km,z_km,vx_kmps,vy_kmps,vz_kmps,comment\n" +
                       rows(orbit, [](double t, const StateVector& s) {
                         char b[300];
                         std::snprintf(b, sizeof b, ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,ok\n", s.r.x() / 1e3,
                                       s.r.y() / 1e3, s.r.z() / 1e3, s.v.x() / 1e3, s.v.y() / 1e3, s.v.z() / 1e3);
                         return jd_text(t) + b;
                       }));
  const VectorTable tab = VectorTable::load(path, perigee_ref());
  EXPECT_NEAR(tab.t_begin(), -kSpan, 1e-6);
  EXPECT_LT(max_error(tab, orbit, kSpan - 1e-3).first, 0.01);
}

TEST(VectorTable, SyntheticHorizonsFixtureMatchesHyperbola) {
  // tests/data/ephemeris/apophis_2029_synthetic_horizons.txt: written by an independent Python
  // bisection solver (see the README there) with the same tilt as tilted_orbit().
  const std::string path = std::string(TIDESURF_TEST_DATA) + "/ephemeris/apophis_2029_synthetic_horizons.txt";
  const VectorTable tab = VectorTable::load(path, perigee_ref());
  EXPECT_EQ(tab.size(), 37u);
  EXPECT_EQ(tab.description(), "Horizons multi-line, KM-S, JDTDB, 37 rows");
  EXPECT_EQ(tab.center_name(), "99942 Apophis (synthetic)");
  // Printed JDs are rounded to 9 decimals (+-43 us) and the states sampled at those instants.
  EXPECT_NEAR(tab.t_begin(), -kSpan, 5e-5);
  EXPECT_NEAR(tab.t_end(), kSpan, 5e-5);
  const HyperbolaOrbit orbit = tilted_orbit();
  // Rows: C++ universal variables vs Python bisection (~1e-15 relative of 8e7 m), 16 printed
  // digits (1e-8 m), row times exact to ~1e-12 s: agreement to 1e-5 m.
  for (double t : tab.times()) EXPECT_NEAR((tab.state(t).r - orbit.state(t).r).norm(), 0.0, 1e-5) << t;
  // With the reference epoch as a plain double (rounded by up to 6e-8 s): <= 0.45 mm.
  const VectorTable coarse = VectorTable::load(path, perigee_ref().j2000_s());
  for (double t : coarse.times()) EXPECT_NEAR((coarse.state(t).r - orbit.state(t).r).norm(), 0.0, 1e-3) << t;
  const auto [er, ev] = max_error(tab, orbit, kSpan - 1e-3);
  std::printf("[ measured ] synthetic Horizons fixture vs hyperbola: %.3g m, %.3g m/s\n", er, ev);
  EXPECT_LT(er, 1.0);
  EXPECT_LT(er, 0.01);
}

TEST(VectorTable, OutsideTheSpanThrowsNamingFileTimeAndSpan) {
  const std::string path = std::string(TIDESURF_TEST_DATA) + "/ephemeris/apophis_2029_synthetic_horizons.txt";
  const VectorTable tab = VectorTable::load(path, perigee_ref());
  const std::string msg = error_of([&] { tab.state(12000.0); });
  EXPECT_NE(msg.find("ephemeris table '" + path + "'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("t = 12000 s from the reference epoch (2029-04-14T01:06:12.746 TDB)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("is outside the table span [-10800"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(2029-04-13T18:46:12.746 TDB to 2029-04-14T00:46:12.746 TDB)"), std::string::npos) << msg;
  EXPECT_THROW(tab.state(-10801.0), EphemerisRangeError);
  EXPECT_THROW(tab.state(std::nan("")), EphemerisRangeError);
  EXPECT_NO_THROW(tab.state(tab.t_end()));
  EXPECT_NO_THROW(tab.state(tab.t_begin()));
}

TEST(VectorTable, MalformedFilesNameTheLine) {
  const std::string hdr = "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps\n";
  auto load_text = [&](const std::string& name, const std::string& text) {
    const std::string p = temp_path(name);
    write_file(p, text);
    return error_of([&] { VectorTable::load(p, 0.0); });
  };
  const std::string p1 = temp_path("bad_number.csv");
  EXPECT_EQ(load_text("bad_number.csv", hdr + "0,1,2,3,4,5,6\n60,1,2,abc,4,5,6\n"),
            "ephemeris table '" + p1 + "', line 3: z_m 'abc' is not a number");
  const std::string p2 = temp_path("bad_order.csv");
  EXPECT_EQ(load_text("bad_order.csv", hdr + "0,1,2,3,4,5,6\n# comment\n0,1,2,3,4,5,6\n"),
            "ephemeris table '" + p2 + "', line 4: time 0 s (from the reference epoch) is not after the previous "
            "row's 0 s (line 2); rows must have strictly increasing times");
  EXPECT_NE(load_text("bad_fields.csv", hdr + "0,1,2,3,4,5\n").find("line 2: row has 6 fields, the header names 7"),
            std::string::npos);
  EXPECT_NE(load_text("bad_unit.csv", "t_s,x_ft,y_m,z_m,vx_mps,vy_mps,vz_mps\n0,1,2,3,4,5,6\n")
                .find("line 1: column 'x_ft' has no valid unit; valid columns:"),
            std::string::npos);
  EXPECT_NE(load_text("no_vz.csv", "t_s,x_m,y_m,z_m,vx_mps,vy_mps\n").find("line 1: no vz column"), std::string::npos);
  EXPECT_NE(load_text("one_row.csv", hdr + "0,1,2,3,4,5,6\n").find("has 1 row(s); interpolation needs at least 2"),
            std::string::npos);
  EXPECT_NE(load_text("empty.csv", "").find("the file is empty"), std::string::npos);

  const std::string labels = "JDTDB\n   X     Y     Z\n   VX    VY    VZ\n";
  const std::string rec = "2462240.000000000 = A.D. 2029-Apr-12 12:00:00.0000 TDB\n"
                          " X = 1.0E+04 Y =-2.0E+04 Z = 3.0E+03\n VX= 1.0E+00 VY=-2.0E+00 VZ= 3.0E-01\n";
  const std::string rec2 = "2462240.100000000 = A.D. 2029-Apr-12 14:24:00.0000 TDB\n"
                           " X = 1.1E+04 Y =-2.1E+04 Z = 3.1E+03\n VX= 1.1E+00 VY=-2.1E+00 VZ= 3.1E-01\n";
  // Header: 12 lines before $$SOE, so $$SOE is line 13 and the first record starts on line 14.
  EXPECT_NE(load_text("no_eoe.txt", horizons_header("KM-S", labels) + rec).find("line 13: $$SOE has no matching $$EOE"),
            std::string::npos);
  EXPECT_NE(load_text("bad_units.txt", horizons_header("FT-S", labels) + rec + rec2 + "$$EOE\n")
                .find("line 5: output units 'FT-S' are not supported (valid: KM-S, KM-D, AU-D)"),
            std::string::npos);
  const std::string missing_vz = "2462240.000000000 = A.D. 2029-Apr-12 12:00:00.0000 TDB\n"
                                 " X = 1.0E+04 Y =-2.0E+04 Z = 3.0E+03\n VX= 1.0E+00 VY=-2.0E+00\n";
  EXPECT_NE(load_text("missing_vz.txt", horizons_header("KM-S", labels) + missing_vz + rec2 + "$$EOE\n")
                .find("line 14: the record of this epoch has no VZ value"),
            std::string::npos);
  const std::string bad_value = "2462240.000000000 = A.D. 2029-Apr-12 12:00:00.0000 TDB\n"
                                " X = 1.0E+04 Y =-2.0X+04 Z = 3.0E+03\n VX= 1.0E+00 VY=-2.0E+00 VZ= 3.0E-01\n";
  EXPECT_NE(load_text("bad_value.txt", horizons_header("KM-S", labels) + bad_value + rec2 + "$$EOE\n").find("line 15: Y '-2.0X+04' is not a number"),
            std::string::npos);
  EXPECT_NE(load_text("backwards.txt", horizons_header("KM-S", labels) + rec2 + rec + "$$EOE\n")
                .find("line 17: time"),
            std::string::npos);
  EXPECT_NE(load_text("no_label.txt", horizons_header("KM-S", "") + rec + rec2 + "$$EOE\n")
                .find("no time column label (JDTDB, JDCT, JDTT or JDUT)"),
            std::string::npos);
  EXPECT_NE(load_text("api.json", "{\"result\":\"...\\n$$SOE\\n2462240.5 = ...\\n$$EOE\\n\"}\n")
                .find("line 1: '$$SOE' is not on a line of its own (Horizons API JSON?)"),
            std::string::npos);
  EXPECT_THROW(VectorTable::load(temp_path("does_not_exist.csv"), 0.0), EphemerisError);
}

TEST(VectorTable, FromSamplesValidates) {
  EXPECT_THROW(VectorTable::from_samples({0.0, 0.0}, {Vec3::Zero(), Vec3::Zero()}, {Vec3::Zero(), Vec3::Zero()}, "s", 0.0),
               EphemerisError);
  EXPECT_THROW(VectorTable::from_samples({0.0}, {Vec3::Zero()}, {Vec3::Zero()}, "s", 0.0), EphemerisError);
  // Two rows: hermite7 falls back to the cubic through both; a straight line is reproduced.
  const VectorTable line = VectorTable::from_samples({0.0, 10.0}, {Vec3(0, 0, 0), Vec3(10, 20, 30)},
                                                     {Vec3(1, 2, 3), Vec3(1, 2, 3)}, "line", 0.0);
  EXPECT_NEAR((line.state(3.0).r - Vec3(3, 6, 9)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((line.state(7.0).v - Vec3(1, 2, 3)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(line.state(7.0).a.norm(), 0.0, 1e-14);
}

TEST(VectorTable, HorizonsUtcLabelAndKmPerDay) {
  // JDUT rows are UTC Julian dates: converted to TDB with the leap-second table (69.184 s +
  // TDB - TT after 2017); KM-D velocities are km per day.
  const std::string path = temp_path("utc_kmd.txt");
  write_file(path, horizons_header("KM-D", "JDUT\n   X     Y     Z\n   VX    VY    VZ\n") +
                       "2462240.500000000 = A.D. 2029-Apr-14 00:00:00.0000 UT\n"
                       " X = 1.0E+04 Y = 0.0E+00 Z = 0.0E+00\n VX= 8.64E+04 VY= 0.0E+00 VZ= 0.0E+00\n"
                       "2462240.600000000 = A.D. 2029-Apr-14 02:24:00.0000 UT\n"
                       " X = 1.864E+04 Y = 0.0E+00 Z = 0.0E+00\n VX= 8.64E+04 VY= 0.0E+00 VZ= 0.0E+00\n"
                       "$$EOE\n");
  const TdbInstant ref = parse_epoch_instant("2029-04-14T00:00:00 TDB");
  const VectorTable tab = VectorTable::load(path, ref);
  EXPECT_EQ(tab.description(), "Horizons multi-line, KM-D, JDUT, 2 rows");
  // TDB - TT changes by ~5e-11 s per s here, so each row gets its own periodic term (evaluated
  // at TT or TDB: 69 s apart, 4e-9 s of difference in the term).
  const double offset = 69.184 + tdb_minus_tt(ref.j2000_s());
  const double offset_end = 69.184 + tdb_minus_tt(ref.j2000_s() + 8640.0);
  EXPECT_NEAR(tab.t_begin(), offset, 1e-8);
  EXPECT_NEAR(tab.t_end(), offset_end + 8640.0, 1e-8);
  // 8.64e4 km/day = 1 km/s; 8640 s at 1 km/s = 8640 km: the straight line is reproduced, up to
  // the 5e-7 s stretch of the TDB span (0.5 mm, 6e-11 relative in speed).
  const StateVector s = tab.state(offset + 4320.0);
  EXPECT_NEAR(s.r.x(), 1.432e7, 1e-3);
  EXPECT_NEAR(s.v.x(), 1000.0, 1e-6);
}
