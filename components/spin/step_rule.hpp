// When a fixed integration step is coarse (issue 18, class 6): the rule, stated once, that
// spin.rk4 warns by (and the tests check).
//
// RK4 on an oscillation of angular frequency 1/tau has a phase error of (h/tau)^5 / 120 per step
// (the series of its amplification factor against exp(i h/tau)), i.e. (h/tau)^4 / 120 per radian
// of phase. At h = tau/100 that is 8.3e-11 rad per radian, the order of the default shooting
// tolerance (1e-10 rad); a step above tau/100 gives up that accuracy in fewer than 100 steps of
// the time scale. The two time scales of a flyby's rotation:
//   spin       tau = P / (2 pi), P the spin period;
//   encounter  tau = min over the window of |R| / |V| (Earth's distance over its speed; at
//              perigee q / v_q, 5,121 s for Apophis in 2029), the time over which the
//              tidal torque changes.
// So a step h is coarse when h > min(tau_spin, tau_encounter) / 100. For Apophis (P = 30.6 h,
// tau_spin = 17,532 s; tau_encounter = 5,121 s) the limit is 51.2 s; spin.rk4's default is 10 s.
#pragma once

#include <string>

namespace tidesurf {

/// Steps per time scale below which a fixed step is coarse (see above).
constexpr double kStepsPerTimeScale = 100.0;

struct StepCheck {
  double tau_spin = 0;       ///< s, P / (2 pi)
  double tau_encounter = 0;  ///< s, min |R|/|V| (infinite without a torque)
  double limit = 0;          ///< s, the longest step that is not coarse
  bool coarse = false;
  std::string warning;       ///< empty when not coarse; else says which scale, the limit, the key
};

/// step, spin_period and encounter_time in s; encounter_time may be infinite (no torque).
/// `key` names the parameter to lower in the warning.
StepCheck check_fixed_step(double step, double spin_period, double encounter_time, const std::string& key);

}  // namespace tidesurf
