// Processes of one run under `mpirun`: rank, count, barrier and sums. Without MPI (or when not
// started by mpirun) one process is rank 0 of 1 and every call is a no-op.
#pragma once

#include <vector>

#include "framework/component.hpp"

namespace tidesurf::cli {

void ranks_init(int* argc, char*** argv);
void ranks_finalize();
/// End every rank of the job with `code` (MPI_Abort): a rank that fails must not leave the
/// others waiting at a barrier for ever. A no-op in a single process.
void ranks_abort(int code);
int rank();
int rank_count();
/// Set rank, folders and hooks on a run's context (rank > 0 writes private files to
/// DIR/.rank<k>/, shared work units to DIR).
void attach_ranks(RunContext& ctx);

}  // namespace tidesurf::cli
