// spin.cvode: the body's rotation on SUNDIALS CVODE (Adams, fixed-point), component wrapper of
// CvodePropagator with the shared spin/orientation logic of SpinComponentBase.
#pragma once

#include "components/spin/spin_component_base.hpp"

namespace tidesurf {

class CvodeSpin : public SpinComponentBase {
 public:
  CvodeSpin(const Parameters& params, const RunContext& ctx);
  static ComponentInfo info();

 protected:
  std::unique_ptr<SpinPropagator> make_propagator(RigidBodyModel model) const override;
  std::unique_ptr<SpinPropagator> make_shooting_propagator(RigidBodyModel model) const override;
  std::string accuracy_hint() const override;
};

}  // namespace tidesurf
