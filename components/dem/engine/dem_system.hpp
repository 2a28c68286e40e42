// The DEM engine: spheres in a periodic (x, y) box on a rigid floor, integrated with
// kick-drift-kick velocity Verlet under the contact law of docs/design.md and a uniform,
// time-varying external acceleration g(t).
//
// Determinism: each pair force is computed once into a per-pair buffer, then every particle
// sums its pairs in pair-list order; all reductions use fixed blocks. Results are bitwise
// identical for any OpenMP thread count, and a run resumed from save() is bitwise identical
// to an uninterrupted one.
//
// What it is made of: the state (particles, contacts, clock, contact constants), the stepping
// and force evaluation (dem_system.cpp), and parts with their own state that it owns and shows
// read-only: the energy account (energy_account.hpp), the quiescent skip and the active set
// (dem_shortcuts.hpp, run from dem_shortcuts.cpp), the self-gravity field (self_gravity.hpp)
// and the thread tuner (thread_tuner.hpp). save() and load() (dem_io.cpp) write and read what
// a resumed run needs: the state and the parts' flags and counters, not their options (set
// them again after load) nor the diagnostics-only tallies.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/dem/engine/dem_params.hpp"
#include "components/dem/engine/dem_shortcuts.hpp"
#include "components/dem/engine/energy_account.hpp"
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

  // ---- shortcuts and self-gravity (dem_shortcuts.hpp, self_gravity.hpp) ----
  /// Enables (wake_change > 0) or disables the quiescent-skip shortcut of advance_to().
  /// Throws std::invalid_argument for inconsistent options. Not stored in files.
  void set_quiescent_skip(const QuiescentSkip& q);
  /// Its options and the simulated time it skipped since construction.
  const QuiescentSkipState& quiescent_skip() const { return quiet_; }
  /// Enables (sleep_speed > 0) or disables the active set; disabling wakes every sleeper.
  /// Throws std::invalid_argument for inconsistent options. Not stored in files (the flags are).
  void set_active_set(const ActiveSet& a);
  /// Its options, which grains sleep, the grain-steps it saved and its tally.
  const ActiveSetState& active_set() const { return active_; }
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
  /// The field: its options and the extra acceleration of each grain.
  const SelfGravityField& self_gravity() const { return gravity_; }

  // ---- state ----
  std::size_t size() const { return p_.size(); }
  double time() const { return t_; }
  std::int64_t steps_taken() const { return nstep_; }
  double dt() const { return c_.dt; }
  double k_n() const { return c_.k_n; }
  const ContactConstants& constants() const { return c_; }
  const DemParams& params() const { return params_; }
  /// The grains' arrays (lofted_count(), frozen_count()).
  const Particles& particles() const { return p_; }
  /// The pair list and the floor contacts with their histories (touching_count(), history(i, j)).
  const Contacts& contacts() const { return contacts_; }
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
  double kinetic_energy() const { return translational_kinetic_energy() + rotational_kinetic_energy(); }
  /// Energy stored in the contact springs (normal, tangential, rolling, twisting), J.
  double elastic_energy() const;
  /// The energy check's books: reference, external work since (work), never restarted
  /// (work_total), scale().
  const EnergyAccount& energy_account() const { return energy_; }
  /// Mechanical energy minus its value at the last reference minus the external work since
  /// then, J: what the energy check compares with its tolerance times energy_account().scale().
  double energy_growth() const { return energy_.growth(kinetic_energy() + elastic_energy()); }
  /// How far the bed is from rest, in the sense of QuiescentSkip (quiescent_skip().rests(..)).
  RestState rest_state() const;
  std::int64_t rebuild_count() const { return nrebuild_; }
  /// Largest overlap / smaller radius at the last force evaluation.
  double max_overlap_ratio() const { return max_overlap_; }

  // ---- checkpoint / bed file (versioned header + CRC-32, written atomically) ----
  void save(const std::string& path) const;
  /// The acceleration callback is not stored: set it again after loading.
  static DemSystem load(const std::string& path);

 private:
  DemSystem() = default;
  double translational_kinetic_energy() const;
  double rotational_kinetic_energy() const;
  void initialize_forces();
  void rebuild();
  /// Contact forces and torques at the current positions. spring_dt = 0: state-only
  /// evaluation (springs not advanced). With kick_g, also applies the step's second half kick
  /// (contact force plus m g).
  void compute_forces(double spring_dt, const Vec3* kick_g = nullptr);
  /// Grain k's contact force and torque at the current state, from its touching pairs and the
  /// floor, without advancing or storing any history: a sleeper's force is not summed by
  /// compute_forces, so the active set refreshes it with this before it tests or wakes it.
  void refresh_force(std::size_t k);
  void step_once();
  void check_energy();
  [[noreturn]] void overlap_failure() const;
  int threads() const;
  /// Resets the energy bookkeeping to the current state (after an intervention).
  void restart_energy_account();
  /// The active set's steps (dem_shortcuts.cpp). One check: rest tests, the drive's wakes,
  /// then sleeps.
  void update_active_set();
  /// Every step: sleepers touching an awake grain that does not rest wake.
  void wake_touched_sleepers();
  /// Wakes sleeper k at the end of a step: its force of this state and the step's second half kick.
  void wake(std::size_t k);

  // State (all of it in checkpoints).
  DemParams params_;
  ContactConstants c_;
  Particles p_;
  Contacts contacts_;
  // Predicted full-step velocities used by the dashpots (v(t+dt) ~ v_half + a(t) dt/2), so
  // damping does not lag half a step (which would bias the restitution by ~2% at N = 30).
  std::vector<double> pvx_, pvy_, pvz_, pwx_, pwy_, pwz_;
  std::vector<double> xref_, yref_, zref_;   // positions at the last rebuild (skin check)
  std::vector<double> ux0_, uy0_, uz0_;      // unwrapped reference for displacement()
  Vec3 g_last_ = Vec3::Zero();
  double t_ = 0;
  std::int64_t nstep_ = 0;
  std::int64_t nrebuild_ = 0;
  double max_overlap_ = 0;
  EnergyAccount energy_;
  // The drive and the parts whose options are not in files.
  AccelerationFn accel_;
  int threads_ = 0;
  static int default_max_threads();
  ThreadTuner tuner_{default_max_threads()};
  QuiescentSkipState quiet_;
  ActiveSetState active_;
  SelfGravityField gravity_;
  // Scratch.
  std::vector<std::size_t> woken_;  // the active set's steps: the sleepers to refresh or wake
  std::vector<double> scratch_;  // per-block momentum partial sums of a step
  std::vector<std::int32_t> overlapping_;  // compute_forces: indices of the overlapping pairs
  std::vector<double> row_sum_;  // compute_forces: 6 per particle, force and torque of its rows
};

}  // namespace tidesurf::dem
