#include "components/spin/rk4_propagator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tidesurf {

namespace {
constexpr int kN = 7;
void normalise_quat(double* y) {
  const double n = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2] + y[3] * y[3]);
  for (int i = 0; i < 4; ++i) y[i] /= n;
}
}  // namespace

Rk4Propagator::Rk4Propagator(RigidBodyModel model, Rk4Options options)
    : SpinPropagator(std::move(model)), opt_(options) {
  if (!(opt_.step > 0.0) || !std::isfinite(opt_.step)) {
    std::ostringstream m;
    m << "spin.rk4: invalid step = " << opt_.step << " s (valid: a finite step > 0)";
    throw std::invalid_argument(m.str());
  }
  if (opt_.max_num_steps < 1) throw std::invalid_argument("spin.rk4: max_num_steps must be >= 1");
}

std::string Rk4Propagator::describe() const {
  std::ostringstream s;
  s << "rk4(step=" << opt_.step << " s)";
  return s.str();
}

void Rk4Propagator::push_node(double t, const double* y) {
  double f[kN];
  model().rhs(t, y, f);
  t_.push_back(t);
  y_.insert(y_.end(), y, y + kN);
  f_.insert(f_.end(), f, f + kN);
}

void Rk4Propagator::initialize(double t0, const Quat& q0, const Vec3& w0) {
  if (!std::isfinite(t0) || !q0.coeffs().allFinite() || !w0.allFinite() || !(q0.norm() > 0.0))
    throw std::invalid_argument("spin.rk4: initial state must be finite with a nonzero quaternion");
  t_.clear(); y_.clear(); f_.clear();
  const Quat q = q0.normalized();
  const double y[kN] = {q.w(), q.x(), q.y(), q.z(), w0.x(), w0.y(), w0.z()};
  push_node(t0, y);
  set_span(t0, t0);
  initialized_ = true;
}

void Rk4Propagator::advance_to(double t) {
  if (!needs_advance(t)) return;
  const double t_from = t_.back();  // the span's end
  // Fewest equal steps <= step (the 1e-12 keeps t - t_from = k*step from rounding up to k+1).
  const double nd = std::ceil((t - t_from) / opt_.step * (1.0 - 1e-12));
  if (!(nd <= double(opt_.max_num_steps))) {
    std::ostringstream m;
    m << describe() << ": advancing from " << t_from << " s to " << t << " s needs " << nd
      << " steps, more than max_num_steps = " << opt_.max_num_steps
      << "; raise the step or max_num_steps";
    throw SpinError(m.str());
  }
  const long n = std::max(1L, long(nd));
  const double h = (t - t_from) / double(n);
  double y[kN], k2[kN], k3[kN], k4[kN], tmp[kN];
  for (long s = 0; s < n; ++s) {
    const std::size_t last = t_.size() - 1;
    const double t0 = t_[last];
    const double* y0 = &y_[last * kN];
    const double* k1 = &f_[last * kN];  // derivative at the node, already computed
    for (int i = 0; i < kN; ++i) tmp[i] = y0[i] + 0.5 * h * k1[i];
    model().rhs(t0 + 0.5 * h, tmp, k2);
    for (int i = 0; i < kN; ++i) tmp[i] = y0[i] + 0.5 * h * k2[i];
    model().rhs(t0 + 0.5 * h, tmp, k3);
    for (int i = 0; i < kN; ++i) tmp[i] = y0[i] + h * k3[i];
    const double t1 = (s == n - 1) ? t : t_from + double(s + 1) * h;  // last node exactly t
    model().rhs(t0 + h, tmp, k4);
    for (int i = 0; i < kN; ++i) y[i] = y0[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    normalise_quat(y);
    for (int i = 0; i < kN; ++i)
      if (!std::isfinite(y[i])) {
        std::ostringstream m;
        m.precision(10);
        m << describe() << ": non-finite state at t = " << t1
          << " s (Earth at zero distance, or a step far too large for the spin); lower the step";
        throw SpinError(m.str());
      }
    push_node(t1, y);
  }
  set_span(span().first, t);
}

void Rk4Propagator::interpolate(double t, double* y) const {
  if (t_.size() == 1) {
    std::copy(y_.begin(), y_.begin() + kN, y);
    return;
  }
  auto it = std::upper_bound(t_.begin(), t_.end(), t);
  std::size_t i = it == t_.begin() ? 0 : std::size_t(it - t_.begin()) - 1;
  if (i >= t_.size() - 1) i = t_.size() - 2;
  const double h = t_[i + 1] - t_[i];
  const double s = (t - t_[i]) / h;
  // Cubic Hermite basis on [0, 1].
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2,
               h11 = s3 - s2;
  const double* ya = &y_[i * kN];
  const double* yb = &y_[(i + 1) * kN];
  const double* fa = &f_[i * kN];
  const double* fb = &f_[(i + 1) * kN];
  for (int j = 0; j < kN; ++j) y[j] = h00 * ya[j] + h * h10 * fa[j] + h01 * yb[j] + h * h11 * fb[j];
}

}  // namespace tidesurf
