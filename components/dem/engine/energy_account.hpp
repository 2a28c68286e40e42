// The books of the DEM energy check (DemParams::energy_growth_tolerance). Contacts only
// dissipate, so the mechanical energy E should never exceed its value at the reference plus
// the external work done since, beyond the integrator's bounded fluctuation; what the check
// compares is growth(E) against the tolerance times scale(). The reference restarts at
// interventions (set_velocity, set_stiffness, freeze_below, ...).
#pragma once

#include <cmath>

namespace tidesurf::dem {

struct EnergyAccount {
  double reference = 0;  ///< J, mechanical energy at the reference
  /// J, work done on the particles by the external acceleration since the reference, minus
  /// the kinetic energy the active set zeroed at sleeps.
  double work = 0;
  /// J, the external acceleration's work alone, summed since construction or load and never
  /// restarted (diagnostics; not in checkpoints).
  double work_total = 0;
  double work_abs = 0;  ///< J, sum of |work increments| since the reference

  /// Restarts the account at mechanical energy e (after an intervention).
  void restart(double e) {
    reference = e;
    work = 0;
    work_abs = 0;
  }
  /// Books the external field's work dW over one step.
  void add_work(double dW) {
    work += dW;
    work_total += dW;
    work_abs += std::fabs(dW);
  }
  /// Books energy e taken out by fiat (the kinetic energy of grains put to sleep) as work, so
  /// the account runs on as in the full run.
  void take_out(double e) {
    work -= e;
    work_abs += e;
  }
  /// E minus the reference minus the work since: never positive beyond the integrator's
  /// fluctuation in a sound run, J.
  double growth(double e) const { return e - reference - work; }
  /// The check's scale: the reference energy plus all work exchanged since, J.
  double scale() const { return reference + work_abs; }
};

}  // namespace tidesurf::dem
