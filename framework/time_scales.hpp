// Epochs and time scales (scenario epochs, ephemeris tables).
//
// Every instant inside tidesurf is "seconds past J2000 TDB" (J2000 = JD 2451545.0 TDB =
// 2000-01-01 12:00:00 TDB). A plain double holds that to about 1e-7 s in 2029, which is
// 1 mm along a 7.4 km/s track; `TdbInstant` keeps whole days and seconds apart so that
// differences between nearby epochs (table rows minus the perigee epoch) stay exact to ~1e-11 s.
//
// Accepted scales: TDB, TT, TAI, UTC. The conversions and the calendar are ERFA's (liberfa,
// the IAU SOFA routines that astropy uses):
//  - TT -> TDB: TDB - TT by eraDtdb (Fairhead & Bretagnon 1990 series) at the geocentre; the
//    periodic term is about 1.66 ms (1.62 ms at the 2029 perigee). Observer terms (up to 2 us
//    on the Earth's surface) are left out: the epochs here are geocentric or barycentric.
//  - TAI -> TT: TT = TAI + 32.184 s exactly (ERFA_TTMTAI).
//  - UTC -> TAI: eraDat's leap-second table (ERFA 2.0.0: 10 s from 1972-01-01 to 37 s from
//    2017-01-01). Later dates assume no further leap second, so TT - UTC = 69.184 s in 2029; if
//    IERS announces one before 2029 the UTC conversion of 2029 epochs is off by 1 s until
//    liberfa is updated (TDB and TT input are unaffected). UTC before 1972 is rejected.
//  - Calendar: proleptic Gregorian by eraCal2jd / eraJd2cal.
#pragma once

#include <string>

namespace tidesurf {

enum class TimeScale { TDB, TT, TAI, UTC };

/// "TDB", "TT", "TAI", "UTC".
const char* to_string(TimeScale scale);

/// JD of J2000 (TDB).
inline constexpr double kJ2000JulianDate = 2451545.0;

/// An instant as whole days plus seconds, both past J2000 TDB: t = day * 86400 + sec.
struct TdbInstant {
  long long day = 0;
  double sec = 0.0;
  /// Seconds past J2000 TDB as one double (~1e-7 s resolution in 2029).
  double j2000_s() const { return static_cast<double>(day) * 86400.0 + sec; }
  /// Seconds from `ref_j2000_s` to this instant, without first rounding this instant to a double.
  double seconds_since(double ref_j2000_s) const {
    return (static_cast<double>(day) * 86400.0 - ref_j2000_s) + sec;
  }
};

/// Parse an epoch into seconds past J2000 TDB. Accepted forms (SCALE = TDB, TT, TAI or UTC,
/// required; a trailing 'Z' means UTC):
///   2029-04-13T21:46:12.746 TDB     2029-04-13 21:46:12.746 TDB     2029-Apr-13 21:46 TT
///   JD 2462240.407091969 TDB        MJD 62240.0 TT                  2029-04-13T21:45:03.56Z
/// Throws std::invalid_argument naming the text and listing the valid forms.
double parse_epoch(const std::string& text);

/// As parse_epoch, keeping full precision.
TdbInstant parse_epoch_instant(const std::string& text);

/// A Julian date given as decimal text (e.g. "2462240.407091969"; integer and fraction are
/// converted separately, so no digit is lost) in `scale`, as a TDB instant.
/// Throws std::invalid_argument if the text is not a plain decimal number.
TdbInstant julian_date_instant(const std::string& jd_text, TimeScale scale);

/// Julian date (double) in `scale` -> seconds past J2000 TDB (resolution of the double JD:
/// ~40 us in 2029; prefer julian_date_instant for text input).
double julian_date_to_j2000_s(double jd, TimeScale scale = TimeScale::TDB);

/// Seconds past J2000 TDB -> Julian date TDB.
double j2000_s_to_julian_date(double t_j2000_s);

/// Seconds past J2000 TDB -> "YYYY-MM-DDThh:mm:ss.sss TDB" (`decimals` digits of seconds, 0-9).
std::string format_epoch_tdb(double t_j2000_s, int decimals = 3);

/// TDB - TT in seconds at an instant given as seconds past J2000 (TT or TDB: the difference
/// changes the result by < 1e-12 s).
double tdb_minus_tt(double t_j2000_s);

/// TAI - UTC in seconds on the UTC calendar date (ERFA's eraDat: 10 s in 1972 ... 37 s from
/// 2017). Throws std::invalid_argument before 1972-01-01 or for a date that does not exist.
double tai_minus_utc(int year, int month, int day);

}  // namespace tidesurf
