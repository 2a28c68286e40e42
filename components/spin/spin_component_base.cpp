#include "components/spin/spin_component_base.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "components/spin/attitude.hpp"
#include "components/spin/initial_spin.hpp"
#include "components/spin/step_rule.hpp"
#include "framework/units.hpp"

namespace tidesurf {

namespace {
std::string fmt(const char* f, double v) { return format_number(f, v); }
const char* axis_name(const EncounterAxis& a) {
  static const char* names[2][3] = {{"-x", "-y", "-z"}, {"+x", "+y", "+z"}};
  return names[a.sign > 0 ? 1 : 0][a.axis];
}
}  // namespace

std::string OrientationChoice::describe() const {
  switch (kind) {
    case Kind::earth_axis:
      return std::string("Earth on body ") + axis_name(axis) + " at t = " + fmt("%g", t_target) + " s";
    case Kind::random:
      return "random attitude #" + std::to_string(random_index) + " (seed " + std::to_string(random_seed) +
             ") at t = " + fmt("%g", t_target) + " s";
    default: {
      std::ostringstream s;
      s.precision(10);
      s << "quaternion (" << q_start.w() << ", " << q_start.x() << ", " << q_start.y() << ", " << q_start.z()
        << ") at the window start";
      return s.str();
    }
  }
}

void SpinComponentBase::declare_common(ParameterSet& p) {
  p.choice("spin.mode", {"principal", "tumbling"}, "principal",
           "Pre-encounter spin at the window start: principal-axis rotation about body z (largest moment), or the "
           "short-axis-mode tumbling of Pravec et al. (2014) with the two periods below (docs/spin.md).");
  p.real("spin.period", "h", "30.6 h", "Rotation period of the principal-axis spin (docs/design.md: 30.6 h).").above(0);
  p.real("spin.precession_period", "h", "27.38 h",
         "Tumbling only: precession period P_phi of body z about the angular momentum (Pravec et al. 2014).")
      .above(0);
  p.real("spin.rotation_period", "h", "263 h",
         "Tumbling only: rotation period P_psi, the period of omega in the body frame (Pravec et al. 2014).")
      .above(0);
  p.choice("orientation.earth_axis", {"none", "x", "y", "z", "-x", "-y", "-z"}, "none",
           "Named encounter orientation: Earth on this body axis at orientation.time (perigee). Pole convention: for "
           "x and y, body +z along the orbit's angular momentum; for z, body +x along it. The start attitude is "
           "found by shooting.");
  p.reals("orientation.quaternion", "1", "",
          "Attitude (inertial -> body, scalar first q0, q1, q2, q3) at the window start; normalised. Default when "
          "no orientation is given: the identity.")
      .size(4)
      .optional_value();
  p.integer("orientation.random_index", "",
            "Random encounter orientation: attitude number k (0, 1, ...) drawn uniformly on SO(3) at "
            "orientation.time, reproducible from (random_seed, k); met by shooting.")
      .at_least(0)
      .optional_value();
  p.integer("orientation.random_seed", "2029", "Seed of the random orientations.").at_least(0);
  p.real("orientation.time", "s", "0 s",
         "Time of the target attitude of earth_axis and random_index: perigee (t = 0 when time.epoch is the "
         "perigee epoch).");
  p.real("shooting.tolerance", "rad", "1e-10 rad",
         "Attitude error at the target time the Newton shooting must reach.")
      .above(0);
  p.integer("shooting.max_iterations", "10", "Newton iterations before the shooting gives up.").range(1, 100);
  p.boolean("torque", "true",
            "Earth's gravity-gradient torque 3 GM_E/|R|^5 (R x I R); false gives torque-free rotation.");
}

std::vector<Port> SpinComponentBase::common_inputs() {
  return {
      Port::reads(channels::body_model, "inertia tensor in the body frame"),
      Port::reads(channels::earth_position, "Earth relative to the asteroid (torque; orbit plane at perigee)"),
      Port::reads(channels::earth_velocity, "Earth's velocity relative to the asteroid (orbit plane at perigee)"),
      Port::reads(channels::earth_gm, "Earth's GM for the torque"),
  };
}

std::vector<Port> SpinComponentBase::common_outputs() {
  return {Port::writes(channels::body_attitude), Port::writes(channels::body_omega),
          Port::writes(channels::body_omega_dot), Port::writes(channels::body_spin_period)};
}

OrientationChoice SpinComponentBase::orientation_from(const Parameters& p) {
  OrientationChoice o;
  const bool axis = p.string("orientation.earth_axis") != "none";
  const bool quat = p.has("orientation.quaternion");
  const bool rnd = p.has("orientation.random_index");
  if (int(axis) + int(quat) + int(rnd) > 1) {
    const std::string key = quat ? "orientation.quaternion" : "orientation.random_index";
    p.fail(key, "give one of orientation.earth_axis, orientation.quaternion, orientation.random_index, not several");
  }
  o.t_target = p.real("orientation.time");
  o.random_seed = p.integer("orientation.random_seed");
  if (axis) {
    o.kind = OrientationChoice::Kind::earth_axis;
    o.axis = parse_encounter_axis(p.string("orientation.earth_axis"));
  } else if (rnd) {
    o.kind = OrientationChoice::Kind::random;
    o.random_index = p.integer("orientation.random_index");
  } else if (quat) {
    const auto& v = p.reals("orientation.quaternion");
    Quat q(v[0], v[1], v[2], v[3]);
    // Tolerate rounded input (0.7071) but not a vector that is not a rotation at all.
    if (!(std::abs(q.norm() - 1.0) < 1e-3))
      p.fail("orientation.quaternion", "has norm " + fmt("%.6g", q.norm()) +
                                           "; give a unit quaternion (q0 scalar first), e.g. [1, 0, 0, 0]");
    o.q_start = q.normalized();
  }
  return o;
}

SpinComponentBase::SpinComponentBase(const Parameters& params, const RunContext& ctx)
    : Component(params, ctx), orientation_(orientation_from(params)) {
  if (orientation_.kind != OrientationChoice::Kind::start_quaternion && ctx.t_start > orientation_.t_target) {
    params.fail(orientation_.kind == OrientationChoice::Kind::random ? "orientation.random_index"
                                                                     : "orientation.earth_axis",
                "the target attitude is at t = " + fmt("%g", orientation_.t_target) +
                    " s, before the window starts (time.start = " + fmt("%g", ctx.t_start) +
                    " s); start the window at or before perigee, or give orientation.quaternion");
  }
}

SpinComponentBase::~SpinComponentBase() = default;

void SpinComponentBase::connect(Bus& bus) {
  body_ = bus.input(channel(channels::body_model), name());
  earth_position_ = bus.input(channel(channels::earth_position), name());
  earth_velocity_ = bus.input(channel(channels::earth_velocity), name());
  earth_gm_ = bus.input(channel(channels::earth_gm), name());
  bus.publish(channel(channels::body_attitude), name(),
              std::make_shared<PropagatorSignal<Quat>>(this, [](const SpinState& s) { return s.q; }));
  bus.publish(channel(channels::body_omega), name(),
              std::make_shared<PropagatorSignal<Vec3>>(this, [](const SpinState& s) { return s.w; }));
  bus.publish(channel(channels::body_omega_dot), name(),
              std::make_shared<PropagatorSignal<Vec3>>(this, [](const SpinState& s) { return s.w_dot; }));
  bus.publish(channel(channels::body_spin_period), name(), std::make_shared<PropagatorSignal<double>>(this, [](const SpinState& s) {
                const double w = s.w.norm();
                return w > 0.0 ? 2.0 * constants::pi / w : std::numeric_limits<double>::infinity();
              }));
}

Vec3 SpinComponentBase::initial_spin(const Mat3& inertia) {
  if (params_.string("spin.mode") == "principal") {
    spin_note_ = "principal-axis spin about body z, period " + fmt("%.6g", params_.real("spin.period") / 3600) + " h";
    return principal_axis_spin(params_.real("spin.period"));
  }
  // The body frame has diagonal inertia (A <= B <= C); short_axis_mode_spin wants the moments.
  const Vec3 moments = inertia.diagonal();
  try {
    TumblingSpin s = short_axis_mode_spin(moments, params_.real("spin.precession_period"),
                                          params_.real("spin.rotation_period"));
    spin_note_ = "short-axis-mode tumbling, P_phi " + fmt("%.6g", s.P_phi / 3600) + " h, P_psi " +
                 fmt("%.6g", s.P_psi / 3600) + " h, k " + fmt("%.5f", s.k);
    return s.w0;
  } catch (const std::invalid_argument& e) {
    params_.fail("spin.mode", std::string("tumbling: ") + e.what() + " (moments of this shape: A/C = " +
                                  fmt("%.4f", moments[0] / moments[2]) + ", B/C = " + fmt("%.4f", moments[1] / moments[2]) +
                                  ")");
  }
}

Quat SpinComponentBase::target_attitude(double t) const {
  if (orientation_.kind == OrientationChoice::Kind::random)
    return random_attitude(std::uint64_t(orientation_.random_seed), std::uint64_t(orientation_.random_index));
  const Vec3 R = earth_position_.at(t), V = earth_velocity_.at(t);
  // A target "at perigee" away from perigee is legal but probably a mistake: say so.
  const double cos_rv = R.dot(V) / (R.norm() * V.norm());
  if (std::abs(cos_rv) > 1e-3)
    warn("orientation.time = " + fmt("%g", t) + " s is not perigee (R.V/|R||V| = " + fmt("%.3g", cos_rv) +
         "); the target is met there anyway");
  try {
    return encounter_target_attitude(orientation_.axis, R, V);
  } catch (const std::invalid_argument& e) {
    throw RunError(name() + ": " + e.what());
  }
}

void SpinComponentBase::fail(const std::string& when, const std::exception& e) const {
  throw RunError(name() + " (" + type() + "): " + when + ": " + e.what());
}

void SpinComponentBase::check_step(double spin_period) {
  const double h = fixed_step();
  if (!(h > 0.0)) return;
  double tau_encounter = std::numeric_limits<double>::infinity();
  if (params_.boolean("torque")) {
    // Earth's distance over its speed at up to 10,000 evenly spaced times of the window: its
    // minimum (at closest approach) is the time over which the torque changes. A table read
    // outside its span is skipped here (the run reports it where it matters).
    const double span = ctx_.t_stop - ctx_.t_start;
    const long n = span > 0 ? std::min(10000L, std::max(1L, long(std::ceil(span / ctx_.sync)))) : 0;
    for (long k = 0; k <= n; ++k) {
      const double t = n > 0 ? ctx_.t_start + span * double(k) / double(n) : ctx_.t_start;
      try {
        const double v = earth_velocity_.at(t).norm();
        if (v > 0.0) tau_encounter = std::min(tau_encounter, earth_position_.at(t).norm() / v);
      } catch (const RunError&) {
      }
    }
  }
  const StepCheck c = check_fixed_step(h, spin_period, tau_encounter, "step");
  if (c.coarse) warn(c.warning);
}

void SpinComponentBase::initialize(double t0) {
  const BodyModelPtr body = body_.value();
  if (!body) throw RunError(name() + ": body.model is empty (its producer has not initialised)");
  const Mat3 inertia = body->inertia;
  EphemerisFn ephemeris;
  if (params_.boolean("torque")) {
    Input<Vec3> pos = earth_position_;
    ephemeris = [pos](double t) { return pos.at(t); };
  }
  const Vec3 w0 = initial_spin(inertia);
  period_start_ = 2.0 * constants::pi / w0.norm();
  check_step(period_start_);
  try {
    prop_ = make_propagator(RigidBodyModel(inertia, ephemeris, earth_gm_.value()));
  } catch (const std::invalid_argument& e) {
    throw RunError(name() + ": " + e.what());
  }
  Quat q0 = orientation_.q_start;
  if (orientation_.kind != OrientationChoice::Kind::start_quaternion) {
    const Quat target = target_attitude(orientation_.t_target);
    if (orientation_.t_target == t0) {
      q0 = target;
    } else {
      ShootingOptions opt;
      opt.tolerance = params_.real("shooting.tolerance");
      opt.max_iterations = int(params_.integer("shooting.max_iterations"));
      // Step the trial propagations exactly as the run will, so the run meets the target to
      // the integrator's rounding, not just to its tolerance.
      opt.sync_interval = ctx_.sync;
      try {
        shot_ = shoot_start_attitude(*prop_, t0, orientation_.t_target, target, w0, opt);
        shot_with_ = prop_->describe();
      } catch (const ShootingNotConverged& first) {
        // A stalled Newton means the run's integrator is too noisy for the tolerance: shoot
        // with a tighter one; the run must then still meet the target to the tolerance
        // (checked below). Any other SpinError (an integrator failure) is final.
        std::unique_ptr<SpinPropagator> tight;
        try {
          tight = make_shooting_propagator(RigidBodyModel(inertia, ephemeris, earth_gm_.value()));
        } catch (const std::invalid_argument& e) {
          throw RunError(name() + ": " + e.what());
        }
        if (!tight) fail("shooting for " + orientation_.describe(), first);
        log(name() + ": shooting with " + prop_->describe() + " stalled at its noise level; shooting with " +
            tight->describe() + " instead");
        try {
          shot_ = shoot_start_attitude(*tight, t0, orientation_.t_target, target, w0, opt);
        } catch (const std::exception& e) {
          fail("shooting for " + orientation_.describe(), e);
        }
        shot_with_ = tight->describe();
      } catch (const std::exception& e) {
        fail("shooting for " + orientation_.describe(), e);
      }
      shot_done_ = true;
      q0 = shot_.q_start;
      // The attitude error the run itself will have at the target time (same stepping).
      try {
        prop_->initialize(t0, q0, w0);
        const long n = long(std::ceil((orientation_.t_target - t0) / ctx_.sync * (1.0 - 1e-12)));
        for (long k = 1; k < n; ++k) prop_->advance_to(t0 + double(k) * ctx_.sync);
        prop_->advance_to(orientation_.t_target);
        run_residual_ = attitude_angle(prop_->at(orientation_.t_target).q, target);
      } catch (const std::exception& e) {
        fail("propagation to the target time", e);
      }
      std::string hist;
      for (double h : shot_.history) hist += (hist.empty() ? "" : " -> ") + fmt("%.2e", h);
      log(name() + ": shooting for " + orientation_.describe() + ": " + std::to_string(shot_.iterations) +
          " Newton iterations (" + std::to_string(shot_.propagations) + " propagations), residual " + hist +
          " rad; the run meets the target to " + fmt("%.2e", run_residual_) + " rad");
      // The orientation asked for is the point of the run: one the run's own integrator does
      // not reach is a failure (exit 1), not a result with a footnote.
      if (!(run_residual_ <= opt.tolerance))
        throw RunError(name() + " (" + type() + "): the run meets the target attitude of " + orientation_.describe() +
                       " only to " + fmt("%.3g", run_residual_) + " rad, above shooting.tolerance " +
                       fmt("%.3g", opt.tolerance) + " rad (the shooting itself reached " + fmt("%.3g", shot_.residual) +
                       " rad with " + shot_with_ + "): the run's integrator is too coarse for the tolerance; " +
                       accuracy_hint() + ", or raise shooting.tolerance");
    }
  }
  try {
    prop_->initialize(t0, q0, w0);
  } catch (const std::exception& e) {
    fail("initialisation", e);
  }
  produced_ = {t0, t0};
}

void SpinComponentBase::advance(double, double t_to) {
  try {
    prop_->advance_to(t_to);
  } catch (const std::exception& e) {
    fail("propagation", e);
  }
  produced_.to = t_to;
}

SpinState SpinComponentBase::state(double t) const {
  if (!prop_) throw RunError("internal: " + name() + " read before initialize()");
  try {
    return prop_->at(t);
  } catch (const SpinError& e) {
    throw RunError(name() + ": " + e.what());
  }
}

std::vector<std::string> SpinComponentBase::summary() const {
  std::vector<std::string> out;
  if (!prop_) return out;
  out.push_back(name() + ": " + prop_->describe() + ", " + std::to_string(prop_->steps()) + " steps; " + spin_note_);
  if (shot_done_)
    out.push_back(name() + ": " + orientation_.describe() + " met by shooting in " + std::to_string(shot_.iterations) +
                  " Newton iterations (" + shot_with_ + "), residual " + fmt("%.2e", shot_.residual) +
                  " rad; in the run " + fmt("%.2e", run_residual_) + " rad");
  else
    out.push_back(name() + ": attitude " + orientation_.describe());
  if (produced_.to > produced_.from) {
    const SpinState a = prop_->at(produced_.from), b = prop_->at(produced_.to);
    const double p0 = 2.0 * constants::pi / a.w.norm(), p1 = 2.0 * constants::pi / b.w.norm();
    out.push_back(name() + ": spin period " + fmt("%.6f", p0 / 3600) + " h -> " + fmt("%.6f", p1 / 3600) + " h (" +
                  fmt("%+.4g", (p1 - p0) / 60.0) + " min)");
  }
  return out;
}

std::vector<std::pair<std::string, double>> SpinComponentBase::summary_values() const {
  std::vector<std::pair<std::string, double>> v;
  if (!prop_ || !(produced_.to > produced_.from)) return v;
  const double p0 = 2.0 * constants::pi / prop_->at(produced_.from).w.norm();
  const double p1 = 2.0 * constants::pi / prop_->at(produced_.to).w.norm();
  v.push_back({"spin_period_start_h", p0 / 3600});
  v.push_back({"spin_period_end_h", p1 / 3600});
  v.push_back({"spin_period_change_s", p1 - p0});
  if (shot_done_) {
    v.push_back({"shooting_iterations", double(shot_.iterations)});
    v.push_back({"shooting_residual_rad", run_residual_});
  }
  return v;
}

}  // namespace tidesurf
