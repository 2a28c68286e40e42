// Rigid-body rotation under Earth's gravity-gradient torque (docs/design.md, Rotation):
//   I w_dot + w x I w = 3 GM_E/|R|^5 (R x I R),   R = Earth's position in the body frame,
//   q_dot = -1/2 [0, w] (x) q   (attitude.hpp derives the sign for q inertial -> body).
// The ODE state is 7 numbers: q as (w, x, y, z) then omega (body frame, rad/s).
#pragma once

#include <functional>

#include "framework/math.hpp"

namespace tidesurf {

/// Earth's position relative to the body's centre of mass, inertial frame, m, at time t (s).
using EphemerisFn = std::function<Vec3(double t)>;

/// Rotation state at one time.
struct SpinState {
  double t = 0.0;
  Quat q = Quat::Identity();  ///< attitude, inertial -> body
  Vec3 w = Vec3::Zero();       ///< angular velocity, body frame, rad/s
  Vec3 w_dot = Vec3::Zero();   ///< angular acceleration, body frame, rad/s^2
};

class RigidBodyModel {
 public:
  /// inertia: full tensor in the body frame (kg m^2; only ratios matter). ephemeris: Earth
  /// relative to the body, inertial; an empty function means torque-free. gm: Earth's GM.
  RigidBodyModel(const Mat3& inertia, EphemerisFn ephemeris, double gm = constants::GM_earth);

  /// Angular acceleration (body frame) at time t for attitude q and angular velocity w.
  Vec3 omega_dot(double t, const Quat& q, const Vec3& w) const;
  /// Gravity-gradient torque (body frame, N m) at time t for attitude q.
  Vec3 torque(double t, const Quat& q) const;
  /// ODE right-hand side on the 7-vector (q_wxyz, w).
  void rhs(double t, const double* y, double* ydot) const;

  const Mat3& inertia() const { return I_; }
  bool torque_free() const { return !ephemeris_; }
  const EphemerisFn& ephemeris() const { return ephemeris_; }
  double gm() const { return gm_; }

 private:
  Mat3 I_, I_inv_;
  EphemerisFn ephemeris_;
  double gm_;
};

}  // namespace tidesurf
