#include "framework/time_scales.hpp"

#include <erfa.h>
#include <erfam.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace tidesurf {
namespace {

constexpr double kDay = 86400.0;
constexpr double kTTminusTAI = ERFA_TTMTAI;  // 32.184 s exactly
/// days_from_civil(2000, 1, 1): the J2000 calendar day counted from 1970-01-01.
constexpr long long kJ2000CivilDay = 10957;
constexpr long long kJ2000JulianDay = 2451545;
/// MJD of 1970-01-01, the zero of the civil day count.
constexpr long long kCivilZeroMjd = 40587;

const char* kValidForms =
    "valid forms: '2029-04-13T21:46:12.746 TDB', '2029-04-13 21:46:12.746 TDB', "
    "'2029-Apr-13 21:46 TT', 'JD 2462240.407091969 TDB', 'MJD 62240.0 TT', "
    "'2029-04-13T21:45:03.56Z' (UTC); the time scale (TDB, TT, TAI or UTC) is required";

[[noreturn]] void fail(const std::string& text, const std::string& why) {
  throw std::invalid_argument("cannot read epoch '" + text + "': " + why + "; " + kValidForms);
}

// Proleptic Gregorian calendar <-> day count from 1970-01-01, by ERFA (eraCal2jd, eraJd2cal:
// whole days, exact in double, for years from -4799; the parser takes 4-digit years).
// False when the date does not exist (month not 1-12, day not in the month).
bool days_from_civil(long long y, unsigned m, unsigned d, long long& days) {
  double mjd0 = 0, mjd = 0;
  if (eraCal2jd(static_cast<int>(y), static_cast<int>(m), static_cast<int>(d), &mjd0, &mjd) != 0) return false;
  days = static_cast<long long>(mjd) - kCivilZeroMjd;
  return true;
}

void civil_from_days(long long z, long long& y, unsigned& m, unsigned& d) {
  int iy = 0, im = 0, id = 0;
  double fd = 0;
  // Noon of the day: the JD's fraction stays clear of the day boundary.
  if (eraJd2cal(ERFA_DJM0 + static_cast<double>(z + kCivilZeroMjd), 0.5, &iy, &im, &id, &fd) != 0)
    throw std::invalid_argument("day " + std::to_string(z) + " from 1970-01-01 is outside ERFA's calendar range");
  y = iy;
  m = static_cast<unsigned>(im);
  d = static_cast<unsigned>(id);
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> split_ws(const std::string& s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    std::size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

/// Non-negative decimal "ddd" or "ddd.ddd" -> value; false if not of that form.
bool parse_unsigned_decimal(const std::string& s, double& value) {
  const auto dot = s.find('.');
  const std::string ip = s.substr(0, dot);
  const std::string fp = dot == std::string::npos ? "" : s.substr(dot + 1);
  if (!all_digits(ip) || (dot != std::string::npos && !fp.empty() && !all_digits(fp))) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), value);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

/// Apply the scale conversion to TDB. For UTC, (y, m, d) is the UTC calendar date.
TdbInstant to_tdb(TdbInstant t, TimeScale scale, long long y, unsigned m, unsigned d) {
  switch (scale) {
    case TimeScale::TDB:
      return t;
    case TimeScale::UTC:
      t.sec += tai_minus_utc(static_cast<int>(y), static_cast<int>(m), static_cast<int>(d));
      [[fallthrough]];
    case TimeScale::TAI:
      t.sec += kTTminusTAI;
      [[fallthrough]];
    case TimeScale::TT:
      t.sec += tdb_minus_tt(t.j2000_s());
      return t;
  }
  return t;
}

/// UTC calendar date of a J2000-relative instant given as (day, sec) in UTC.
void utc_date(const TdbInstant& t, long long& y, unsigned& m, unsigned& d) {
  // Seconds since 2000-01-01 00:00 = day*86400 + sec + 43200.
  const long long civil = kJ2000CivilDay + t.day + static_cast<long long>(std::floor((t.sec + 43200.0) / kDay));
  civil_from_days(civil, y, m, d);
}

bool parse_scale(const std::string& token, TimeScale& scale) {
  const std::string u = upper(token);
  if (u == "TDB") scale = TimeScale::TDB;
  else if (u == "TT") scale = TimeScale::TT;
  else if (u == "TAI") scale = TimeScale::TAI;
  else if (u == "UTC") scale = TimeScale::UTC;
  else return false;
  return true;
}

int month_from_name(const std::string& s) {
  static const char* names[12] = {"JAN", "FEB", "MAR", "APR", "MAY", "JUN",
                                  "JUL", "AUG", "SEP", "OCT", "NOV", "DEC"};
  const std::string u = upper(s);
  for (int i = 0; i < 12; ++i)
    if (u == names[i]) return i + 1;
  return 0;
}

TdbInstant parse_calendar(const std::string& text, const std::string& date, const std::string& time,
                          TimeScale scale) {
  // Date: YYYY-MM-DD or YYYY-Mon-DD.
  const auto d1 = date.find('-');
  const auto d2 = d1 == std::string::npos ? std::string::npos : date.find('-', d1 + 1);
  if (d2 == std::string::npos) fail(text, "date '" + date + "' is not YYYY-MM-DD");
  const std::string ys = date.substr(0, d1), ms = date.substr(d1 + 1, d2 - d1 - 1),
                    ds = date.substr(d2 + 1);
  if (!all_digits(ys) || ys.size() != 4) fail(text, "year '" + ys + "' is not 4 digits");
  unsigned month = 0;
  if (all_digits(ms) && ms.size() <= 2) month = static_cast<unsigned>(std::stoi(ms));
  else month = static_cast<unsigned>(month_from_name(ms));
  if (month < 1 || month > 12) fail(text, "month '" + ms + "' is not 1-12 or Jan-Dec");
  const long long year = std::stoll(ys);
  if (!all_digits(ds) || ds.size() > 2) fail(text, "day '" + ds + "' is not a number");
  const unsigned day = static_cast<unsigned>(std::stoi(ds));
  long long civil_day = 0;
  if (day < 1 || !days_from_civil(year, month, day, civil_day))
    fail(text, "day " + ds + " does not exist in " + ys + "-" + std::to_string(month));

  // Time: hh:mm[:ss[.fff]] (empty = midnight).
  int hh = 0, mm = 0;
  double ss = 0.0;
  if (!time.empty()) {
    const auto c1 = time.find(':');
    if (c1 == std::string::npos) fail(text, "time '" + time + "' is not hh:mm[:ss.sss]");
    const auto c2 = time.find(':', c1 + 1);
    const std::string hs = time.substr(0, c1);
    const std::string mins = time.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1);
    const std::string secs = c2 == std::string::npos ? "0" : time.substr(c2 + 1);
    if (!all_digits(hs) || hs.size() > 2 || !all_digits(mins) || mins.size() != 2 ||
        !parse_unsigned_decimal(secs, ss))
      fail(text, "time '" + time + "' is not hh:mm[:ss.sss]");
    hh = std::stoi(hs);
    mm = std::stoi(mins);
    if (hh > 23 || mm > 59) fail(text, "time '" + time + "' has hour > 23 or minute > 59");
    // A 61st second exists only in UTC, in the last minute of a day that ends with a leap second.
    bool leap_minute = false;
    if (scale == TimeScale::UTC && hh == 23 && mm == 59 && year >= 1972) {
      long long ny;
      unsigned nm, nd;
      civil_from_days(civil_day + 1, ny, nm, nd);
      leap_minute = tai_minus_utc(static_cast<int>(ny), static_cast<int>(nm), static_cast<int>(nd)) >
                    tai_minus_utc(static_cast<int>(year), static_cast<int>(month), static_cast<int>(day));
    }
    if (ss >= (leap_minute ? 61.0 : 60.0))
      fail(text, "seconds '" + secs + "' are not below 60");
  }
  TdbInstant t;
  t.day = civil_day - kJ2000CivilDay;
  t.sec = hh * 3600.0 + mm * 60.0 + ss - 43200.0;
  return to_tdb(t, scale, year, month, day);
}

}  // namespace

const char* to_string(TimeScale scale) {
  switch (scale) {
    case TimeScale::TDB: return "TDB";
    case TimeScale::TT: return "TT";
    case TimeScale::TAI: return "TAI";
    case TimeScale::UTC: return "UTC";
  }
  return "?";
}

double tdb_minus_tt(double t_j2000_s) {
  // ERFA's eraDtdb (Fairhead & Bretagnon 1990, the series SOFA and astropy use) at the
  // geocentre: the observer terms are multiplied by u and v (0 here), so `ut` plays no part.
  return eraDtdb(ERFA_DJ00, t_j2000_s / kDay, 0.0, 0.0, 0.0, 0.0);
}

double tai_minus_utc(int year, int month, int day) {
  // Before 1972 UTC ran at a rate offset from TAI (eraDat's drift terms need the time of day,
  // and eraUtctai's days of varying length); the epochs here never need it.
  if (year < 1972)
    throw std::invalid_argument("UTC before 1972-01-01 (" + std::to_string(year) + "-" +
                                std::to_string(month) +
                                ") is not supported (UTC then drifted against TAI); give the epoch in TT or TDB");
  double dat = 0;
  // ERFA's table (IERS Bulletin C). Status +1, "dubious year", is returned for dates more than
  // five years past the library's release: no leap second announced since then is known.
  const int status = eraDat(year, month, day, 0.0, &dat);
  if (status < 0)
    throw std::invalid_argument("UTC date " + std::to_string(year) + "-" + std::to_string(month) + "-" +
                                std::to_string(day) + " is not valid (ERFA eraDat status " +
                                std::to_string(status) + ")");
  return dat;
}

TdbInstant julian_date_instant(const std::string& jd_text, TimeScale scale) {
  std::string s = jd_text;
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s = s.substr(1);
  }
  const auto dot = s.find('.');
  const std::string ip = s.substr(0, dot);
  const std::string fp = dot == std::string::npos ? "" : s.substr(dot + 1);
  if (!all_digits(ip) || ip.size() > 15 || (!fp.empty() && !all_digits(fp)))
    throw std::invalid_argument("'" + jd_text + "' is not a Julian date (expected digits with an "
                                "optional decimal point, e.g. 2462240.407091969)");
  const long long whole = std::stoll(ip);
  double frac = 0.0;
  if (!fp.empty()) {
    const std::string f = "0." + fp;
    std::from_chars(f.data(), f.data() + f.size(), frac);
  }
  TdbInstant t;
  t.day = (negative ? -whole : whole) - kJ2000JulianDay;
  t.sec = (negative ? -frac : frac) * kDay;
  long long y = 2000;
  unsigned m = 1, d = 1;
  if (scale == TimeScale::UTC) utc_date(t, y, m, d);
  return to_tdb(t, scale, y, m, d);
}

TdbInstant parse_epoch_instant(const std::string& text) {
  std::vector<std::string> tok = split_ws(text);
  if (tok.empty()) fail(text, "it is empty");
  TimeScale scale = TimeScale::TDB;
  if (parse_scale(tok.back(), scale)) {
    tok.pop_back();
  } else if (tok.back().size() > 1 && (tok.back().back() == 'Z' || tok.back().back() == 'z') &&
             tok.back().find(':') != std::string::npos) {
    scale = TimeScale::UTC;
    tok.back().pop_back();
  } else {
    const std::string u = upper(tok.back());
    if (u == "UT" || u == "UT1" || u == "TCB" || u == "TCG" || u == "ET" || u == "CT")
      fail(text, "time scale '" + tok.back() + "' is not supported (use TDB, TT, TAI or UTC)");
    fail(text, "it does not end with a time scale");
  }
  if (tok.empty()) fail(text, "there is no date before the time scale");

  // Julian dates: "JD 2462240.4", "JD2462240.4", "MJD 62240.0".
  const std::string head = upper(tok[0]);
  const bool mjd = head.rfind("MJD", 0) == 0;
  if (mjd || head.rfind("JD", 0) == 0) {
    std::string number = tok[0].substr(mjd ? 3 : 2);
    if (number.empty() && tok.size() == 2) number = tok[1];
    else if (!(tok.size() == 1 && !number.empty())) fail(text, "expected one number after JD/MJD");
    try {
      TdbInstant t = julian_date_instant(number, TimeScale::TDB);  // raw, scale applied below
      if (mjd) {  // JD = MJD + 2400000.5
        t.day += 2400000;
        t.sec += 0.5 * kDay;
      }
      long long y = 2000;
      unsigned m = 1, d = 1;
      if (scale == TimeScale::UTC) utc_date(t, y, m, d);
      return to_tdb(t, scale, y, m, d);
    } catch (const std::invalid_argument& e) {
      fail(text, e.what());
    }
  }

  // Calendar: [A.D.] date[Ttime] | [A.D.] date time.
  if (upper(tok[0]) == "A.D.") tok.erase(tok.begin());
  std::string date, time;
  if (tok.size() == 1) {
    // The 'T' comes after the day (search past the second '-': "Oct" holds a 't').
    const auto dash1 = tok[0].find('-');
    const auto dash2 = dash1 == std::string::npos ? std::string::npos : tok[0].find('-', dash1 + 1);
    const auto tpos = dash2 == std::string::npos ? std::string::npos : tok[0].find_first_of("Tt", dash2);
    date = tok[0].substr(0, tpos);
    if (tpos != std::string::npos) time = tok[0].substr(tpos + 1);
  } else if (tok.size() == 2) {
    date = tok[0];
    time = tok[1];
  } else {
    fail(text, "too many words");
  }
  return parse_calendar(text, date, time, scale);
}

double parse_epoch(const std::string& text) { return parse_epoch_instant(text).j2000_s(); }

double julian_date_to_j2000_s(double jd, TimeScale scale) {
  if (!std::isfinite(jd)) throw std::invalid_argument("Julian date is not finite");
  const double whole = std::floor(jd);
  TdbInstant t;
  t.day = static_cast<long long>(whole) - kJ2000JulianDay;
  t.sec = (jd - whole) * kDay;
  long long y = 2000;
  unsigned m = 1, d = 1;
  if (scale == TimeScale::UTC) utc_date(t, y, m, d);
  return to_tdb(t, scale, y, m, d).j2000_s();
}

double j2000_s_to_julian_date(double t_j2000_s) { return kJ2000JulianDate + t_j2000_s / kDay; }

std::string format_epoch_tdb(double t_j2000_s, int decimals) {
  if (!std::isfinite(t_j2000_s)) return "(not finite)";
  if (decimals < 0) decimals = 0;
  if (decimals > 9) decimals = 9;
  long long scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  // Seconds since 2000-01-01 00:00 TDB, split into day and second of day before rounding.
  const double u = t_j2000_s + 43200.0;
  long long day = static_cast<long long>(std::floor(u / kDay));
  long long units = std::llround((u - static_cast<double>(day) * kDay) * static_cast<double>(scale));
  const long long per_day = 86400LL * scale;
  if (units >= per_day) { units -= per_day; ++day; }
  if (units < 0) { units += per_day; --day; }
  long long y;
  unsigned m, d;
  civil_from_days(day + kJ2000CivilDay, y, m, d);
  const long long s_units = units % (60 * scale);
  const long long minutes = units / (60 * scale);
  char buf[96];
  if (decimals > 0)
    std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT%02lld:%02lld:%02lld.%0*lld TDB", y, m, d,
                  minutes / 60, minutes % 60, s_units / scale, decimals, s_units % scale);
  else
    std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT%02lld:%02lld:%02lld TDB", y, m, d,
                  minutes / 60, minutes % 60, s_units / scale);
  return buf;
}

}  // namespace tidesurf
