// Independent units of work (DEM patches) run over the threads of one machine and the ranks of
// an mpirun job, resumably: a unit that is_finished() (its result file exists, written last and
// atomically) is not run again, so a killed job restarts where it stopped. Units are split
// round-robin over ranks (unit k on rank k % ranks); each rank runs its unfinished ones
// `threads` at a time, then every rank waits at the barrier so that all results are there.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace tidesurf {

struct WorkUnitsOptions {
  std::string label = "units";  ///< progress line and log prefix
  int threads = 1;              ///< units at once on this rank (>= 1)
  int rank = 0, ranks = 1;
  std::function<void()> barrier;  ///< wait for every rank (empty: one process)
  bool quiet = false;
  /// Expected wall seconds of one unit on one thread (0: unknown), e.g. a cost estimate: the
  /// progress line's time left until the first unit has finished, then the finished units'
  /// mean takes over (either raised to the longest running unit's time so far).
  double unit_seconds = 0;
  std::string unit_basis = "estimated";  ///< where unit_seconds comes from, for the progress line
  /// Called once before the first unit of this rank runs (e.g. build a shared bed), with a
  /// progress callback for its own lines; skipped when this rank has nothing to run.
  std::function<void(const std::function<void(const std::string&)>& progress)> before_first;
};

struct WorkUnitsReport {
  std::size_t total = 0;
  std::size_t finished_before = 0;  ///< finished earlier, or another rank's
  std::size_t ran = 0;              ///< run to the end here, now
  std::size_t failed = 0;
  std::vector<std::string> errors;  ///< "what: why", one per failed unit
  double wall_s = 0;
  int threads = 1;                  ///< threads actually used
};

/// Run units 0..count-1. `describe(k)` names unit k in error messages. Exceptions of run(k)
/// are caught and reported (the other units go on); the caller decides what a failure means.
WorkUnitsReport run_work_units(std::size_t count, const std::function<bool(std::size_t)>& is_finished,
                               const std::function<void(std::size_t)>& run,
                               const std::function<std::string(std::size_t)>& describe, const WorkUnitsOptions& options);

/// Wall seconds until `queued` units not yet started and the running ones (each running for
/// `running_s[i]` s) have finished on `threads` threads, every unit taking `unit_s` (a unit
/// past that is taken to end now): the schedule of equal units, each started on the first free
/// thread. NaN when unit_s is not > 0.
double work_units_left_s(std::size_t queued, const std::vector<double>& running_s, double unit_s, int threads);

/// Units of this rank still to run: k % ranks == rank and not is_finished(k).
std::vector<std::size_t> units_to_run(std::size_t count, int rank, int ranks,
                                      const std::function<bool(std::size_t)>& is_finished);

}  // namespace tidesurf
