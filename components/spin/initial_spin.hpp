// Initial (pre-encounter) spin states (docs/design.md, Rotation): principal-axis rotation about the
// body z axis (largest moment), or the short-axis-mode tumbling of Pravec et al. (2014).
#pragma once

#include "framework/math.hpp"

namespace tidesurf {

/// Principal-axis spin about body +z with period P (s): w = (0, 0, 2 pi / P).
Vec3 principal_axis_spin(double period_s);

struct TumblingSpin {
  Vec3 w0;              ///< body angular velocity at the start of the cycle, rad/s
  double L_over_I3 = 0; ///< |L| / I3, rad/s (the spin rate a principal rotator with L would have)
  double eta = 0;       ///< L^2 / (2E), between I2 and I3 for the short-axis mode
  double k = 0;         ///< elliptic modulus of the body-frame motion
  double P_psi = 0;     ///< s, rotation period (period of w in the body frame)
  double P_phi = 0;     ///< s, mean precession period of body z about L
};

/// Torque-free short-axis-mode (SAM) tumbling with the given precession period P_phi and
/// rotation period P_psi (s) for a body with diagonal principal moments I = (I1 < I2 < I3).
/// Derivation (docs/spin.md): with eta = L^2/2E in (I2, I3), Euler's equations give
/// w = (w1m cn tau, w2m sn tau, w3m dn tau) (Landau & Lifshitz, Mechanics, section 37), so
/// P_psi = 4 K(k)/lambda, and the precession rate
/// phi_dot = L (2E - I3 w3^2)/(L^2 - I3^2 w3^2) integrates over one period to
/// 4L/lambda [K(k)/I3 + (ad - bc)/(cd) Pi(-d/c, k)]. The ratio P_psi/P_phi depends on eta
/// only (both rates scale with L): eta is found by bisection, then |L| from P_psi.
/// w0 is the point of the cycle with w in the body x-z plane (tau = 0, w1 > 0, w3 > 0); the
/// phase of the real body at the window start (Pravec's Euler angles at their epoch) is not
/// propagated here: combine with an attitude from the orientation options.
/// Pravec et al. (2014) for Apophis: P_phi = 27.38 h, P_psi = 263 h, I1/I3 = 0.61,
/// I2/I3 = 0.965. Throws std::invalid_argument when no SAM state has the two periods.
TumblingSpin short_axis_mode_spin(const Vec3& principal_moments, double P_phi_s, double P_psi_s);

}  // namespace tidesurf
