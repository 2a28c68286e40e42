// The DEM engine: spheres in a periodic (x, y) box on a rigid floor, integrated with
// kick-drift-kick velocity Verlet under the contact law of docs/design.md and a uniform,
// time-varying external acceleration g(t).
//
// Determinism: each pair force is computed once into a per-pair buffer, then every particle
// sums its pairs in pair-list order; all reductions use fixed blocks. Results are bitwise
// identical for any OpenMP thread count, and a run resumed from save() is bitwise identical
// to an uninterrupted one.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/dem/engine/dem_params.hpp"
#include "components/dem/engine/neighbor_list.hpp"
#include "components/dem/engine/particles.hpp"
#include "components/dem/engine/self_gravity.hpp"
#include "components/dem/engine/thread_tuner.hpp"
#include "framework/math.hpp"

namespace tidesurf::dem {

/// Thrown when a safety check stops the run (energy growth, overlap, non-finite state).
class DemStabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown by DemSystem::load for a missing, truncated, corrupt or wrong-version file.
class DemFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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

/// Shortcut "active set" (island sleeping, as rigid-body engines do it, written for a granular
/// bed): a grain at rest for `sleep_checks` consecutive checks falls asleep. A sleeper is held
/// fixed, an obstacle to the others like a frozen grain, but its contacts and their spring
/// histories stay in the pair list untouched (pairs of two sleepers are not evaluated), its
/// velocity is zeroed and its last contact force is kept. It wakes when the drive moves away
/// from that balance (|F/m + g(t)| above wake_acceleration |g|), or when it touches an awake
/// grain that failed the rest test at that check (moving, or pushed against it). "At rest" is
/// the quiescent skip's test per grain: slower than sleep_speed (translation and R|w|) and
/// |F/m + g| below sleep_acceleration |g|. Checks run every check_interval steps on the step
/// count, so a resumed run decides the same; the flags are in checkpoints. Off by default; its
/// error is measured against full runs before it is used (docs/accuracy-vs-speed.md).
struct ActiveSet {
  double sleep_speed = 0.0;          ///< m/s; 0 = off
  double sleep_acceleration = 1e-3;  ///< fraction of |g|
  double wake_acceleration = 1e-2;   ///< fraction of |g|, > sleep_acceleration (hysteresis)
  long sleep_checks = 5;             ///< consecutive checks at rest before a grain sleeps, >= 1
  long check_interval = 10;          ///< steps between checks, >= 1
  bool enabled() const { return sleep_speed > 0; }
};

/// Throws DemParamError (naming the ActiveSet field) unless `a` is off or consistent; the one
/// place its rules are written (set_active_set and the dem.patch parameters both call it).
void validate(const ActiveSet& a);

class DemSystem {
 public:
  /// External acceleration (m/s^2, patch frame) as a function of the simulation time (s).
  using AccelerationFn = std::function<Vec3(double t)>;

  /// Spheres of the given radii (m) and centre positions (m), grain density rho (kg/m^3),
  /// at rest, at time `t0`, with no contact history. Throws std::invalid_argument on bad
  /// input (non-positive radius, particle below the floor, mismatched sizes).
  DemSystem(const DemParams& params, const std::vector<double>& radii,
            const std::vector<Vec3>& positions, double grain_density, double t0 = 0.0);

  // ---- driving ----
  /// Sets g(t). The default is zero. Evaluated once per step at the new time (and now).
  void set_acceleration(AccelerationFn g);
  /// Advances n steps of dt.
  void step(long n = 1);
  /// Steps until time() >= t - 1e-9 dt (fixed dt: the end may pass t by less than dt).
  void advance_to(double t);
  /// Replaces k_n (k_t = 2/7 k_n follows) and dt; histories are kept (they are displacements).
  /// The law (constants().mu_ref) is kept.
  void set_stiffness(double k_n, double dt);
  /// Replaces the contact constants, law included (derive_constants for this system's grain
  /// sizes); histories are kept. build_bed falls with a stiff constant k_n, then switches.
  void set_contact(const ContactConstants& c);
  /// Restarts the clock at t0 (e.g. 0 after bed building); the state is unchanged and the
  /// acceleration is re-evaluated at t0.
  void reset_clock(double t0);
  /// OpenMP threads used by this system. 0 (the default) = automatic: 1 below 2048
  /// particles, else one or all of OpenMP's threads, whichever ThreadTuner measures faster
  /// as the run goes (two threads on a machine where another job holds a core run ~30x
  /// slower than one). Results do not depend on it, bit for bit.
  void set_threads(int n) { threads_ = n; }
  /// Threads the next step will use.
  int threads_in_use() const { return threads(); }
  /// Replaces the automatic mode's tuner (tests give it a fake clock).
  void set_thread_tuner(const ThreadTuner& t) { tuner_ = t; }
  const ThreadTuner& thread_tuner() const { return tuner_; }
  /// Enables (wake_change > 0) or disables the quiescent-skip shortcut of advance_to().
  /// Throws std::invalid_argument for inconsistent options. Not stored in files.
  void set_quiescent_skip(const QuiescentSkip& q);
  /// Enables (sleep_speed > 0) or disables the active set; disabling wakes every sleeper.
  /// Throws std::invalid_argument for inconsistent options. Not stored in files (the flags are).
  void set_active_set(const ActiveSet& a);
  const ActiveSet& active_set() const { return active_; }
  /// Freezes every particle whose centre is below z (m): the frozen substrate shortcut. Frozen
  /// grains stay where they are with zero velocity, act as fixed obstacles, and their mutual
  /// pairs leave the neighbour list. Irreversible; stored in checkpoints. Returns the count.
  std::size_t freeze_below(double z);
  /// Optional patch self-gravity (self_gravity.hpp): a per-grain extra acceleration added to
  /// g(t), evaluated now and at every neighbour-list rebuild from the positions of that rebuild
  /// (the field changes only as grains rearrange, and the rebuild positions are in the
  /// checkpoint, so a resumed run recomputes exactly the same field). Not stored in files: set
  /// it again after load(). Mode none (the default) removes it.
  void set_self_gravity(const SelfGravityOptions& options);
  /// The extra acceleration of grain i (m/s^2), zero without self-gravity.
  Vec3 self_gravity(std::size_t i) const;
  /// Renumbers the particles so that neighbours in space are neighbours in memory (columns
  /// of the neighbour grid in Morton order, bottom to top within a column): the contact loop
  /// then finds a partner's data in cache. A bed built by pouring has its grains in random
  /// order, which costs ~1.5x per step (docs/performance.md). The physical state, contact
  /// histories included, is unchanged; only the summation order of the forces changes, so
  /// the trajectory departs from the unsorted one at rounding level. Returns perm with
  /// new index k = old index perm[k].
  std::vector<std::size_t> sort_spatially();
  /// Renumbers the particles: new index k is old index perm[k] (state and histories kept).
  /// Throws std::invalid_argument when perm is not a permutation of 0..size()-1.
  void reorder(const std::vector<std::size_t>& perm);

  // ---- state ----
  std::size_t size() const { return p_.size(); }
  double time() const { return t_; }
  std::int64_t steps_taken() const { return nstep_; }
  double dt() const { return c_.dt; }
  double k_n() const { return c_.k_n; }
  const ContactConstants& constants() const { return c_; }
  const DemParams& params() const { return params_; }
  const Particles& particles() const { return p_; }
  Vec3 position(std::size_t i) const { return {p_.x[i], p_.y[i], p_.z[i]}; }
  /// Position with the periodic wraps undone (continuous in time).
  Vec3 unwrapped_position(std::size_t i) const;
  Vec3 velocity(std::size_t i) const { return {p_.vx[i], p_.vy[i], p_.vz[i]}; }
  Vec3 spin(std::size_t i) const { return {p_.wx[i], p_.wy[i], p_.wz[i]}; }
  double radius(std::size_t i) const { return p_.radius[i]; }
  double mass(std::size_t i) const { return p_.mass[i]; }
  /// Sets a grain moving (and wakes it, when the active set had it asleep).
  void set_velocity(std::size_t i, const Vec3& v);
  void set_spin(std::size_t i, const Vec3& w);
  /// Unwrapped displacement since the last mark_reference() (construction by default).
  Vec3 displacement(std::size_t i) const;
  void mark_reference();

  // ---- diagnostics ----
  double translational_kinetic_energy() const;
  double rotational_kinetic_energy() const;
  double kinetic_energy() const { return translational_kinetic_energy() + rotational_kinetic_energy(); }
  /// Energy stored in the contact springs (normal, tangential, rolling, twisting), J.
  double elastic_energy() const;
  std::size_t contact_count() const;        ///< touching particle pairs
  std::size_t floor_contact_count() const;  ///< particles touching the floor
  std::size_t pair_list_size() const { return pairs_.size(); }
  std::size_t lofted_count() const;
  std::size_t frozen_count() const;
  std::size_t asleep_count() const;  ///< grains asleep now (active set)
  bool asleep(std::size_t i) const { return !asleep_.empty() && asleep_[i] != 0; }
  /// Grain-steps not integrated because the grain slept, since construction (counted at each
  /// check as sleepers x check_interval): the active set's saving.
  std::int64_t slept_grain_steps() const { return slept_grain_steps_; }
  /// What the active set did since construction or load (diagnostics; not in checkpoints).
  struct ActiveTally {
    std::int64_t sleeps = 0;            ///< grains put to sleep
    std::int64_t touch_wakes = 0;       ///< woken by a touching grain that moves or pushes
    std::int64_t drive_wakes = 0;       ///< woken at a check, out of balance
    double slept_kinetic_energy = 0;    ///< J, zeroed when grains fell asleep (booked as work)
    double wake_kick_energy = 0;        ///< J, kinetic energy the wakes' half kicks gave
  };
  const ActiveTally& active_tally() const { return tally_; }
  /// Simulated time skipped by the quiescent-skip shortcut since construction, s.
  double skipped_time() const { return skipped_time_; }
  /// How far the bed is from rest (QuiescentSkip): the fastest grain and the median imbalance.
  struct RestState {
    double max_speed = 0;         ///< m/s, translation or R|w|, non-frozen grains
    double median_imbalance = 0;  ///< |F/m + g| / |g|, median over non-frozen grains
  };
  RestState rest_state() const;
  /// True when the bed is at rest in the sense of QuiescentSkip (whatever its wake_change).
  bool at_rest() const;
  std::int64_t rebuild_count() const { return nrebuild_; }
  /// Largest overlap / smaller radius at the last force evaluation.
  double max_overlap_ratio() const { return max_overlap_; }
  /// Contact history of touching pair (i, j), or nullptr when they do not touch.
  const ContactHistory* contact_history(std::size_t i, std::size_t j) const;
  const ContactHistory& floor_history(std::size_t i) const { return floor_hist_[i]; }
  /// Work done on the particles by the external acceleration since the energy account's
  /// reference, minus the kinetic energy the active set zeroed at sleeps, J.
  double external_work() const { return work_; }
  /// The external acceleration's work alone, summed since construction or load and never
  /// restarted (diagnostics; not in checkpoints), J.
  double external_work_total() const { return work_total_; }
  /// Mechanical energy minus its value at the last reference minus the external work since
  /// then, J: what the energy check compares with its tolerance (never positive beyond the
  /// integrator's fluctuation in a sound run). The reference restarts at interventions.
  double energy_growth() const { return kinetic_energy() + elastic_energy() - energy0_ - work_; }
  /// The energy check's scale: the reference energy plus all work exchanged since, J.
  double energy_scale() const { return energy0_ + work_abs_; }

  // ---- checkpoint / bed file (versioned header + CRC-32, written atomically) ----
  void save(const std::string& path) const;
  /// The acceleration callback is not stored: set it again after loading.
  static DemSystem load(const std::string& path);

 private:
  DemSystem() = default;
  void initialize_forces();
  void rebuild();
  /// Contact forces and torques at the current positions. spring_dt = 0: state-only
  /// evaluation (springs not advanced). With kick_g, also applies the step's second half kick
  /// (contact force plus m g).
  void compute_forces(double spring_dt, const Vec3* kick_g = nullptr);
  void step_once();
  void check_energy();
  [[noreturn]] void overlap_failure() const;
  int threads() const;
  /// Quiescent skip: the first scan time in (t_, t_end) where |g - g(t_)| > wake_change |g(t_)|,
  /// or t_end.
  double wake_time(double t_end) const;
  /// Resets the energy bookkeeping to the current state (after an intervention).
  void restart_energy_account();

  DemParams params_;
  ContactConstants c_;
  Particles p_;
  PairList pairs_;
  std::vector<ContactHistory> floor_hist_;
  std::vector<std::uint8_t> floor_touch_;
  // Predicted full-step velocities used by the dashpots (v(t+dt) ~ v_half + a(t) dt/2), so
  // damping does not lag half a step (which would bias the restitution by ~2% at N = 30).
  std::vector<double> pvx_, pvy_, pvz_, pwx_, pwy_, pwz_;
  std::vector<double> xref_, yref_, zref_;   // positions at the last rebuild (skin check)
  std::vector<double> ux0_, uy0_, uz0_;      // unwrapped reference for displacement()
  AccelerationFn accel_;
  Vec3 g_last_ = Vec3::Zero();
  double t_ = 0;
  std::int64_t nstep_ = 0;
  std::int64_t nrebuild_ = 0;
  double max_overlap_ = 0;
  double energy0_ = 0;     // mechanical energy at the reference
  double work_ = 0;        // external work since the reference
  double work_total_ = 0;  // external_work_total()
  double work_abs_ = 0;    // sum of |work increments|, the energy scale of the check
  int threads_ = 0;
  static int default_max_threads();
  ThreadTuner tuner_{default_max_threads()};
  QuiescentSkip quiet_;
  SelfGravityOptions self_gravity_;
  std::vector<double> sgx_, sgy_, sgz_;  // extra acceleration per grain (empty: none)
  /// Recomputes sgx_.. for the positions in `at` (always those of the last rebuild).
  void update_self_gravity(const Particles& at);
  /// The rest test of QuiescentSkip on a measured state.
  bool rests(const RestState& r) const;
  double skipped_time_ = 0;
  ActiveSet active_;
  std::vector<std::uint8_t> asleep_;       // 1: asleep (active set); in checkpoints
  std::vector<std::int32_t> rest_checks_;  // consecutive checks at rest; in checkpoints
  std::int64_t slept_grain_steps_ = 0;
  ActiveTally tally_;
  std::vector<std::size_t> woken_;  // wake_touched_sleepers: this step's wakes (scratch)
  /// One check of the active set: rest tests, the drive's wakes, then sleeps.
  void update_active_set();
  /// Every step: sleepers touching an awake grain that does not rest wake.
  void wake_touched_sleepers();
  /// The rest test of one awake grain (speed and |F/m + g| against the active set's limits).
  bool rests_now(std::size_t k) const;
  /// Grain k's contact force and torque at the current state, from its touching pairs and the
  /// floor, without advancing or storing any history: a sleeper's force is not summed by
  /// compute_forces, so the active set refreshes it with this before it tests or wakes it.
  void refresh_force(std::size_t k);
  /// Wakes sleeper k at the end of a step: its force of this state and the step's second half kick.
  void wake(std::size_t k);
  std::vector<double> scratch_;  // per-block momentum partial sums of a step
  std::vector<std::int32_t> overlapping_;  // compute_forces: indices of the overlapping pairs
  std::vector<double> row_sum_;  // compute_forces: 6 per particle, force and torque of its rows
};

}  // namespace tidesurf::dem
