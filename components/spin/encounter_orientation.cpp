#include "components/spin/encounter_orientation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <random>
#include <sstream>

#include <Eigen/LU>

#include "components/spin/attitude.hpp"
#include "framework/sync_grid.hpp"

namespace tidesurf {

EncounterAxis parse_encounter_axis(const std::string& text) {
  std::string s;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) s += char(std::tolower(static_cast<unsigned char>(c)));
  EncounterAxis a;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    a.sign = s[0] == '-' ? -1 : +1;
    s = s.substr(1);
  }
  if (s == "x") a.axis = 0;
  else if (s == "y") a.axis = 1;
  else if (s == "z") a.axis = 2;
  else
    throw std::invalid_argument("encounter axis '" + text +
                                "' is not valid; use one of +x, +y, +z, -x, -y, -z");
  return a;
}

Quat encounter_target_attitude(EncounterAxis ax, const Vec3& R, const Vec3& V) {
  const Vec3 h = R.cross(V);
  if (!(R.norm() > 0.0) || !(h.norm() > 1e-12 * R.norm() * V.norm()))
    throw std::invalid_argument(
        "encounter_target_attitude: Earth's position and velocity are zero or parallel, so "
        "the orbit plane (pole convention) is undefined");
  if (ax.axis < 0 || ax.axis > 2 || (ax.sign != 1 && ax.sign != -1))
    throw std::invalid_argument("encounter_target_attitude: axis must be 0..2 and sign +-1");
  const Vec3 Rh = R.normalized();
  // Pole: h_hat made exactly perpendicular to R_hat (it already is at perigee, R . V = 0).
  const Vec3 hh = (h - h.dot(Rh) * Rh).normalized();
  const int pole = ax.axis == 2 ? 0 : 2;
  const int third = 3 - ax.axis - pole;
  Mat3 M;  // columns: body axes in inertial coordinates (body -> inertial)
  M.col(ax.axis) = ax.sign * Rh;
  M.col(pole) = hh;
  M.col(third) = M.col((third + 1) % 3).cross(M.col((third + 2) % 3));
  return Quat(Mat3(M.transpose())).normalized();  // inertial -> body
}

namespace {
Quat propagate(SpinPropagator& p, double t0, double t1, const Quat& q0, const Vec3& w0, double sync) {
  p.initialize(t0, q0, w0);
  const SyncGrid grid(t0, t1, sync);  // the runner's grid: the shot steps as the run will
  for (long k = 1; k < grid.intervals(); ++k) p.advance_to(grid.time(k));
  p.advance_to(t1);
  return p.at(t1).q;
}
}  // namespace

ShootingResult shoot_start_attitude(SpinPropagator& prop, double t_start, double t_target,
                                    const Quat& q_target_in, const Vec3& w_start,
                                    const ShootingOptions& opt) {
  if (!(t_target > t_start)) throw std::invalid_argument("shoot_start_attitude: t_target must be after t_start");
  if (!(opt.tolerance > 0.0) || !(opt.fd_step > 0.0) || opt.max_iterations < 1)
    throw std::invalid_argument("shoot_start_attitude: tolerance, fd_step and max_iterations must be positive");
  const Quat q_target = q_target_in.normalized();
  ShootingResult res;
  auto residual = [&](const Quat& qs) {
    ++res.propagations;
    return attitude_error(q_target, propagate(prop, t_start, t_target, qs, w_start, opt.sync_interval));
  };
  // Initial guess from the torque-free composition q(t1) = phi (x) q(t0).
  const Quat q_try = q_target;
  ++res.propagations;
  const Quat q_end = propagate(prop, t_start, t_target, q_try, w_start, opt.sync_interval);
  const Quat phi = q_end * q_try.conjugate();
  Quat qs = (phi.conjugate() * q_target).normalized();
  Vec3 r = residual(qs);
  res.history.push_back(r.norm());
  while (r.norm() >= opt.tolerance) {
    if (res.iterations >= opt.max_iterations) {
      std::ostringstream m;
      m.precision(3);
      m << "shoot_start_attitude (" << prop.describe() << "): no convergence to "
        << opt.tolerance << " rad in " << opt.max_iterations << " Newton iterations; residual history [rad]:";
      for (double h : res.history) m << " " << h;
      m << ". Tighten the integrator tolerance (its noise must be below the shooting "
           "tolerance) or loosen the shooting tolerance.";
      throw ShootingNotConverged(m.str(), res.history);
    }
    Mat3 J;
    for (int j = 0; j < 3; ++j) {
      const Vec3 dx = opt.fd_step * Vec3::Unit(j);
      J.col(j) = (residual(quat_exp(dx) * qs) - r) / opt.fd_step;
    }
    const Vec3 step = -J.partialPivLu().solve(r);
    qs = (quat_exp(step) * qs).normalized();
    r = residual(qs);
    ++res.iterations;
    res.history.push_back(r.norm());
  }
  res.q_start = qs;
  res.residual = r.norm();
  return res;
}

Quat random_attitude(std::uint64_t seed, std::uint64_t index) {
  std::seed_seq seq{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(index),
                    std::uint32_t(index >> 32)};
  std::mt19937_64 gen(seq);
  auto uniform = [&] { return double(gen() >> 11) * 0x1.0p-53; };  // [0, 1), 53 random bits
  const double u1 = uniform(), u2 = uniform(), u3 = uniform();
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double t2 = 2.0 * constants::pi * u2, t3 = 2.0 * constants::pi * u3;
  // Shoemake (1992), Graphics Gems III: (x, y, z, w) = (a sin t2, a cos t2, b sin t3, b cos t3).
  return Quat(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3));
}

}  // namespace tidesurf
