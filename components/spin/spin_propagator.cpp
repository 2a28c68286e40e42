#include "components/spin/spin_propagator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "components/spin/attitude.hpp"

namespace tidesurf {

bool SpinPropagator::needs_advance(double t) const {
  if (!initialized_) throw SpinError(describe() + ": advance_to() called before initialize()");
  if (!(t >= t_end_)) {
    std::ostringstream m;
    m.precision(17);
    m << describe() << ": advance_to(" << t << " s) is before the end of the span (" << t_end_
      << " s); propagators only move forward";
    throw SpinError(m.str());
  }
  return t > t_end_;
}

SpinState SpinPropagator::at(double t) const {
  if (!initialized_) throw SpinError(describe() + ": at() called before initialize()");
  // A relative slack of a few ulps lets callers ask for the exact boundary times they passed
  // to advance_to() after their own arithmetic; anything beyond is a read ahead (or behind).
  const double slack = 4e-15 * std::max({1.0, std::abs(t_begin_), std::abs(t_end_)});
  if (!(t >= t_begin_ - slack && t <= t_end_ + slack)) {
    std::ostringstream m;
    m.precision(17);
    m << describe() << ": spin state asked at t = " << t << " s, outside the propagated span ["
      << t_begin_ << ", " << t_end_ << "] s; advance_to() that time first";
    throw SpinError(m.str());
  }
  t = std::min(std::max(t, t_begin_), t_end_);
  double y[7];
  interpolate(t, y);
  SpinState s;
  s.t = t;
  s.q = Quat(y[0], y[1], y[2], y[3]).normalized();
  s.w = Vec3(y[4], y[5], y[6]);
  s.w_dot = model_.omega_dot(t, s.q, s.w);
  return s;
}

}  // namespace tidesurf
