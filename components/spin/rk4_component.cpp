#include "components/spin/rk4_component.hpp"

#include <cmath>

#include "components/spin/rk4_propagator.hpp"
#include "framework/registry.hpp"
#include "framework/units.hpp"

namespace tidesurf {

ComponentInfo Rk4Spin::info() {
  ComponentInfo i;
  i.type = "spin.rk4";
  i.summary = "Rotation under Earth's gravity-gradient torque with fixed-step classical RK4 (the seed paper's method).";
  i.description =
      "Same equations, spin and orientation options as spin.cvode. Each sync interval is split into the fewest "
      "equal steps not longer than `step`, so sync times are exact nodes; the quaternion is renormalised every "
      "step; dense output is cubic Hermite (O(h^4), like the method). Default step 10 s, not the seed paper's "
      "0.1 s: measured in docs/spin.md (Apophis window, 60 s sync), 10 s steps are 2e-14 rad from the reference "
      "while 0.1 s accumulates rounding to 7e-13 rad at 130 times the cost; set step: 0.1 s to reproduce the paper.";
  auto& p = i.parameters;
  p.real("step", "s", "10 s", "Largest RK4 step (the seed paper used 0.1 s; see the description).").above(0);
  p.integer("max_num_steps", "50000000", "Most steps per sync interval (a guard against runaway time).").at_least(1);
  declare_common(p);
  i.inputs = common_inputs();
  i.outputs = common_outputs();
  return i;
}

Rk4Spin::Rk4Spin(const Parameters& params, const RunContext& ctx) : SpinComponentBase(params, ctx) {}

std::unique_ptr<SpinPropagator> Rk4Spin::make_propagator(RigidBodyModel model) const {
  Rk4Options o;
  o.step = params_.real("step");
  o.max_num_steps = params_.integer("max_num_steps");
  return std::make_unique<Rk4Propagator>(std::move(model), o);
}

std::string Rk4Spin::accuracy_hint() const {
  return "lower step (now " + format_quantity(params_.real("step"), "s") + ")";
}

double Rk4Spin::fixed_step() const {
  // As Rk4Propagator steps: the fewest equal steps not longer than `step` in each sync interval.
  const double step = params_.real("step"), sync = ctx_.sync;
  if (!(sync > 0.0)) return step;
  return sync / std::ceil(sync / step * (1.0 - 1e-12));
}

TIDESURF_REGISTER(Rk4Spin)

}  // namespace tidesurf
