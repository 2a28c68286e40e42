#include "components/spin/step_rule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tidesurf {

StepCheck check_fixed_step(double step, double spin_period, double encounter_time, const std::string& key) {
  StepCheck c;
  const double two_pi = 2.0 * 3.14159265358979323846;
  c.tau_spin = spin_period / two_pi;
  c.tau_encounter = encounter_time;
  const bool encounter_shorter = encounter_time < c.tau_spin;
  const double tau = std::min(c.tau_spin, encounter_time);
  c.limit = tau / kStepsPerTimeScale;
  c.coarse = step > c.limit;
  if (c.coarse) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "%s %.4g s is coarse against the %s (time scale %s %.4g s: at most 1/%.0f of it, %.4g s, keeps "
                  "RK4's phase error (h/tau)^4/120 per radian below 1e-10; here it is %.2g); lower %s to %.4g s or less",
                  key.c_str(), step, encounter_shorter ? "encounter" : "spin",
                  encounter_shorter ? "|R|/|V| at closest approach" : "P/(2 pi)", tau, kStepsPerTimeScale, c.limit,
                  std::pow(step / tau, 4) / 120.0, key.c_str(), c.limit);
    c.warning = buf;
  }
  return c;
}

}  // namespace tidesurf
