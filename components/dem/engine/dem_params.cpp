#include "components/dem/engine/dem_params.hpp"

#include <cmath>

#include "framework/math.hpp"
#include <sstream>
#include <stdexcept>

namespace tidesurf::dem {

namespace {
void require(bool ok, const char* name, double value, const char* valid) {
  if (!ok) {
    std::ostringstream m;
    m << "DemParams." << name << " = " << value << " is invalid: must be " << valid;
    throw DemParamError(name, m.str());
  }
}
}  // namespace

void validate(const DemParams& p) {
  require(p.Lx > 0 && std::isfinite(p.Lx), "Lx", p.Lx, "> 0 (m)");
  require(p.Ly > 0 && std::isfinite(p.Ly), "Ly", p.Ly, "> 0 (m)");
  require(p.ceiling > 0, "ceiling", p.ceiling, "> 0 (m)");
  require(p.eps_n > 0 && p.eps_n <= 1, "eps_n", p.eps_n, "in (0, 1]");
  require(p.eps_t > 0 && p.eps_t <= 1, "eps_t", p.eps_t, "in (0, 1]");
  require(p.mu_s >= 0, "mu_s", p.mu_s, ">= 0");
  require(p.mu_r >= 0, "mu_r", p.mu_r, ">= 0");
  require(p.mu_t >= 0, "mu_t", p.mu_t, ">= 0");
  require(p.beta > 0, "beta", p.beta, "> 0");
  require(p.expected_speed > 0, "expected_speed", p.expected_speed, "> 0 (m/s)");
  require(p.max_overlap_fraction > 0 && p.max_overlap_fraction < 0.1, "max_overlap_fraction",
          p.max_overlap_fraction, "in (0, 0.1)");
  require(p.k_n >= 0, "k_n", p.k_n, ">= 0 (N/m; 0 = overlap rule)");
  require(p.seed_damping_min > 0 && std::isfinite(p.seed_damping_min), "seed_damping_min",
          p.seed_damping_min, "> 0 (kg/s)");
  require(p.steps_per_collision > 0, "steps_per_collision", p.steps_per_collision, "> 0");
  require(p.dt >= 0, "dt", p.dt, ">= 0 (s; 0 = from steps_per_collision)");
  require(p.skin > 0, "skin", p.skin, "> 0 (m)");
  require(p.overlap_stop_fraction > 0, "overlap_stop_fraction", p.overlap_stop_fraction, "> 0");
  require(p.energy_growth_tolerance > 0, "energy_growth_tolerance", p.energy_growth_tolerance,
          "> 0");
  require(p.energy_check_interval >= 1, "energy_check_interval", p.energy_check_interval, ">= 1");
}

const char* to_string(ContactLaw law) {
  return law == ContactLaw::seed_table ? "seed_table" : "constant_stiffness";
}

ContactLaw parse_contact_law(const std::string& name) {
  if (name == "constant_stiffness") return ContactLaw::constant_stiffness;
  if (name == "seed_table") return ContactLaw::seed_table;
  throw std::invalid_argument("contact law '" + name +
                              "' is unknown: use constant_stiffness or seed_table");
}

double damping_ratio(double eps) {
  const double l = std::log(eps);
  return -l / std::sqrt(constants::pi * constants::pi + l * l);
}

void complete_constants(ContactConstants& c, const DemParams& p) {
  c.k_t = 2.0 / 7.0 * c.k_n;
  c.alpha_n = dashpot_factor(c.k_n, p.eps_n);
  // The seed's table gives C_t = C_n (pkdgrav's formula with eps_t would give sqrt(2/7) C_n).
  c.alpha_t = c.mu_ref > 0 ? c.alpha_n : dashpot_factor(c.k_t, p.eps_t);
}

double dashpot_factor(double k, double eps) {
  // Damped oscillator m x'' + C x' + k x = 0 over one half period: restitution
  // eps = exp(-pi zeta / sqrt(1 - zeta^2)), zeta = C / (2 sqrt(k mu)). Inverting gives
  // C = -2 ln(eps) sqrt(k mu / (pi^2 + ln^2 eps)). (Without the 2, eps = 0.55 rebounds at 0.745.)
  const double l = std::log(eps);
  return -2.0 * l * std::sqrt(k / (constants::pi * constants::pi + l * l));
}

ContactConstants derive_constants(const DemParams& p, double r_min, double r_max, double m_min,
                                  double m_max) {
  validate(p);
  ContactConstants c;
  c.r_min = r_min;
  c.r_max = r_max;
  c.m_min = m_min;
  c.m_max = m_max;
  std::ostringstream rule;
  const double mu_min = 0.5 * m_min;  // two smallest grains: the shortest contact
  if (p.contact_law == ContactLaw::seed_table) {
    // One natural frequency w0 for every pair, from the table's C_n of the smallest pair:
    // C = 2 zeta sqrt(k mu) = 2 zeta mu w0 with k = mu w0^2.
    c.mu_ref = mu_min;
    const double w0 = p.seed_damping_min / (2.0 * damping_ratio(p.eps_n) * mu_min);
    c.k_n = p.k_n > 0 ? p.k_n : mu_min * w0 * w0;
    rule << "seed table: k_n = " << c.k_n << " N/m x mu/(" << mu_min
         << " kg) (w0 = " << std::sqrt(c.k_n / mu_min) << " rad/s for every pair"
         << (p.k_n > 0 ? ", k_n explicit" : "") << "; C_n = C_t = " << p.seed_damping_min
         << " kg/s x mu/mu_min)";
  } else if (p.k_n > 0) {
    c.k_n = p.k_n;
    rule << "k_n = " << c.k_n << " N/m (explicit)";
  } else {
    const double x = p.max_overlap_fraction * r_min;
    c.k_n = m_max * p.expected_speed * p.expected_speed / (x * x);
    rule << "k_n = m_max v^2/(f R_min)^2 = " << c.k_n << " N/m (m_max = " << m_max
         << " kg, v = " << p.expected_speed << " m/s, f = " << p.max_overlap_fraction
         << ", R_min = " << r_min << " m)";
  }
  complete_constants(c, p);
  if (p.dt > 0) {
    c.dt = p.dt;
    rule << "; dt = " << c.dt << " s (explicit; (pi/N) rule would give "
         << constants::pi / p.steps_per_collision * std::sqrt(mu_min / c.k_n) << " s)";
  } else {
    c.dt = constants::pi / p.steps_per_collision * std::sqrt(mu_min / c.k_n);
    rule << "; dt = (pi/N) sqrt(mu_min/k_n) = " << c.dt << " s (N = " << p.steps_per_collision
         << ", mu_min = " << mu_min << " kg)";
  }
  c.rule = rule.str();
  return c;
}

}  // namespace tidesurf::dem
