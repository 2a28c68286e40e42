// One DEM patch as a unit of work: run the protocol for one facet of a tape, apply the
// resurfacing observer, and write DIR/patch_<facet>/ (moved.csv, particles.pvd, result.json).
// result.json is written last and atomically: its presence means the unit is finished, which
// is how a rerun skips it.
#pragma once

#include <string>

#include "components/dem/patch/patch_protocol.hpp"
#include "components/output/particles_vtp.hpp"
#include "components/surface/tape_format.hpp"

namespace tidesurf {

struct PatchUnitSpec {
  dem::PatchProtocol protocol;
  std::size_t facet = 0;
  std::string out_dir;              ///< the unit writes out_dir/patch_<facet>/
  double snapshot_interval = 0.0;   ///< s between particle snapshots (0: none, < 0: start and end only)
  double top_layer_factor = 3.0;    ///< observer: top layer depth in R_max
  /// The facet's, for result.json; max_slope_change_deg is the signed change of largest magnitude.
  double initial_slope_deg = 0, max_slope_change_deg = 0;
};

struct PatchUnitResult {
  std::size_t facet = 0;
  double resurfaced_pct = 0;
  long moved = 0;
  long counted = 0;
  double wall_s = 0;
  double first_motion_s = 0;  ///< first record with a moved grain (NaN: none moved)
  double most_moving_s = 0;   ///< record with the most grains moving (see motion_times; NaN: none moved)
  bool skipped = false;  ///< finished earlier: read back, not recomputed
};

/// Folder of a unit.
std::string patch_dir(const std::string& out_dir, std::size_t facet);
/// Digest of everything that determines a unit's result (dem::encounter_key of its drive, the
/// facet, the observer's top layer); result.json carries it.
std::string unit_key(const PatchUnitSpec& spec, const Tape& tape);
std::string unit_key(const PatchUnitSpec& spec, const FacetHistory& history);
/// Read a finished unit's result.json: false if absent, unreadable, or computed for other
/// inputs (its key is not `inputs_key`, unit_key()), so a changed parameter never returns a
/// stale result.
bool read_patch_result(const std::string& out_dir, std::size_t facet, const std::string& inputs_key,
                       PatchUnitResult* result);
/// Run (or skip, when finished) one unit. Throws dem::DemStabilityError, TapeError, ...
PatchUnitResult run_patch_unit(const PatchUnitSpec& spec, const Tape& tape, const dem::PatchCallbacks& callbacks = {});
/// The same with the facet's history alone (a study keeps only its units' histories in memory).
PatchUnitResult run_patch_unit(const PatchUnitSpec& spec, const FacetHistory& history,
                               const dem::PatchCallbacks& callbacks = {});

/// A snapshot of the particles for output's write_particles_vtp: positions, radii, velocities,
/// displacements from `start` (zero when it is empty) and whether each moved by more than
/// `threshold` radii.
ParticleSnapshot particle_snapshot(const dem::DemSystem& system, const std::vector<Vec3>& start, double threshold);

}  // namespace tidesurf
