// What a response table will cost before it runs (`tidesurf validate`, issue 14 item 4): the
// steps of one patch counted from its protocol (dem::run_patch: the bed build, the tilt, the
// settle and the encounter, each at the time step that dem::derive_constants gives for the
// contact law and the bed's grains), priced at the engine's measured rate on one core, and
// the table's units, tilted beds, core-hours and wall hours on K cores from them.
//
// What the estimate assumes, printed with it: every step integrates (the quiescent skip, when
// configured, never engages: it can only make a patch cheaper); a step costs the same in every
// stage and bed (the rate was measured on settled poured beds); the bed build runs each stage
// between its minimum and maximum time (a range); units run one per core, single-threaded, as
// study.resurfacing runs them; every patch of a batch takes the same time (the wall on K cores
// is the batches' ceil(n/K) patch times). Dynamics, maps and figures are not counted (seconds
// to minutes per orientation, docs/performance.md).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "components/dem/patch/patch_protocol.hpp"

namespace tidesurf {

/// The engine's cost of a step on one core. Defaults measured (docs/performance.md "After the
/// fix of the vectorised law" and "One DEM patch"): the full-size poured bed (7141 grains) runs
/// at 4.6-6.3 M particle-steps/s on one thread of the project machine's present host (Zen 3,
/// 12-21; 15.1-16.2 M on the host of 12-14, where this estimate was checked against real
/// patches); the 300-grain patch of apophis_patch.yaml took 120 s of CPU for 5.03e6 steps on
/// the host of 12-14, which left ~4.5 us per step that does not scale with the grains (the
/// protocol's records, the neighbour-list checks, ...), kept as measured there.
struct EngineRate {
  double particle_step_s = 1.0 / 5.2e6;  ///< s of one core per particle-step
  double step_s = 4.5e-6;                 ///< s of one core per step, whatever the size
  /// Core-seconds of `steps` steps of a bed of `particles` grains.
  double seconds(double particles, double steps) const { return steps * (step_s + particles * particle_step_s); }
  /// Particle-steps per core-second for a bed of `particles` grains.
  double particle_steps_per_s(double particles) const { return particles / (step_s + particles * particle_step_s); }
};

/// One stage of the protocol: simulated time, its time step and the steps that makes.
struct StageSteps {
  std::string name;
  double simulated_s = 0;
  double dt_s = 0;
  double steps = 0;
};

struct PatchCost {
  std::size_t particles = 0;
  double dt_s = 0;          ///< the protocol's time step (tilt, settle, encounter)
  double k_n = 0;           ///< N/m (of the smallest pair, seed_table)
  std::string dt_rule;      ///< dem::ContactConstants::rule: how k_n and dt were obtained
  StageSteps tilt, settle, encounter;
  /// The poured bed's build: its stages at their shortest (every stage at rest at its minimum
  /// time) and longest (every stage at its time limit). carved beds: not estimated (false).
  bool bed_estimated = false;
  std::vector<StageSteps> bed_min, bed_max;
  bool quiescent_skip = false;  ///< configured; the estimate assumes it never engages
  bool active_set = false;      ///< configured; the estimate assumes no grain ever sleeps
  EngineRate rate;

  double prepare_steps() const { return tilt.steps + settle.steps; }
  double patch_steps() const { return prepare_steps() + encounter.steps; }
  double bed_steps(bool longest) const;
  double prepare_core_s() const { return rate.seconds(particles, prepare_steps()); }
  double encounter_core_s() const { return rate.seconds(particles, encounter.steps); }
  double patch_core_s() const { return prepare_core_s() + encounter_core_s(); }
  double bed_core_s(bool longest) const { return rate.seconds(particles, bed_steps(longest)); }
};

/// Steps and cost of one patch of `protocol` driven over an encounter window of `window_s`.
/// The time steps are the engine's own: dem::derive_constants for the protocol's contact law on
/// the bed's grains (dem::sample_radii from the bed seed: the same extremes the bed will have).
PatchCost estimate_patch_cost(const dem::PatchProtocol& protocol, double window_s, const EngineRate& rate = {});

/// The table's shape as study.resurfacing will run it.
struct TablePlan {
  std::size_t orientations = 1;    ///< whose facets are pooled (a sweep's cases), each mapped
  std::size_t budget = 655;        ///< patches
  double pilot_fraction = 0.3;
  std::size_t bins = 56;           ///< (slope, variation) bins: the pilot takes at least two per filled bin
  double friction_angle_deg = dem::kSeedFrictionAngleDeg;  ///< only slopes below it are simulated
  std::size_t base_beds = 1;       ///< beds the patches are spread over (study.resurfacing's bed_seeds)
};

struct TableCost {
  PatchCost patch;
  std::size_t orientations = 1;
  std::size_t units = 0;
  std::size_t base_beds = 1;  ///< beds the patches are spread over, each built once
  /// Pilot round size: ceil(pilot_fraction x budget), raised to two per filled bin; which bins
  /// are filled is known only once the facets are pooled, hence a range.
  std::size_t pilot_min = 0, pilot_max = 0;
  /// Tilted and settled beds built. tilt_reuse 0: one per patch (exact). tilt_reuse > 0: one per
  /// (slope step, |a0| 1 % bin) group of the drawn patches, between one per slope step spanned
  /// (every |a0| in one bin) and one per patch.
  double tilt_reuse_deg = 0;
  std::size_t tilted_min = 0, tilted_max = 0;
  /// Core-seconds of the units (each unit its encounter, and the tilt and settle when it
  /// builds its tilted bed) with the most and the fewest tilted beds; the bed build apart.
  double units_core_s(bool most_tilted) const;
  /// Wall seconds of the units on `cores` cores (ranks x unit threads): per round the batches
  /// of study.resurfacing (with tilt_reuse: first the units that build a tilted bed, then the
  /// rest), ceil(n / cores) patch times each, the worst pilot size of the range. Most tilted
  /// beds (upper) or fewest, all built in the pilot (lower).
  double units_wall_s(int cores, bool most_tilted) const;
};

TableCost estimate_table_cost(const dem::PatchProtocol& protocol, double window_s, const TablePlan& plan,
                              const EngineRate& rate = {});

/// The lines `tidesurf validate` prints for a table: units, beds, steps, the rate, core-hours
/// and wall hours on one core and on each of `cores`, and what the estimate assumes.
/// `beds_cached`: how many of the base beds are already in the cache (they will not be built).
std::vector<std::string> table_cost_lines(const TableCost& cost, const std::vector<int>& cores,
                                          std::size_t beds_cached);

/// The progress line's guess of one patch's wall before a unit of this run has finished, and
/// where it comes from: the mean wall of this batch's patches finished earlier (a table built
/// across sessions), else of the earlier rounds' patches (same protocol), else the cost model's
/// `model_s`, which counts every step as integrated (an upper bound when the active set or the
/// quiescent skip is on: the table's patches took 78-802 s against ~35 min estimated).
struct UnitTimeGuess {
  double seconds = 0;
  std::string basis;
};
UnitTimeGuess guess_unit_time(const PatchCost& cost, double model_s, const std::vector<double>& batch_walls,
                              const std::vector<double>& earlier_walls);

}  // namespace tidesurf
