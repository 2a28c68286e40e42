#include "components/dem/engine/thread_tuner.hpp"

#include <algorithm>
#include <chrono>

namespace tidesurf::dem {

ThreadTuner::ThreadTuner(int max_threads, Clock clock)
    : max_(std::max(1, max_threads)), current_(std::max(1, max_threads)), clock_(std::move(clock)) {}

double ThreadTuner::now() const {
  if (clock_) return clock_();
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void ThreadTuner::step_done() {
  if (max_ <= 1) return;
  const double t = now();
  if (!started_) {
    started_ = true;
    next_probe_ = t + first_probe;
    return;
  }
  switch (phase_) {
    case Phase::running:
      if (t >= next_probe_) {
        phase_ = Phase::timing_current;
        count_ = 0;
        t0_ = t;
      }
      break;
    case Phase::timing_current:
      if (++count_ == probe_steps) {
        per_step_current_ = (t - t0_) / probe_steps;
        (current_ == 1 ? per_step_one_ : per_step_max_) = per_step_current_;
        current_ = other(current_);
        phase_ = Phase::timing_other;
        count_ = 0;
        t0_ = t;
      }
      break;
    case Phase::timing_other: {
      ++count_;
      const double spent = t - t0_;
      // Cut short once it is clearly the slower: it has cost twice the current count's time.
      if (count_ == probe_steps || spent > 2.0 * probe_steps * per_step_current_)
        finish_probe(spent / count_);
      break;
    }
  }
}

void ThreadTuner::finish_probe(double per_step_other) {
  (current_ == 1 ? per_step_one_ : per_step_max_) = per_step_other;
  // Switch only for a clear gain (5 %), so noise does not flip the count back and forth.
  if (per_step_other < 0.95 * per_step_current_) {
    gap_ = interval;
  } else {
    current_ = other(current_);  // back to the count of before the probe
    gap_ = std::min(2.0 * gap_, max_interval);
  }
  phase_ = Phase::running;
  next_probe_ = now() + gap_;
}

}  // namespace tidesurf::dem
