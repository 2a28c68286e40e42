#include "components/spin/cvode_component.hpp"

#include <algorithm>
#include <cstdio>

#include "components/spin/cvode_propagator.hpp"
#include "framework/registry.hpp"

namespace tidesurf {

ComponentInfo CvodeSpin::info() {
  ComponentInfo i;
  i.type = "spin.cvode";
  i.summary = "Rotation under Earth's gravity-gradient torque on SUNDIALS CVODE (Adams, fixed-point iteration).";
  i.description =
      "Euler's equations I w_dot + w x I w = 3 GM_E/|R|^5 (R x I R) with the attitude quaternion (inertial -> "
      "body), integrated by CVODE's Adams-Moulton method (orders 1-12) with the fixed-point nonlinear solver (the "
      "problem is not stiff). The published channels are CVODE's own dense output (its Nordsieck interpolant), so "
      "any time in the produced span is exact to the tolerances. Named encounter orientations are met by Newton "
      "shooting on the start attitude (docs/spin.md). Measured (docs/spin.md): rtol 1e-10 gives ~1e-10 rad "
      "attitude error over the 6 h window at ~2 ms. Integrator failures stop the run (exit 1) with CVODE's reason.";
  auto& p = i.parameters;
  p.real("rtol", "1", "1e-10", "CVODE relative tolerance on every state component.").range(1e-15, 0.1);
  p.real("atol", "1", "1e-12",
         "CVODE absolute tolerance, dimensionless: as-is for the quaternion, times |omega_0| for omega.")
      .above(0);
  p.real("max_step", "s", "600 s", "Largest internal step (0: no limit).").at_least(0);
  p.integer("max_num_steps", "100000", "Most internal steps per sync interval before CV_TOO_MUCH_WORK.").at_least(1);
  p.integer("max_order", "12", "Largest Adams order.").range(1, 12);
  p.boolean("free_steps", "false",
            "Let CVODE step past sync times and serve them from its interpolant (fewer steps at loose tolerances; "
            "needs the ephemeris one step beyond the window).");
  declare_common(p);
  i.inputs = common_inputs();
  i.outputs = common_outputs();
  return i;
}

CvodeSpin::CvodeSpin(const Parameters& params, const RunContext& ctx) : SpinComponentBase(params, ctx) {}

namespace {
CvodeOptions options_of(const Parameters& params_) {
  CvodeOptions o;
  o.rtol = params_.real("rtol");
  o.atol = params_.real("atol");
  o.max_step = params_.real("max_step");
  o.max_num_steps = params_.integer("max_num_steps");
  o.max_order = int(params_.integer("max_order"));
  o.exact_sync_points = !params_.boolean("free_steps");
  return o;
}
}  // namespace

std::unique_ptr<SpinPropagator> CvodeSpin::make_propagator(RigidBodyModel model) const {
  return std::make_unique<CvodePropagator>(std::move(model), options_of(params_));
}

std::unique_ptr<SpinPropagator> CvodeSpin::make_shooting_propagator(RigidBodyModel model) const {
  // rtol 1e-13 is CVODE's practical floor here (docs/spin.md): its noise (~1e-13 rad) is far
  // below the default shooting tolerance of 1e-10 rad.
  CvodeOptions o = options_of(params_);
  if (o.rtol <= 1e-13) return nullptr;  // nothing tighter to offer
  o.rtol = 1e-13;
  o.atol = std::min(o.atol, 1e-15);
  o.max_num_steps = std::max(o.max_num_steps, 1000000L);
  return std::make_unique<CvodePropagator>(std::move(model), o);
}

std::string CvodeSpin::accuracy_hint() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "tighten rtol (now %.3g; docs/spin.md: rtol 1e-10 gives ~1e-10 rad over the window)",
                params_.real("rtol"));
  return buf;
}

TIDESURF_REGISTER(CvodeSpin)

}  // namespace tidesurf
