#include "components/spin/uniform_spin_component.hpp"

#include <cmath>
#include <limits>

#include "components/spin/spin_component_base.hpp"
#include "framework/registry.hpp"

namespace tidesurf {

ComponentInfo UniformSpin::info() {
  ComponentInfo i;
  i.type = "spin.uniform";
  i.summary = "Constant rotation about the body z axis (largest moment of inertia); no torque.";
  i.description =
      "omega = 2 pi / period about body +z, omega_dot = 0. The attitude (inertial -> body) at the epoch is "
      "`attitude` (scalar first); at time t the body has turned by omega t about z. Use spin.cvode or spin.rk4 "
      "for the encounter, where Earth's torque changes the spin.";
  i.parameters.real("period", "h", "30.6 h", "Rotation period (Apophis: 30.56 h synodic; the seed paper uses 30.6 h).")
      .above(0);
  i.parameters.reals("attitude", "1", "[1, 0, 0, 0]", "Attitude quaternion inertial -> body at the epoch (q0 scalar first).")
      .size(4);
  i.outputs = SpinComponentBase::common_outputs();  // the same channels as the propagators
  return i;
}

UniformSpin::UniformSpin(const Parameters& params, const RunContext& ctx) : Component(params, ctx) {
  omega_ = 2 * constants::pi / params.real("period");
  const auto& q = params.reals("attitude");
  double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::fabs(norm - 1.0) > 1e-6)
    params.fail("attitude", "is not a unit quaternion (norm " + std::to_string(norm) + "); give [q0, q1, q2, q3] with norm 1");
  q0_ = Quat(q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm);
}

void UniformSpin::connect(Bus& bus) {
  const double inf = std::numeric_limits<double>::infinity();
  double w = omega_;
  Quat q0 = q0_;
  // Body turning by +w t about its z: inertial -> body is the inverse turn after q0.
  auto attitude = std::make_shared<FunctionSignal<Quat>>(
      [w, q0](double t) { return Quat(Eigen::AngleAxisd(-w * t, Vec3::UnitZ())) * q0; });
  auto omega = std::make_shared<FunctionSignal<Vec3>>([w](double) { return Vec3(0, 0, w); });
  auto omega_dot = std::make_shared<FunctionSignal<Vec3>>([](double) { return Vec3(Vec3::Zero()); });
  auto period = std::make_shared<FunctionSignal<double>>([w](double) { return 2 * constants::pi / w; });
  // Closed form: every time is known at once.
  attitude->produced(-inf, inf);
  omega->produced(-inf, inf);
  omega_dot->produced(-inf, inf);
  period->produced(-inf, inf);
  bus.publish(channel(channels::body_attitude), name(), attitude);
  bus.publish(channel(channels::body_omega), name(), omega);
  bus.publish(channel(channels::body_omega_dot), name(), omega_dot);
  bus.publish(channel(channels::body_spin_period), name(), period);
}

TIDESURF_REGISTER(UniformSpin)

}  // namespace tidesurf
