// Quantities with units, as scenarios write them ("38011.5 km", "5.96 R_earth", "2 g/cm^3"),
// converted to SI with their dimension checked. Angles carry a dimension of their own so that a
// length given where an angle belongs is caught, although radians are SI-dimensionless.
#pragma once

#include <array>
#include <string>

#include "framework/time_scales.hpp"

namespace tidesurf {

/// Exponents of length, mass, time and angle.
struct Dimension {
  std::array<int, 4> exp{0, 0, 0, 0};
  bool operator==(const Dimension& o) const { return exp == o.exp; }
  bool operator!=(const Dimension& o) const { return !(*this == o); }
  bool dimensionless() const { return exp == std::array<int, 4>{0, 0, 0, 0}; }
  std::string str() const;  ///< "length", "length/time", "mass/length^3", ...
};

struct Unit {
  double factor = 1.0;  ///< multiply a value in this unit by factor to get SI
  Dimension dim;
};

/// Parse a unit expression: names joined by '*', ' ' or '/', each with an optional '^n'
/// ("km/s", "m/s^2", "g/cm^3", "km^3/s^2", "kg m^2", "rad/s"). "1" or "" is dimensionless.
/// Throws std::invalid_argument naming the unknown unit and listing the known ones.
Unit parse_unit(const std::string& text);

struct Quantity {
  double si = 0.0;
  Dimension dim;
  bool had_unit = false;  ///< false for a bare number
};

/// Parse "value [unit]". Throws std::invalid_argument with a readable reason.
Quantity parse_quantity(const std::string& text);

/// Express an SI value in a unit for display ("38011.5 km"), to `digits` significant digits.
std::string format_quantity(double si, const std::string& unit, int digits = 10);
/// One number in a printf format of one double conversion ("%.3g", "%+.2f"), as a string.
std::string format_number(const char* printf_format, double v);

/// Names of all known units (for help text and error messages).
std::string known_units();

// Epochs (parse_epoch, format_epoch_tdb) live in framework/time_scales.hpp, included here
// so that a scenario value and its unit come from one header.

}  // namespace tidesurf
