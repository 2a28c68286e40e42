#include "framework/units.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>

#include "framework/angles.hpp"
#include "framework/math.hpp"

namespace tidesurf {
namespace {

constexpr Dimension kNone{{0, 0, 0, 0}};
constexpr Dimension kLength{{1, 0, 0, 0}};
constexpr Dimension kMass{{0, 1, 0, 0}};
constexpr Dimension kTime{{0, 0, 1, 0}};
constexpr Dimension kAngle{{0, 0, 0, 1}};

Dimension combine(Dimension a, const Dimension& b, int power) {
  for (int i = 0; i < 4; ++i) a.exp[i] += power * b.exp[i];
  return a;
}

const std::map<std::string, Unit>& unit_table() {
  static const std::map<std::string, Unit> table = {
      {"m", {1.0, kLength}},
      {"km", {1e3, kLength}},
      {"cm", {1e-2, kLength}},
      {"mm", {1e-3, kLength}},
      {"um", {1e-6, kLength}},
      {"au", {constants::au, kLength}},
      {"R_earth", {constants::R_earth, kLength}},
      {"kg", {1.0, kMass}},
      {"g", {1e-3, kMass}},
      {"s", {1.0, kTime}},
      {"ms", {1e-3, kTime}},
      {"min", {60.0, kTime}},
      {"h", {3600.0, kTime}},
      {"d", {86400.0, kTime}},
      {"day", {86400.0, kTime}},
      {"rad", {1.0, kAngle}},
      {"deg", {deg_to_rad(1.0), kAngle}},
      {"Hz", {1.0, {{0, 0, -1, 0}}}},
      {"N", {1.0, {{1, 1, -2, 0}}}},
      {"J", {1.0, {{2, 1, -2, 0}}}},
      {"Pa", {1.0, {{-1, 1, -2, 0}}}},
      {"1", {1.0, kNone}},
      {"%", {1e-2, kNone}},
  };
  return table;
}

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

}  // namespace

std::string Dimension::str() const {
  static const char* names[4] = {"length", "mass", "time", "angle"};
  std::string num, den;
  for (int i = 0; i < 4; ++i) {
    int e = exp[i];
    if (e == 0) continue;
    std::string& part = e > 0 ? num : den;
    if (!part.empty()) part += "*";
    part += names[i];
    if (std::abs(e) != 1) part += "^" + std::to_string(std::abs(e));
  }
  if (num.empty() && den.empty()) return "dimensionless";
  if (num.empty()) num = "1";
  return den.empty() ? num : num + "/" + den;
}

std::string known_units() {
  std::string out;
  for (const auto& [name, unit] : unit_table()) {
    if (name == "1") continue;
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

Unit parse_unit(const std::string& text_in) {
  std::string text = trim(text_in);
  Unit result;
  if (text.empty() || text == "1") return result;
  size_t i = 0;
  int sign = +1;  // +1 multiply, -1 divide (applies to the next factor only)
  bool expect_factor = true;
  while (i < text.size()) {
    char c = text[i];
    if (c == ' ' || c == '*' || c == '.') {
      ++i;
      continue;
    }
    if (c == '/') {
      if (expect_factor && i == 0) throw std::invalid_argument("unit '" + text + "' starts with '/'");
      sign = -1;
      ++i;
      continue;
    }
    size_t start = i;
    while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_' || text[i] == '%'))
      ++i;
    if (start == i) throw std::invalid_argument("unexpected character '" + std::string(1, c) + "' in unit '" + text + "'");
    std::string name = text.substr(start, i - start);
    int power = 1;
    if (i < text.size() && text[i] == '^') {
      ++i;
      size_t pstart = i;
      if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
      while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
      if (pstart == i) throw std::invalid_argument("missing exponent after '^' in unit '" + text + "'");
      power = std::stoi(text.substr(pstart, i - pstart));
    }
    auto it = unit_table().find(name);
    if (it == unit_table().end())
      throw std::invalid_argument("unknown unit '" + name + "' in '" + text + "'; known units: " + known_units());
    result.factor *= std::pow(it->second.factor, sign * power);
    result.dim = combine(result.dim, it->second.dim, sign * power);
    sign = +1;
    expect_factor = false;
  }
  return result;
}

Quantity parse_quantity(const std::string& text_in) {
  std::string text = trim(text_in);
  if (text.empty()) throw std::invalid_argument("empty value; expected a number with a unit, e.g. '6 h'");
  const char* begin = text.c_str();
  char* end = nullptr;
  double value = std::strtod(begin, &end);
  if (end == begin) throw std::invalid_argument("'" + text + "' does not start with a number");
  if (!std::isfinite(value)) throw std::invalid_argument("'" + text + "' is not a finite number");
  std::string unit_text = trim(std::string(end));
  Quantity q;
  Unit u = parse_unit(unit_text);
  q.si = value * u.factor;
  q.dim = u.dim;
  q.had_unit = !unit_text.empty();
  return q;
}

std::string format_number(const char* printf_format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, printf_format, v);
  return buf;
}

std::string format_quantity(double si, const std::string& unit, int digits) {
  Unit u = parse_unit(unit);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, si / u.factor);
  std::string out = buf;
  if (!unit.empty() && unit != "1") out += " " + unit;
  return out;
}

}  // namespace tidesurf
