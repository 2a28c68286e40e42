// Deterministic failure points for the resume tests: a process dies as `kill -9` would at a
// named point when the environment asks for it, instead of a test killing it on a clock.
//   TIDESURF_TEST_KILL_AFTER_UNITS=N        after the N-th work unit of the process has finished
//   TIDESURF_TEST_KILL_AT_CHECKPOINT=NAME   right after the first checkpoint NAME is written
//                                           (prepare, encounter: the DEM patch's stages)
#pragma once

#include <string>

namespace tidesurf {

/// SIGKILL this process if TIDESURF_TEST_KILL_AFTER_UNITS is set and `units_done` reached it.
void test_kill_after_units(unsigned long units_done);
/// SIGKILL this process if TIDESURF_TEST_KILL_AT_CHECKPOINT names `checkpoint`.
void test_kill_at_checkpoint(const std::string& checkpoint);

}  // namespace tidesurf
