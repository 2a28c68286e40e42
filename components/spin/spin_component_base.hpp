// Common part of the rotation components spin.cvode and spin.rk4: the pre-encounter spin, the
// encounter orientation (a start attitude, or a target at perigee met by shooting), the
// gravity-gradient torque from the ephemeris, and the four published channels, which are the
// propagator's own dense output (PropagatorSignal below), not resampled values.
//
// Only the propagator differs between the two types: a subclass declares its own parameters
// (declare_integrator) and builds its SpinPropagator (make_propagator).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "components/body/body_channels.hpp"
#include "components/channels/shared_channels.hpp"
#include "components/spin/encounter_orientation.hpp"
#include "components/spin/spin_propagator.hpp"
#include "framework/component.hpp"

namespace tidesurf {

class SpinComponentBase;

/// One channel of the spin state, read from the propagator's dense output. Its span is what
/// the component has produced in the run (the shooting's trial propagations are not).
template <class T>
class PropagatorSignal final : public Signal<T> {
 public:
  using Extract = T (*)(const SpinState&);
  PropagatorSignal(const SpinComponentBase* owner, Extract extract) : owner_(owner), extract_(extract) {}
  T at(double t) const override;
  Span span() const override;

 private:
  const SpinComponentBase* owner_;
  Extract extract_;
};

/// How the attitude is given (parameter group `orientation.*`).
struct OrientationChoice {
  enum class Kind { start_quaternion, earth_axis, random } kind = Kind::start_quaternion;
  Quat q_start = Quat::Identity();  ///< Kind::start_quaternion
  EncounterAxis axis;               ///< Kind::earth_axis
  long random_index = 0;            ///< Kind::random
  long random_seed = 0;
  double t_target = 0.0;            ///< s, time of the target attitude (perigee)
  std::string describe() const;     ///< "Earth on +x at t = 0 s", "random #3 (seed 2029)", ...
};

class SpinComponentBase : public Component {
 public:
  SpinComponentBase(const Parameters& params, const RunContext& ctx);
  ~SpinComponentBase() override;

  void connect(Bus& bus) override;
  void initialize(double t0) override;
  void advance(double t_from, double t_to) override;
  std::vector<std::string> summary() const override;
  /// spin_period_start_h, spin_period_end_h, spin_period_change_s, shooting_iterations,
  /// shooting_residual_rad (the run's attitude error at the target time).
  std::vector<std::pair<std::string, double>> summary_values() const override;

  /// Spin state at t from the propagator (t inside the produced span; the bus checks it).
  SpinState state(double t) const;
  Span produced() const { return produced_; }

  /// Parameters shared by spin.cvode and spin.rk4 (spin, orientation, shooting, torque).
  static void declare_common(ParameterSet& p);
  static std::vector<Port> common_inputs();
  static std::vector<Port> common_outputs();
  /// Parse and cross-check the `orientation.*` group (InputError at the offending key).
  static OrientationChoice orientation_from(const Parameters& p);

 protected:
  /// The propagator of this type, on the model (inertia, torque) built at initialize().
  virtual std::unique_ptr<SpinPropagator> make_propagator(RigidBodyModel model) const = 0;
  /// A tighter propagator of the same type for the shooting, used when the run's own one is
  /// too noisy for the shooting tolerance (an adaptive integrator changes its step sequence
  /// with the start attitude, so its result is a noisy function of it at the rtol level).
  /// nullptr: no fallback (fixed-step RK4 is a smooth function of the start).
  virtual std::unique_ptr<SpinPropagator> make_shooting_propagator(RigidBodyModel) const { return nullptr; }
  /// What to change when the run's integrator misses the target attitude, naming the key and
  /// its value ("tighten rtol (now 1e-10)").
  virtual std::string accuracy_hint() const = 0;
  /// The step a fixed-step integrator takes with this run's sync interval, s; 0 for adaptive
  /// integrators (they choose their own).
  virtual double fixed_step() const { return 0.0; }

 private:
  Vec3 initial_spin(const Mat3& inertia);
  Quat target_attitude(double t) const;
  [[noreturn]] void fail(const std::string& when, const std::exception& e) const;
  /// Warns when fixed_step() is coarse against the spin period or the encounter (step_rule).
  void check_step(double spin_period);

  OrientationChoice orientation_;
  Input<BodyModelPtr> body_;
  Input<Vec3> earth_position_, earth_velocity_;
  Input<double> earth_gm_;
  std::unique_ptr<SpinPropagator> prop_;
  Span produced_;
  ShootingResult shot_;
  bool shot_done_ = false;
  std::string shot_with_;        ///< describe() of the propagator the shooting used
  double run_residual_ = 0.0;    ///< rad, attitude error at the target time of the run itself
  std::string spin_note_;
  double period_start_ = 0.0;
};

template <class T>
T PropagatorSignal<T>::at(double t) const {
  return extract_(owner_->state(t));
}
template <class T>
Span PropagatorSignal<T>::span() const {
  return owner_->produced();
}

}  // namespace tidesurf
