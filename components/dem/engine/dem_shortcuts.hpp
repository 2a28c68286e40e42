// The shortcuts of a DemSystem that skip work the physics does not need (docs/design.md
// "Accuracy against speed"): the quiescent skip of advance_to() and the active set. For each,
// its options with the rules they must satisfy, and the part of the system that runs it: the
// options and the state it keeps (QuiescentSkipState, ActiveSetState). A DemSystem owns one of
// each, shows them read-only (quiescent_skip(), active_set()) and runs them from its step loop
// (dem_shortcuts.cpp), where they move grains. The third shortcut, the frozen substrate, is a
// flag of the particles (Particles::frozen). Each is off by default and has its error measured
// against the full computation (docs/accuracy-vs-speed.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "components/dem/engine/particles.hpp"
#include "components/dem/engine/self_gravity.hpp"
#include "framework/math.hpp"

namespace tidesurf::dem {

/// Shortcut "quiescent skip": while the bed is at rest and the drive g(t) has changed by less
/// than `wake_change` |g| since, nothing happens but elastic adjustments far below the grain
/// scale, so advance_to() jumps the clock to the time the change first exceeds it (or to the
/// target time) instead of integrating. The bed then answers the accumulated change as a step,
/// integrates at least `check_interval` steps, and may jump again. "At rest" is a property of
/// the state alone, tested every `check_interval` steps (on the step count, so a resumed run
/// decides the same): every non-frozen grain slower than `rest_speed` (translation and R|w|),
/// and the median net acceleration |F/m + g| below `rest_acceleration` |g|. The median, not the
/// maximum: a few rattlers in a bed ring for minutes at ~1e-2 |g| (weakly damped rocking in
/// their pockets) and would block the skip for ever; the bulk's balance is what a jump
/// disturbs (it shifts every grain's imbalance by the change, so rest_acceleration <=
/// wake_change / 2 guarantees the next test sees it). What the grains still moving below
/// rest_speed would have travelled during a jump is bounded: a jump is at most
/// `skip_displacement` / (fastest grain's speed) long. Its error is measured
/// (docs/accuracy-vs-speed.md).
struct QuiescentSkip {
  double wake_change = 0.0;        ///< fraction of |g|; 0 = off
  double rest_speed = 1e-5;        ///< m/s
  double rest_acceleration = 1e-4; ///< fraction of |g| (median over grains); <= wake_change / 2
  double skip_displacement = 1e-4; ///< m, most a grain may miss travelling during one jump
  long check_interval = 100;       ///< steps between rest tests, >= 1
  double scan_step = 1.0;          ///< s, resolution of the search for the wake time
};

/// Throws std::invalid_argument (naming the field) unless `q` is off or consistent.
void validate(const QuiescentSkip& q);

/// How far the bed is from rest (QuiescentSkip): the fastest grain and the median imbalance.
struct RestState {
  double max_speed = 0;         ///< m/s, translation or R|w|, non-frozen grains
  double median_imbalance = 0;  ///< |F/m + g| / |g|, median over non-frozen grains
};

/// The quiescent skip as a DemSystem runs it: the options (not in files) and the time its
/// jumps skipped (in checkpoints).
struct QuiescentSkipState {
  QuiescentSkip options;    ///< off by default
  double skipped_time = 0;  ///< s, simulated time skipped since construction

  /// True at the step counts where advance_to() tests for rest (on the count, never on
  /// wall-clock or call boundaries, so a resumed run makes the same decisions).
  bool due(std::int64_t step) const {
    return options.wake_change > 0 && step % options.check_interval == 0;
  }
  /// The rest test of QuiescentSkip on a measured state (whatever its wake_change).
  bool rests(const RestState& r) const {
    return r.max_speed < options.rest_speed && r.median_imbalance < options.rest_acceleration;
  }
  /// Where a jump from time t towards t_end ends, for a bed in rest state r under the drive g:
  /// the first scan time where |g - g(t)| > wake_change |g(t)|, at most skip_displacement /
  /// max_speed after t, else t_end. Returns t itself (no jump) when the bed does not rest or
  /// the jump would not pass t + dt; a jump is added to skipped_time.
  double jump(const RestState& r, double t, double t_end, double dt,
              const std::function<Vec3(double)>& g);
};

/// Shortcut "active set" (island sleeping, as rigid-body engines do it, written for a granular
/// bed): a grain at rest for `sleep_checks` consecutive checks falls asleep. A sleeper is held
/// fixed, an obstacle to the others like a frozen grain, but its contacts and their spring
/// histories stay in the pair list untouched (pairs of two sleepers are not evaluated), its
/// velocity is zeroed and its last contact force is kept. It wakes when the drive moves away
/// from that balance (|F/m + g(t)| above wake_acceleration |g|), or when it touches an awake
/// grain that failed the rest test at that check (moving, or pushed against it). "At rest" is
/// the quiescent skip's test per grain: slower than sleep_speed (translation and R|w|) and
/// |F/m + g| below sleep_acceleration |g|. Checks run every check_interval steps on the step
/// count, so a resumed run decides the same; the flags are in checkpoints. Off in the engine by
/// default; dem.patch runs validated_active_set() unless told otherwise (its error against full
/// runs: docs/accuracy-vs-speed.md).
struct ActiveSet {
  double sleep_speed = 0.0;          ///< m/s; 0 = off
  double sleep_acceleration = 1e-3;  ///< fraction of |g|
  double wake_acceleration = 1e-2;   ///< fraction of |g|, > sleep_acceleration (hysteresis)
  long sleep_checks = 5;             ///< consecutive checks at rest before a grain sleeps, >= 1
  long check_interval = 10;          ///< steps between checks, >= 1
  bool enabled() const { return sleep_speed > 0; }
};

/// The thresholds validated near failure (5 bed seeds against the full run, docs/accuracy-vs-
/// speed.md "Near failure"), dem.patch's default: asleep below 1e-7 m/s and 5e-4 |g| of
/// imbalance at 5 checks 10 steps apart, woken above 2e-3 |g| (0.11 deg of drive change).
inline ActiveSet validated_active_set() {
  ActiveSet a;
  a.sleep_speed = 1e-7;
  a.sleep_acceleration = 5e-4;
  a.wake_acceleration = 2e-3;
  a.sleep_checks = 5;
  a.check_interval = 10;
  return a;
}

/// Throws DemParamError (naming the ActiveSet field) unless `a` is off or consistent; the one
/// place its rules are written (set_active_set and the dem.patch parameters both call it).
void validate(const ActiveSet& a);

/// |F/m + g (+ g_self)| of grain k: how far it is from balance under the drive g.
double imbalance_of(const Particles& p, std::size_t k, const Vec3& g, const SelfGravityField& self);

/// The active set as a DemSystem runs it: the options (not in files), which grains sleep and
/// their counts of checks at rest (in checkpoints), and what the sleeps and wakes did.
struct ActiveSetState {
  /// What the active set did since construction or load (diagnostics; not in checkpoints).
  struct Tally {
    std::int64_t sleeps = 0;            ///< grains put to sleep
    std::int64_t touch_wakes = 0;       ///< woken by a touching grain that moves or pushes
    std::int64_t drive_wakes = 0;       ///< woken at a check, out of balance
    double slept_kinetic_energy = 0;    ///< J, zeroed when grains fell asleep (booked as work)
    double wake_kick_energy = 0;        ///< J, kinetic energy the wakes' half kicks gave
  };
  ActiveSet options;                      ///< off by default
  std::vector<std::uint8_t> asleep;       ///< per grain, 1: asleep
  std::vector<std::int32_t> rest_checks;  ///< per grain, consecutive checks at rest
  /// Grain-steps not integrated because the grain slept, since construction (counted at each
  /// check as sleepers x check_interval): the active set's saving.
  std::int64_t slept_grain_steps = 0;
  Tally tally;

  bool enabled() const { return options.enabled(); }
  bool is_asleep(std::size_t i) const { return !asleep.empty() && asleep[i] != 0; }
  std::size_t asleep_count() const;
  /// Grain i is awake and starts counting its checks at rest again (woken, or set moving).
  void mark_awake(std::size_t i) {
    if (!asleep.empty()) asleep[i] = 0, rest_checks[i] = 0;
  }
  /// The rest test of one awake grain (speed and |F/m + g| against the options' limits).
  bool rests(const Particles& p, std::size_t k, const Vec3& g, const SelfGravityField& self) const;
};

}  // namespace tidesurf::dem
