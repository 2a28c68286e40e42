// spin.rk4: the body's rotation with classical fixed-step Runge-Kutta 4 (the seed paper's
// integrator), component wrapper of Rk4Propagator with the shared logic of SpinComponentBase.
#pragma once

#include "components/spin/spin_component_base.hpp"

namespace tidesurf {

class Rk4Spin : public SpinComponentBase {
 public:
  Rk4Spin(const Parameters& params, const RunContext& ctx);
  static ComponentInfo info();

 protected:
  std::unique_ptr<SpinPropagator> make_propagator(RigidBodyModel model) const override;
  std::string accuracy_hint() const override;
  double fixed_step() const override;
};

}  // namespace tidesurf
