// The protocol of one DEM patch (docs/design.md "DEM patch"): build (or reuse) a settled bed, tilt
// the acceleration from the bed normal to the facet's initial direction, settle, then drive the
// bed with the facet's encounter history and record which grains move. Checkpoints at every
// stage end and every few minutes of wall time let a killed run resume, bit-identically.
// No framework dependency: the dem.patch component and the study runner both call run_patch().
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "components/dem/patch/bed_builder.hpp"
#include "components/dem/engine/dem_system.hpp"

namespace tidesurf::dem {

struct PatchProtocol {
  DemParams params = seed_contact_params();  ///< engine and contact parameters; the seed's contact by default
  BedSpec bed;               ///< bed to build (cached by its parameters and seed)
  std::uint64_t seed = 1;    ///< bed seed
  double tilt_time = 4 * 3600.0;    ///< s, rotate g from the normal to its initial direction
  double settle_time = 2 * 3600.0;  ///< s, constant initial acceleration
  double record_interval = 60.0;    ///< s, rows of moved.csv during the encounter
  double threshold = 0.5;           ///< "moved" when |d| > threshold R
  double checkpoint_minutes = 10.0; ///< wall time between checkpoints of the bed build, tilt, settle and encounter (0: stage ends only)
  std::string cache_dir;            ///< beds and tilted beds shared by patches ("" = no cache)
  /// Reuse a tilted+settled bed for any patch whose initial slope and |g| round to the same
  /// values at this resolution (deg; 0: only identical ones). A shortcut with a measured error.
  double tilt_reuse_deg = 0.0;
  /// Shortcut: skip simulated time while the bed is at rest (DemSystem QuiescentSkip; off
  /// when wake_change = 0). In the encounter only, unless quiescent_all_stages: the tilted and
  /// settled bed is shared by every patch of its slope (tilt_reuse), so computing it in full
  /// costs little per patch, and a bed tilted in jumps ends in a different state (measured,
  /// docs/accuracy-vs-speed.md).
  QuiescentSkip quiescent;
  bool quiescent_all_stages = false;
  /// Shortcut: freeze the grains whose centre lies deeper than this below the bed surface
  /// (m, from the bed's depth) at the start of the tilt (0: off).
  double freeze_depth = 0.0;
  /// Optional patch self-gravity (none, slab, direct; self_gravity.hpp).
  SelfGravityOptions self_gravity;
  /// Shortcut: the active set (DemSystem ActiveSet, island sleeping) in the tilt, the settle
  /// and the encounter (off when sleep_speed = 0). On by default with the thresholds validated
  /// near failure (docs/accuracy-vs-speed.md "Near failure").
  ActiveSet active_set = validated_active_set();
  int threads = 0;
};

/// One record of the encounter (a row of moved.csv). Both counts use the protocol's
/// significance threshold (|d| > threshold R, every grain of the bed, any depth).
struct MovedRow {
  double t = 0;            ///< s from the epoch (tape time)
  long moved = 0;          ///< particles with |d| > threshold R since the encounter start
  double max_displacement = 0;  ///< m
  double kinetic_energy = 0;    ///< J
  /// Particles moving at this record: displaced by more than threshold R since the previous
  /// record (one record_interval; 0 at the encounter start). -1: not known (a row read back
  /// from a moved.csv written before this column existed; written as "nan").
  long moving = 0;
};

/// Measures the rows of moved.csv. It keeps each grain's displacement at the previous record,
/// so "moving" compares two records; built from a system, that system's state is the
/// previous record (the encounter start, or the checkpoint a resumed run starts from).
class MotionRecorder {
 public:
  MotionRecorder(const DemSystem& s, double threshold);
  /// The row at s.time(); s's state becomes the previous record.
  MovedRow record(const DemSystem& s);

 private:
  double threshold_;
  std::vector<Vec3> last_;  ///< displacement since the encounter start at the previous record
};

struct PatchRun {
  std::vector<MovedRow> rows;
  // Per particle at the end: for the resurfacing observer.
  std::vector<double> radius;
  std::vector<Vec3> start_position;  ///< at the encounter start (patch frame, z above floor)
  std::vector<Vec3> displacement;    ///< unwrapped, since the encounter start
  BedReport bed;
  double bed_kinetic_energy = 0;     ///< J, after building
  double settled_kinetic_energy = 0; ///< J, after the settle stage
  std::size_t lofted = 0;
  /// The bed's step count since it was poured: building, tilt, settle and encounter, cached
  /// and checkpointed stages included (the same number whatever was cached).
  std::int64_t steps = 0;
  /// Steps this call integrated in the tilt, settle and encounter: not the bed build (in
  /// bed.steps) nor stages found in a cache or a checkpoint. The work behind its wall time.
  std::int64_t steps_this_run = 0;
  double dt = 0, k_n = 0;
  double skipped_time = 0;           ///< s of the tilt, settle and encounter skipped at rest
  std::int64_t slept_grain_steps = 0;  ///< grain-steps the active set did not integrate (all stages)
  double simulated_time = 0;         ///< s of the tilt, settle and encounter in all
  std::size_t frozen = 0;            ///< grains of the frozen substrate
  std::string notes;                 ///< cache hits, resumes (for logs)
};

/// What the caller wants to hear during a run (progress, VTK snapshots).
struct PatchCallbacks {
  std::function<void(const std::string&)> log;
  /// Called at every record time of the encounter with the system (for VTK snapshots).
  std::function<void(double t, const DemSystem&, const std::vector<Vec3>& start)> snapshot;
  /// Fraction of the patch's simulated time done (tilt, settle, encounter) and the stage.
  std::function<void(double fraction, const std::string& stage)> progress;
};

/// A progress callback that logs a line each `percent` of the patch with the wall time and the
/// time left, e.g. "random_5/patch_2002: 35 % (tilt), 12.3 min, ~23 min left" (a full-size
/// patch runs for most of an hour). A patch resumed from its checkpoint starts part-way; the
/// rate counts from there.
std::function<void(double fraction, const std::string& stage)> progress_every(
    double percent, const std::string& name, const std::function<void(const std::string&)>& log);

/// Run one patch. `encounter(t)` is the facet's acceleration in the patch frame (z outward
/// normal, x initial downslope) for t in [t0, t1] (s from the epoch). Checkpoints go to
/// `work_dir` (created). Throws DemStabilityError, DemFileError, std::invalid_argument.
PatchRun run_patch(const PatchProtocol& protocol, const std::function<Vec3(double)>& encounter, double t0, double t1,
                   const std::string& work_dir, const PatchCallbacks& callbacks = {});

/// moved.csv: t_s,moved_count,max_displacement_m,kinetic_energy_J,moving_count (written
/// atomically). moving_count is last so that readers of the older four columns by position
/// still read them; an unknown moving count (MovedRow::moving < 0) is written "nan".
void write_moved_csv(const std::string& path, const std::vector<MovedRow>& rows);

/// Reads a moved.csv (or an encounter checkpoint's rows) by its header's column names: the
/// four columns of every version, and moving_count when present (else, or "nan", -1).
/// Lines that do not parse are skipped (a checkpoint's rows end wherever a kill left them).
std::vector<MovedRow> read_moved_csv(const std::string& path);

/// The record with the most grains moving, for result.json: {"peak_moving_count", n} and,
/// when n > 0, {"peak_moving_t_s", t} (the earliest record with n). Empty when any row's
/// moving count is unknown (a run resumed from rows written before the column existed).
std::vector<std::pair<std::string, double>> moving_summary(const std::vector<MovedRow>& rows);

/// Stable hex digest of everything that determines a bed (for cache file names).
std::string bed_key(const PatchProtocol& protocol);

/// Stable hex digest of everything that determines a patch's result: the bed, the protocol,
/// the shortcuts and the drive (its value at 17 times). Names the encounter checkpoint, and
/// result.json carries it, so a finished result is reused only for the same inputs.
std::string encounter_key(const PatchProtocol& protocol, const std::function<Vec3(double)>& encounter, double t0,
                          double t1);

/// Build the protocol's bed into its cache unless it is there; returns its path. Call once
/// before running patches in parallel, so they share one bed instead of each building it.
/// `progress` hears the bed builder's lines (BedProgressFn) while a bed is being built.
std::string ensure_bed(const PatchProtocol& protocol, const std::string& work_dir, BedReport* report = nullptr,
                       const std::function<void(const std::string&)>& log = {},
                       const BedProgressFn& progress = {});

}  // namespace tidesurf::dem
