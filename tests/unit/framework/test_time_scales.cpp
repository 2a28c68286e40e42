// Epoch parsing and time scales: J2000 definition, the Apophis perigee epoch, TT/TAI/UTC
// offsets, leap seconds, formatting, and the error messages for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "framework/angles.hpp"
#include "framework/time_scales.hpp"

using namespace tidesurf;

namespace {
std::string message_of(const std::string& text) {
  try {
    parse_epoch(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}
}  // namespace

TEST(TimeScales, J2000IsZero) {
  EXPECT_EQ(parse_epoch("2000-01-01T12:00:00 TDB"), 0.0);
  EXPECT_EQ(parse_epoch("JD 2451545.0 TDB"), 0.0);
  EXPECT_EQ(parse_epoch("JD2451545 TDB"), 0.0);
  EXPECT_EQ(parse_epoch("MJD 51544.5 TDB"), 0.0);
  EXPECT_EQ(parse_epoch("2000-01-02 00:00 TDB"), 43200.0);
  EXPECT_EQ(parse_epoch("1999-12-31T12:00:00 TDB"), -86400.0);
  EXPECT_EQ(format_epoch_tdb(0.0), "2000-01-01T12:00:00.000 TDB");
  EXPECT_EQ(j2000_s_to_julian_date(0.0), 2451545.0);
}

TEST(TimeScales, ApophisPerigeeEpoch) {
  // JPL close-approach data: JD 2462240.407091969 TDB, quoted as "2029-04-13 21:46:12.7 TDB".
  // 0.407091969 d = 35172.7461216 s = 9 h 46 min 12.746 s after noon: the JD is 21:46:12.746, and
  // the calendar string is that value rounded to 0.1 s (46 ms away), not equal to it to 1 ms.
  const double jd = parse_epoch("JD 2462240.407091969 TDB");
  EXPECT_NEAR(jd - parse_epoch("2029-04-13T21:46:12.746 TDB"), 0.0, 1e-3);
  EXPECT_NEAR(jd - parse_epoch("2029-04-13 21:46:12.7461216 TDB"), 0.0, 1e-6);
  EXPECT_NEAR(jd - parse_epoch("2029-04-13 21:46:12.7 TDB"), 0.0461216, 1e-6);
  EXPECT_LT(std::abs(jd - parse_epoch("2029-04-13 21:46:12.7 TDB")), 0.05);  // printed precision
  EXPECT_EQ(format_epoch_tdb(jd), "2029-04-13T21:46:12.746 TDB");
  // Exact integer-day arithmetic: (2462240 - 2451545) d + 35172.7461216 s.
  EXPECT_NEAR(jd, 10695.0 * 86400.0 + 35172.7461216, 2e-7);
  // Same instant in other spellings.
  EXPECT_EQ(parse_epoch("2029-Apr-13 21:46:12.7461216 TDB"), parse_epoch("2029-04-13T21:46:12.7461216 TDB"));
  EXPECT_EQ(parse_epoch("A.D. 2029-Apr-13 21:46:12.7461216 TDB"), parse_epoch("2029-04-13 21:46:12.7461216 tdb"));
  EXPECT_NEAR(parse_epoch("MJD 62239.907091969 TDB"), jd, 1e-6);
  // The double-JD overload: limited by the double's ~40 us resolution in 2029.
  EXPECT_NEAR(julian_date_to_j2000_s(2462240.407091969), jd, 1e-4);
  // Round trip through the instant form keeps ~1e-11 s for nearby differences.
  const TdbInstant i = julian_date_instant("2462240.407091969", TimeScale::TDB);
  EXPECT_NEAR(i.seconds_since(jd), 0.0, 1e-7);
}

TEST(TimeScales, TerrestrialTimeAndTai) {
  // TDB - TT (ERFA eraDtdb, geocentre): periodic, about 1.66 ms; 1.6217 ms at the perigee.
  const double tdb = parse_epoch("2029-04-13T21:46:12.746 TDB");
  const double tt = parse_epoch("2029-04-13T21:46:12.746 TT");
  // Both are doubles near 9.2e8 s (ulp 1.2e-7 s): 2.5e-7 s is two ulp.
  EXPECT_NEAR(tt - tdb, tdb_minus_tt(tdb), 2.5e-7);
  EXPECT_NEAR(tdb_minus_tt(tdb), 1.6217e-3, 0.0001e-3);
  double peak = 0;
  for (double t = 0; t < 366.0 * 86400.0; t += 3600.0) peak = std::max(peak, std::abs(tdb_minus_tt(t)));
  EXPECT_NEAR(peak, 1.6427e-3, 0.0001e-3);  // in 2000; below 1.7 ms in any year
  // TT = TAI + 32.184 s exactly.
  EXPECT_NEAR(parse_epoch("2029-04-13T21:45:40.562 TAI") - parse_epoch("2029-04-13T21:46:12.746 TT"), 0.0, 2.5e-7);
}

TEST(TimeScales, UtcWithLeapSeconds) {
  // After 2017-01-01: TAI - UTC = 37 s, TT - UTC = 69.184 s (data README: perigee about
  // 21:45:03.6 UTC). TDB = UTC + 69.184 s + 1.64 ms at this date.
  const double tdb = parse_epoch("2029-04-13T21:46:12.746 TDB");
  const double utc = parse_epoch("2029-04-13T21:45:03.560 UTC");
  EXPECT_NEAR(utc - tdb, 0.0, 1e-3);
  EXPECT_EQ(parse_epoch("2029-04-13T21:45:03.560Z"), utc);
  EXPECT_EQ(tai_minus_utc(2029, 4, 13), 37.0);
  EXPECT_EQ(tai_minus_utc(2016, 12, 31), 36.0);
  EXPECT_EQ(tai_minus_utc(1972, 1, 1), 10.0);
  EXPECT_EQ(tai_minus_utc(1999, 1, 1), 32.0);
  // The leap second at the end of 2016: 23:59:60 exists, and the minute lasts 61 s.
  const double a = parse_epoch("2016-12-31T23:59:59 UTC");
  const double b = parse_epoch("2016-12-31T23:59:60 UTC");
  const double c = parse_epoch("2017-01-01T00:00:00 UTC");
  EXPECT_NEAR(b - a, 1.0, 1e-9);
  EXPECT_NEAR(c - a, 2.0, 1e-9);
  EXPECT_NE(message_of("2016-12-30T23:59:60 UTC").find("seconds '60' are not below 60"), std::string::npos);
  // JD in UTC uses the same table.
  EXPECT_NEAR(parse_epoch("JD 2462240.5 UTC") - parse_epoch("2029-04-14T00:00:00 UTC"), 0.0, 1e-6);
  EXPECT_NE(message_of("1970-01-01T00:00:00 UTC").find("UTC before 1972-01-01"), std::string::npos);
}

TEST(TimeScales, FormatRoundTrip) {
  for (const char* s : {"2029-04-13T21:46:12.746 TDB", "1999-02-28T00:00:00.000 TDB", "2024-02-29T23:59:59.999 TDB",
                        "2100-12-31T00:00:01.500 TDB"})
    EXPECT_EQ(format_epoch_tdb(parse_epoch(s)), s);
  EXPECT_EQ(format_epoch_tdb(parse_epoch("2029-04-13T23:59:59.9996 TDB")), "2029-04-14T00:00:00.000 TDB");
  EXPECT_EQ(format_epoch_tdb(parse_epoch("2029-04-13T21:46:12.746 TDB"), 0), "2029-04-13T21:46:13 TDB");
}

TEST(TimeScales, BadEpochsAreRejectedWithTheValidForms) {
  const std::string m = message_of("2029-04-13T21:46:12.7");
  EXPECT_EQ(m.rfind("cannot read epoch '2029-04-13T21:46:12.7': it does not end with a time scale; valid forms: "
                    "'2029-04-13T21:46:12.746 TDB'",
                    0),
            0u)
      << m;
  EXPECT_NE(m.find("the time scale (TDB, TT, TAI or UTC) is required"), std::string::npos);
  EXPECT_NE(message_of("2029-13-01 TDB").find("month '13' is not 1-12 or Jan-Dec"), std::string::npos);
  EXPECT_NE(message_of("2029-02-29T00:00 TDB").find("day 29 does not exist in 2029-2"), std::string::npos);
  EXPECT_NE(message_of("2028-02-30 TDB").find("day 30 does not exist"), std::string::npos);
  EXPECT_EQ(message_of("2028-02-29 TDB"), "(accepted)");
  EXPECT_NE(message_of("2029-04-13T24:00 TDB").find("hour > 23"), std::string::npos);
  EXPECT_NE(message_of("2029-04-13T21:46:60 TDB").find("are not below 60"), std::string::npos);
  EXPECT_NE(message_of("2029-04-13T21:46:12.7 UT").find("time scale 'UT' is not supported"), std::string::npos);
  EXPECT_NE(message_of("JD 24622x0.4 TDB").find("is not a Julian date"), std::string::npos);
  EXPECT_NE(message_of("JD TDB").find("expected one number after JD/MJD"), std::string::npos);
  EXPECT_NE(message_of("").find("it is empty"), std::string::npos);
  EXPECT_NE(message_of("TDB").find("there is no date"), std::string::npos);
  EXPECT_NE(message_of("yesterday at noon TDB").find("too many words"), std::string::npos);
  EXPECT_NE(message_of("29-04-13 TDB").find("year '29' is not 4 digits"), std::string::npos);
  EXPECT_NE(message_of("2029-04-13T21h46 TDB").find("is not hh:mm[:ss.sss]"), std::string::npos);
  EXPECT_THROW(julian_date_to_j2000_s(NAN), std::invalid_argument);
}

namespace {
// Seconds from b to a, from the instants' whole days and seconds (no rounding to one double).
double seconds_between(const std::string& a, const std::string& b) {
  const TdbInstant x = parse_epoch_instant(a), y = parse_epoch_instant(b);
  return static_cast<double>(x.day - y.day) * 86400.0 + (x.sec - y.sec);
}
}  // namespace

// Values astropy documents, converted here through ERFA as astropy does. Source: astropy's
// astropy/time/tests/test_basic.py, TestBasic.test_transforms_no_location (the SOFA "Time
// Scale and Calendar Tools" cookbook example, sofa_ts_c.pdf, at the geocentre):
// UTC 2006-01-15 21:24:37.5 = TAI 21:25:10.5000000 = TT 21:25:42.6840000
// = TDB 21:25:42.6843725 (printed to 1e-7 s).
TEST(TimeScales, AstropyDocumentedTransforms) {
  const std::string utc = "2006-01-15T21:24:37.5 UTC";
  EXPECT_NEAR(seconds_between(utc, "2006-01-15T21:25:10.5 TAI"), 0.0, 1e-9);
  EXPECT_NEAR(seconds_between(utc, "2006-01-15T21:25:42.684 TT"), 0.0, 1e-9);
  EXPECT_NEAR(seconds_between(utc, "2006-01-15T21:25:42.6843725 TDB"), 0.0, 0.6e-7);
  EXPECT_EQ(tai_minus_utc(2006, 1, 15), 33.0);
  // astropy's test_utc_leap_sec: 2012-06-30 ends with 23:59:60, so from 23:59:59 to the next
  // midnight is 2 s; a 61st second on another day is refused (astropy rolls it over, with a
  // warning; an epoch here must exist).
  EXPECT_NEAR(seconds_between("2012-07-01T00:00:00 UTC", "2012-06-30T23:59:59 UTC"), 2.0, 1e-9);
  EXPECT_NEAR(seconds_between("2012-06-30T23:59:60.999 UTC", "2012-06-30T23:59:59.9 UTC"), 1.099, 1e-9);
  EXPECT_NE(message_of("2012-06-01T23:59:60 UTC").find("are not below 60"), std::string::npos);
  EXPECT_EQ(tai_minus_utc(2012, 6, 30), 34.0);
  EXPECT_EQ(tai_minus_utc(2012, 7, 1), 35.0);
}

// Against the present results: the series tidesurf used before ERFA (USNO Circular 179 eq. 2.6,
// two terms) stated "good to a few tens of us"; eraDtdb, with the planetary terms, departs from
// it by at most 36.1 us over 1990-2050 (sampled hourly in a throwaway program; the test samples
// every 25 h), by -10.9 us at the 2029 perigee. Epochs given
// in TDB (every scenario's) do not pass through it and are unchanged to the bit.
TEST(TimeScales, ErfaAgainstThePreviousSeries) {
  auto usno = [&](double t) {
    const double g = deg_to_rad(357.53 + 0.98560028 * (t / 86400.0));
    return 0.001657 * std::sin(g) + 0.000014 * std::sin(2.0 * g);
  };
  double worst = 0;
  for (double t = -10 * 365.25 * 86400.0; t <= 50 * 365.25 * 86400.0; t += 86400.0 + 3600.0)  // daily, drifting
    worst = std::max(worst, std::abs(tdb_minus_tt(t) - usno(t)));
  EXPECT_GT(worst, 20e-6);  // the planetary terms are there
  EXPECT_LT(worst, 40e-6);
  const double perigee = parse_epoch("2029-04-13T21:46:12.746 TDB");
  EXPECT_NEAR(tdb_minus_tt(perigee) - usno(perigee), -10.9e-6, 0.1e-6);
  // TDB input is the instant itself; the calendar (now eraCal2jd / eraJd2cal) is unchanged.
  EXPECT_NEAR(perigee, 10695.0 * 86400.0 + 35172.746, 2.5e-7);
  EXPECT_EQ(format_epoch_tdb(perigee, 6), "2029-04-13T21:46:12.746000 TDB");
  EXPECT_EQ(parse_epoch("1600-03-01T12:00:00 TDB"), -146037.0 * 86400.0);  // Python's date arithmetic
  // UTC at the perigee: TT - UTC = 69.184 s (ERFA's table ends with 37 s from 2017).
  EXPECT_NEAR(seconds_between("2029-04-13T21:45:03.560 UTC", "2029-04-13T21:46:12.744 TT"), 0.0, 1e-9);
}
