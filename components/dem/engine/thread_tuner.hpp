// Picks the number of OpenMP threads of a DEM run from its measured speed.
//
// Two threads on two cores are ~1.7x faster than one when the machine is idle, but when
// another job holds one of the cores every barrier of the step waits for a time slice:
// measured 0.35 M particle-steps/s on two threads against 10 M on one (30x slower), with
// libgomp's default waiting. Since the engine's results do not depend on the thread count
// (bit for bit), the count can follow the machine's load during a run: every `interval`
// seconds of wall time the tuner times `probe_steps` steps with the current count, then as
// many with the other one, and keeps the faster. A probe of the slower count is cut short
// once it has cost twice the current count's time, and an alternative that lost is probed
// less and less often (interval doubled up to max_interval), so a probe costs at most a few
// per cent of the run.
#pragma once

#include <functional>

namespace tidesurf::dem {

class ThreadTuner {
 public:
  using Clock = std::function<double()>;  ///< wall-clock seconds, monotonic

  /// Chooses between 1 and `max_threads` threads (max_threads <= 1: always 1). `clock`
  /// defaults to std::chrono::steady_clock (tests inject their own).
  explicit ThreadTuner(int max_threads = 1, Clock clock = {});

  /// Threads to use for the next step; call step_done() after it.
  int threads() const { return current_; }
  void step_done();

  int max_threads() const { return max_; }
  /// Wall-clock seconds per step of each count at the last probe (0 = not measured yet).
  double seconds_per_step(int threads) const { return threads == 1 ? per_step_one_ : per_step_max_; }

  static constexpr int probe_steps = 32;
  static constexpr double first_probe = 2.0;    ///< s after the first step
  static constexpr double interval = 10.0;      ///< s between probes after a switch
  static constexpr double max_interval = 160.0; ///< s

 private:
  enum class Phase { running, timing_current, timing_other };
  double now() const;
  void finish_probe(double per_step_other);
  int other(int threads) const { return threads == 1 ? max_ : 1; }

  int max_ = 1;
  int current_ = 1;
  Clock clock_;
  Phase phase_ = Phase::running;
  bool started_ = false;
  double next_probe_ = 0;
  double gap_ = interval;
  double t0_ = 0;
  double per_step_current_ = 0;
  double per_step_one_ = 0, per_step_max_ = 0;
  int count_ = 0;
};

}  // namespace tidesurf::dem
