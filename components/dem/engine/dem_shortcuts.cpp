// The shortcuts (dem_shortcuts.hpp): first their parts' own rules and tests, then the
// DemSystem steps that run them on the grains: the quiescent skip of advance_to(), the frozen
// substrate and the active set; and the optional self-gravity field, which rides on the same
// per-grain hooks.
#include "components/dem/engine/dem_shortcuts.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "components/dem/engine/dem_params.hpp"
#include "components/dem/engine/dem_system.hpp"

namespace tidesurf::dem {

void validate(const QuiescentSkip& q) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("quiescent skip: " + what); };
  if (!(q.wake_change >= 0)) bad("wake_change must be >= 0 (0 = off)");
  if (q.wake_change > 0) {
    if (!(q.rest_speed > 0)) bad("rest_speed must be > 0 m/s");
    if (!(q.skip_displacement > 0)) bad("skip_displacement must be > 0 m");
    if (!(q.rest_acceleration > 0) || !(q.rest_acceleration <= 0.5 * q.wake_change))
      bad("rest_acceleration (" + std::to_string(q.rest_acceleration) +
          " of |g|) must be > 0 and at most half of wake_change (" + std::to_string(q.wake_change) +
          "), so that the bed cannot count as at rest right after the drive changed");
    if (q.check_interval < 1) bad("check_interval must be >= 1 step");
    if (!(q.scan_step > 0)) bad("scan_step must be > 0 s");
  }
}

double QuiescentSkipState::jump(const RestState& r, double t, double t_end, double dt,
                                const std::function<Vec3(double)>& g) {
  if (!rests(r)) return t;
  const double t_limit = r.max_speed > 0 ? std::min(t_end, t + options.skip_displacement / r.max_speed) : t_end;
  // The first scan time in (t, t_limit) where |g - g(t)| > wake_change |g(t)|, or t_limit.
  const Vec3 g0 = g(t);
  const double tol = options.wake_change * g0.norm();
  double t_wake = t_limit;
  for (double ts = t + options.scan_step; ts < t_limit; ts += options.scan_step)
    if ((g(ts) - g0).norm() > tol) {
      t_wake = ts;
      break;
    }
  if (!(t_wake > t + dt)) return t;
  skipped_time += t_wake - t;
  return t_wake;
}

void validate(const ActiveSet& a) {
  auto bad = [](const char* field, const std::string& what) {
    throw DemParamError(field, "active set: " + std::string(field) + " " + what);
  };
  if (!(a.sleep_speed >= 0)) bad("sleep_speed", "must be >= 0 m/s (0 = off)");
  if (!a.enabled()) return;  // off, nothing reads the thresholds
  if (!(a.sleep_acceleration > 0)) bad("sleep_acceleration", "must be > 0 (a fraction of |g|)");
  if (!(a.wake_acceleration > a.sleep_acceleration))
    bad("wake_acceleration", "(" + std::to_string(a.wake_acceleration) + " of |g|) must exceed sleep_acceleration (" +
                                 std::to_string(a.sleep_acceleration) + "), or a grain would wake as soon as it slept");
  if (a.sleep_checks < 1) bad("sleep_checks", "must be >= 1");
  if (a.check_interval < 1) bad("check_interval", "must be >= 1 step");
}

double imbalance_of(const Particles& p, std::size_t k, const Vec3& g, const SelfGravityField& self) {
  const double im = 1.0 / p.mass[k];
  double ax = p.fx[k] * im + g.x(), ay = p.fy[k] * im + g.y(), az = p.fz[k] * im + g.z();
  if (self.on()) ax += self.x[k], ay += self.y[k], az += self.z[k];
  return std::sqrt(ax * ax + ay * ay + az * az);
}

std::size_t ActiveSetState::asleep_count() const {
  std::size_t c = 0;
  for (auto f : asleep) c += f;
  return c;
}

bool ActiveSetState::rests(const Particles& p, std::size_t k, const Vec3& g, const SelfGravityField& self) const {
  const double R = p.radius[k], v2 = options.sleep_speed * options.sleep_speed;
  const double vt = p.vx[k] * p.vx[k] + p.vy[k] * p.vy[k] + p.vz[k] * p.vz[k];
  const double vr = R * R * (p.wx[k] * p.wx[k] + p.wy[k] * p.wy[k] + p.wz[k] * p.wz[k]);
  return vt < v2 && vr < v2 && imbalance_of(p, k, g, self) < options.sleep_acceleration * g.norm();
}

// ---- the DemSystem steps that run the shortcuts ----

void DemSystem::set_quiescent_skip(const QuiescentSkip& q) {
  validate(q);
  quiet_.options = q;
}

std::size_t DemSystem::freeze_below(double z) {
  std::size_t count = 0;
  for (std::size_t k = 0; k < size(); ++k) {
    if (p_.lofted[k] || p_.frozen[k] || !(p_.z[k] < z)) continue;
    p_.frozen[k] = 1;
    p_.vx[k] = p_.vy[k] = p_.vz[k] = p_.wx[k] = p_.wy[k] = p_.wz[k] = 0;
    pvx_[k] = pvy_[k] = pvz_[k] = pwx_[k] = pwy_[k] = pwz_[k] = 0;
    ++count;
  }
  // Drop the frozen-frozen pairs now, and restart the energy account: the frozen grains'
  // kinetic energy left the system by fiat, not through the contacts.
  rebuild();
  compute_forces(0.0);
  restart_energy_account();
  return count;
}

void DemSystem::set_active_set(const ActiveSet& a) {
  validate(a);
  if (!a.enabled()) {  // every sleeper wakes, with its force of this state
    for (std::size_t k = 0; k < active_.asleep.size(); ++k)
      if (active_.asleep[k]) refresh_force(k);
    std::fill(active_.asleep.begin(), active_.asleep.end(), 0);
    std::fill(active_.rest_checks.begin(), active_.rest_checks.end(), 0);
  }
  active_.options = a;
}

void DemSystem::wake_touched_sleepers() {
  // Every step: a sleeper touching an awake grain that does not rest (it moves, or it pushes
  // against the sleeper and is out of balance) wakes now, with its force of this state
  // (compute_forces did not sum it): its first half kick then feels the new contact. The
  // sleepers are collected first, so a wake does not spread through the bed within one step.
  std::vector<std::size_t>& woken = woken_;
  woken.clear();
  const std::size_t np = contacts_.pairs.size();
  for (std::size_t q = 0; q < np; ++q) {
    if (!contacts_.pairs.touching[q]) continue;
    const std::size_t i = static_cast<std::size_t>(contacts_.pairs.pairs[q].i), j = static_cast<std::size_t>(contacts_.pairs.pairs[q].j);
    if (active_.asleep[i] == active_.asleep[j]) continue;
    const std::size_t sleeper = active_.asleep[i] ? i : j, other = active_.asleep[i] ? j : i;
    if (p_.frozen[other] || p_.lofted[other] || active_.rests(p_, other, g_last_, gravity_)) continue;
    woken.push_back(sleeper);
  }
  for (std::size_t k : woken)
    if (active_.asleep[k]) wake(k), ++active_.tally.touch_wakes;  // (a sleeper may be listed twice)
}

void DemSystem::wake(std::size_t k) {
  // As if it had been awake through the step that just ended: at rest and in balance, its
  // first half kick and drift were nothing; its second half kick is the force of this state.
  active_.mark_awake(k);
  refresh_force(k);
  const double hdt = 0.5 * c_.dt, hm = hdt / p_.mass[k], hI = hdt / p_.inertia[k];
  const Vec3 g = g_last_ + gravity_.acceleration(k);
  p_.vx[k] += hm * p_.fx[k] + hdt * g.x();
  p_.vy[k] += hm * p_.fy[k] + hdt * g.y();
  p_.vz[k] += hm * p_.fz[k] + hdt * g.z();
  p_.wx[k] += hI * p_.tx[k];
  p_.wy[k] += hI * p_.ty[k];
  p_.wz[k] += hI * p_.tz[k];
  active_.tally.wake_kick_energy += 0.5 * p_.mass[k] * (p_.vx[k] * p_.vx[k] + p_.vy[k] * p_.vy[k] + p_.vz[k] * p_.vz[k]) +
                             0.5 * p_.inertia[k] * (p_.wx[k] * p_.wx[k] + p_.wy[k] * p_.wy[k] + p_.wz[k] * p_.wz[k]);
}

void DemSystem::update_active_set() {
  const std::size_t n = size();
  const double g = g_last_.norm();
  // A sleeper's force changes only through its contacts with awake grains (between sleepers
  // nothing moves): those sleepers get their force of this state before the drive's test.
  std::vector<std::size_t>& boundary = woken_;
  boundary.clear();
  for (std::size_t q = 0; q < contacts_.pairs.size(); ++q) {
    const std::size_t i = static_cast<std::size_t>(contacts_.pairs.pairs[q].i), j = static_cast<std::size_t>(contacts_.pairs.pairs[q].j);
    if (contacts_.pairs.touching[q] && active_.asleep[i] != active_.asleep[j]) boundary.push_back(active_.asleep[i] ? i : j);
  }
  std::sort(boundary.begin(), boundary.end());
  boundary.erase(std::unique(boundary.begin(), boundary.end()), boundary.end());
  for (std::size_t k : boundary) refresh_force(k);
  // The rest test of the awake grains (a failed one resets the count), the drive's wakes (it
  // left a sleeper's balance), then the sleeps: the grains at rest for sleep_checks checks.
  double removed = 0;  // kinetic energy of the grains put to sleep, J
  std::size_t sleepers = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (p_.lofted[k] || p_.frozen[k]) continue;
    if (active_.asleep[k]) {
      if (imbalance_of(p_, k, g_last_, gravity_) > active_.options.wake_acceleration * g) wake(k), ++active_.tally.drive_wakes;
    } else {
      active_.rest_checks[k] = active_.rests(p_, k, g_last_, gravity_) ? active_.rest_checks[k] + 1 : 0;
      if (active_.rest_checks[k] >= active_.options.sleep_checks) {
        active_.asleep[k] = 1;
        removed += 0.5 * p_.mass[k] * (p_.vx[k] * p_.vx[k] + p_.vy[k] * p_.vy[k] + p_.vz[k] * p_.vz[k]) +
                   0.5 * p_.inertia[k] * (p_.wx[k] * p_.wx[k] + p_.wy[k] * p_.wy[k] + p_.wz[k] * p_.wz[k]);
        p_.vx[k] = p_.vy[k] = p_.vz[k] = p_.wx[k] = p_.wy[k] = p_.wz[k] = 0;
        pvx_[k] = pvy_[k] = pvz_[k] = pwx_[k] = pwy_[k] = pwz_[k] = 0;
        ++active_.tally.sleeps;
      }
    }
    sleepers += active_.asleep[k];
  }
  active_.slept_grain_steps += static_cast<std::int64_t>(sleepers) * active_.options.check_interval;
  // The sleepers' (tiny) kinetic energy left by fiat, not through the contacts: booked as work
  // taken out, so the account runs on as in the full run. (Restarting it here, at nearly every
  // check near failure, shrank its reference to the bed's energy of the moment, and a collision's
  // transient of 10 % of that, which the full run shows too, stopped the run: docs/dem.md.)
  if (removed > 0) {
    energy_.take_out(removed);
    active_.tally.slept_kinetic_energy += removed;
  }
}

RestState DemSystem::rest_state() const {
  const long n = static_cast<long>(size());
  const double gx = g_last_.x(), gy = g_last_.y(), gz = g_last_.z();
  const double g = std::sqrt(gx * gx + gy * gy + gz * gz);
  std::vector<double> a2(static_cast<std::size_t>(n), -1.0);  // -1: frozen or lofted
  double v2 = 0;
#pragma omp parallel for schedule(static) num_threads(threads()) reduction(max : v2)
  for (long k = 0; k < n; ++k) {
    if (p_.lofted[k] || p_.frozen[k]) continue;
    const double R = p_.radius[k], im = 1.0 / p_.mass[k];
    const double vt = p_.vx[k] * p_.vx[k] + p_.vy[k] * p_.vy[k] + p_.vz[k] * p_.vz[k];
    const double vr = R * R * (p_.wx[k] * p_.wx[k] + p_.wy[k] * p_.wy[k] + p_.wz[k] * p_.wz[k]);
    double ax = p_.fx[k] * im + gx, ay = p_.fy[k] * im + gy, az = p_.fz[k] * im + gz;
    if (gravity_.on()) {
      ax += gravity_.x[k];
      ay += gravity_.y[k];
      az += gravity_.z[k];
    }
    v2 = std::max(v2, std::max(vt, vr));
    a2[static_cast<std::size_t>(k)] = ax * ax + ay * ay + az * az;
  }
  a2.erase(std::remove(a2.begin(), a2.end(), -1.0), a2.end());
  RestState r;
  r.max_speed = std::sqrt(v2);
  if (!a2.empty() && g > 0) {
    auto mid = a2.begin() + static_cast<long>(a2.size() / 2);
    std::nth_element(a2.begin(), mid, a2.end());  // a pure function of the values
    r.median_imbalance = std::sqrt(*mid) / g;
  } else if (!a2.empty()) {
    r.median_imbalance = 1e300;  // no drive: "at rest" has no scale
  }
  return r;
}

void DemSystem::set_self_gravity(const SelfGravityOptions& options) {
  gravity_.options = options;
  if (options.mode == SelfGravityMode::none) {
    gravity_.clear();
    return;
  }
  // From the positions of the last rebuild, not the current ones: they are in every
  // checkpoint, so a loaded system gets the field the saved one had.
  Particles at = p_;
  at.x = xref_; at.y = yref_; at.z = zref_;
  gravity_.update(at, params_.Lx, params_.Ly, threads());
}

void DemSystem::advance_to(double t) {
  const double eps = 1e-9 * c_.dt;
  while (t_ < t - eps) {
    // The rest test runs on the step grid (nstep_), so a resumed run decides the same.
    if (quiet_.due(nstep_)) {
      const double t_wake = quiet_.jump(rest_state(), t_, t, c_.dt, accel_);
      if (t_wake > t_) {
        t_ = t_wake;
        g_last_ = accel_(t_);  // the kick of the next step sees the changed drive
        if (t_ >= t - eps) break;
        // Fall through to a step: the next test comes check_interval steps later.
      }
    }
    step_once();
  }
}

}  // namespace tidesurf::dem
