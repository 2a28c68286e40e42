#include "apps/ranks.hpp"

#include <cstdlib>
#include <filesystem>
#include <string>

#ifdef TIDESURF_HAVE_MPI
#include <mpi.h>
#endif

namespace tidesurf::cli {

namespace {
bool g_mpi = false;
int g_rank = 0, g_size = 1;
}  // namespace

void ranks_init(int* argc, char*** argv) {
#ifdef TIDESURF_HAVE_MPI
  // Only under a launcher: a plain `tidesurf run` must not pay for (or depend on) MPI start-up.
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK")) {
    MPI_Init(argc, argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &g_size);
    g_mpi = true;
  }
#else
  (void)argc;
  (void)argv;
#endif
}

void ranks_finalize() {
#ifdef TIDESURF_HAVE_MPI
  if (g_mpi) MPI_Finalize();
#endif
}

void ranks_abort(int code) {
#ifdef TIDESURF_HAVE_MPI
  if (g_mpi && g_size > 1) MPI_Abort(MPI_COMM_WORLD, code);
#else
  (void)code;
#endif
}

int rank() { return g_rank; }
int rank_count() { return g_size; }

void attach_ranks(RunContext& ctx) {
  ctx.rank = g_rank;
  ctx.ranks = g_size;
  ctx.shared_dir = ctx.out_dir;
  if (g_rank > 0) {
    ctx.out_dir = ctx.shared_dir + "/.rank" + std::to_string(g_rank);
    ctx.quiet = true;
  }
#ifdef TIDESURF_HAVE_MPI
  if (g_mpi) {
    ctx.barrier = [] { MPI_Barrier(MPI_COMM_WORLD); };
    ctx.all_sum = [](std::vector<double>& v) {
      MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    };
    return;
  }
#endif
  ctx.barrier = [] {};
  ctx.all_sum = [](std::vector<double>&) {};
}

}  // namespace tidesurf::cli
