// The one interface every rotation propagator offers: start from (t0, q0, w0), advance to any
// later time, and answer the spin state at any time inside the span propagated so far
// (dense output). Reading outside the span is an error, never a stale or extrapolated value.
#pragma once

#include <cstddef>
#include <string>
#include <utility>

#include "components/spin/rigid_body.hpp"

namespace tidesurf {

/// Thrown for integrator failures and out-of-span reads. The message says what happened and
/// what to change.
class SpinError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SpinPropagator {
 public:
  explicit SpinPropagator(RigidBodyModel model) : model_(std::move(model)) {}
  virtual ~SpinPropagator() = default;
  SpinPropagator(const SpinPropagator&) = delete;
  SpinPropagator& operator=(const SpinPropagator&) = delete;

  /// Start (or restart: all recorded history is dropped) at t0 with attitude q0 (inertial ->
  /// body, normalised here) and body angular velocity w0 (rad/s).
  virtual void initialize(double t0, const Quat& q0, const Vec3& w0) = 0;
  /// Integrate forward to t (>= the end of the span). t becomes an exact recorded point.
  virtual void advance_to(double t) = 0;
  /// State at t in [span().first, span().second]: attitude (renormalised), omega from the
  /// dense output; omega_dot from Euler's equations at that state (consistent with the model).
  SpinState at(double t) const;
  /// [t0, latest time reached].
  std::pair<double, double> span() const { return {t_begin_, t_end_}; }
  /// Internal steps taken since initialize().
  virtual std::size_t steps() const = 0;
  /// One line for tables and logs, e.g. "cvode(adams, rtol=1e-10, atol=1e-12)".
  virtual std::string describe() const = 0;

  const RigidBodyModel& model() const { return model_; }

 protected:
  /// Fill y[0..6] = (q_wxyz, w) at t, t inside the span (already checked).
  virtual void interpolate(double t, double* y) const = 0;
  /// advance_to()'s checks, shared by every propagator: initialised, and t not before the end
  /// of the span (propagators only move forward). False when t is the end: nothing to do.
  bool needs_advance(double t) const;
  void set_span(double t_begin, double t_end) {
    t_begin_ = t_begin;
    t_end_ = t_end;
  }
  bool initialized_ = false;

 private:
  RigidBodyModel model_;
  double t_begin_ = 0.0, t_end_ = 0.0;
};

}  // namespace tidesurf
