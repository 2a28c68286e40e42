// Encounter orientation (docs/design.md): the body attitude at perigee as a named case (Earth on a
// chosen body axis at closest approach), the start attitude that meets it (shooting), and
// random attitudes uniform on SO(3).
//
// Pole convention of the named cases: with R = Earth's position relative to the asteroid and
// h = R x V the orbit's angular momentum direction (the same for Earth-about-asteroid and
// asteroid-about-Earth),
//   Earth on +x or +y:  that body axis along R_hat, body +z along h_hat;
//   Earth on +z:        body +z along R_hat, body +x along h_hat;
// the third axis completes a right-handed frame. "-x", "-y", "-z" put Earth on the negative
// axis with the same pole rule.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "components/spin/spin_propagator.hpp"

namespace tidesurf {

struct EncounterAxis {
  int axis = 0;   ///< 0 = x, 1 = y, 2 = z
  int sign = +1;  ///< +1 or -1
};

/// Parse "x", "+x", "-x", "y", ... (case-insensitive); throws std::invalid_argument otherwise.
EncounterAxis parse_encounter_axis(const std::string& text);

/// Attitude (inertial -> body) with Earth on the given body axis. R, V: Earth's position and
/// velocity relative to the asteroid at perigee, inertial frame (any units). R and V must not
/// be parallel.
Quat encounter_target_attitude(EncounterAxis axis, const Vec3& R, const Vec3& V);

struct ShootingOptions {
  double tolerance = 1e-10;   ///< rad, attitude error at the target time
  int max_iterations = 10;    ///< Newton iterations
  double fd_step = 1e-6;      ///< rad, finite-difference step of the Jacobian
  /// Advance the propagator in these sync intervals (s), as the runner will, so the shot
  /// start attitude reproduces the target in the real run to the integrator's noise level;
  /// 0 = one advance_to() call.
  double sync_interval = 0.0;
};

/// The Newton shooting stopped at max_iterations above its tolerance (the integrator's noise is
/// above it, or the start is too far off). A type of its own so that a caller can react to it
/// (retry with a tighter integrator) without reading the message.
class ShootingNotConverged : public SpinError {
 public:
  ShootingNotConverged(const std::string& message, std::vector<double> history)
      : SpinError(message), history_(std::move(history)) {}
  const std::vector<double>& history() const { return history_; }  ///< residual per iteration, rad

 private:
  std::vector<double> history_;
};

struct ShootingResult {
  Quat q_start;                  ///< attitude at t_start meeting the target
  int iterations = 0;            ///< Newton iterations taken (after the initial guess)
  int propagations = 0;          ///< full propagations, including the Jacobian's
  double residual = 0.0;         ///< rad, final attitude error at the target time
  std::vector<double> history;   ///< residual of the initial guess, then after each iteration
};

/// Find q(t_start) such that the attitude propagated (with body angular velocity w_start at
/// t_start) equals q_target at t_target. Initial guess: the torque-free relation
/// q(t) = phi (x) q(t_start) (exact when Earth's torque is negligible); then Newton on the
/// start attitude's rotation vector (q_start <- exp(dx) (x) q_start), residual
/// log(q_target^-1 (x) q(t_target)), 3x3 forward-difference Jacobian. Throws
/// ShootingNotConverged if the tolerance is not met within max_iterations (the message lists
/// the residual history); other SpinErrors are the integrator's.
/// The propagator is left initialised with the solution and advanced to t_target.
ShootingResult shoot_start_attitude(SpinPropagator& propagator, double t_start, double t_target,
                                    const Quat& q_target, const Vec3& w_start,
                                    const ShootingOptions& options = {});

/// Attitude uniform on SO(3) (Haar measure), reproducible from (seed, index): Shoemake's
/// method on three uniforms drawn from std::mt19937_64 seeded by std::seed_seq{seed, index}
/// (both fully specified by the C++ standard, unlike std::uniform_real_distribution, so the
/// same seed gives the same attitudes on every platform).
Quat random_attitude(std::uint64_t seed, std::uint64_t index);

}  // namespace tidesurf
