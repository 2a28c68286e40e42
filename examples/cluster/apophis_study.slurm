#!/usr/bin/env bash
# The full Apophis study (scenarios/apophis_2029_study.yaml: 33 orientations x 655 DEM patches)
# as a Slurm batch job, one MPI rank per core. Submit from the repository root:
#
#   sbatch examples/cluster/apophis_study.slurm
#   sbatch --ntasks=458 examples/cluster/apophis_study.slurm     # about the most ranks it can use
#
# Resume: submit the same script again (same OUT). Finished sweep cases and finished patches
# (their result.json) are skipped; a patch cut off mid-way resumes from its last checkpoint
# (every 10 min of wall time). So a job killed by its time limit loses at most ~10 min per rank,
# and the number of ranks may change between submissions. examples/cluster/README.md has the
# rank limit and the cost of one rank.
#
#SBATCH --job-name=tidesurf-apophis
#SBATCH --ntasks=229                 # rounds of ~197 and ~458 patches: 1 + 2 patch times
#SBATCH --cpus-per-task=1            # one core per rank: each rank runs one patch at a time
#SBATCH --mem-per-cpu=1G             # a full-size patch peaks at 86 MB (docs/performance.md)
#SBATCH --time=2-00:00:00
#SBATCH --output=tidesurf-apophis-%j.log
set -euo pipefail

ROOT=${TIDESURF_ROOT:-${SLURM_SUBMIT_DIR:-$(pwd)}}
BIN=${TIDESURF_BIN:-$ROOT/build/release/tidesurf}
SCENARIO=${SCENARIO:-$ROOT/scenarios/apophis_2029_study.yaml}
OUT=${OUT:-$ROOT/out/apophis_2029_study}   # must be on a file system every node sees
# Extra overrides, e.g. EXTRA_SET="components.study.contact_law=seed_table"
read -r -a extra <<< "${EXTRA_SET:-}"
sets=(--set components.study.unit_threads=1)
for s in "${extra[@]}"; do sets+=(--set "$s"); done

[[ -x $BIN ]] || { echo "no tidesurf binary at $BIN (build it: scripts/build, with libopenmpi-dev present)" >&2; exit 2; }
# One thread per rank: the DEM and OpenMP loops must not spread over cores other ranks own.
export OMP_NUM_THREADS=1 OMP_PROC_BIND=false

# Which launcher: srun when it can start MPI programs, else mpirun inside the allocation.
# tidesurf starts MPI only when it sees a launcher's environment (PMIX_RANK, PMI_SIZE or
# OMPI_COMM_WORLD_SIZE); without one every task would run the whole study as rank 0 of 1.
LAUNCH=${LAUNCH:-srun}
if [[ $LAUNCH == srun ]]; then
  launch=(srun --ntasks="${SLURM_NTASKS:-1}" --cpus-per-task=1 --cpu-bind=cores ${SRUN_MPI:+--mpi=$SRUN_MPI})
else
  launch=(mpirun -np "${SLURM_NTASKS:-1}" --bind-to core)
fi
seen=$("${launch[@]}" bash -c 'echo "${PMIX_RANK:-${PMI_RANK:-${OMPI_COMM_WORLD_RANK:-none}}}"' | sort -u | tr '\n' ' ')
if [[ $seen == *none* ]]; then
  echo "the launcher (${launch[*]}) starts tasks without MPI ranks (saw: $seen);" \
       "set SRUN_MPI=pmix (or pmi2, see 'srun --mpi=list') or LAUNCH=mpirun" >&2
  exit 2
fi

echo "tidesurf study: ${SLURM_NTASKS:-1} ranks, scenario $SCENARIO, output $OUT, $(date -u)"
"${launch[@]}" "$BIN" run "$SCENARIO" --out "$OUT" "${sets[@]}"
echo "tidesurf study: finished $(date -u); results in $OUT (orientations.csv, <case>/summary.json)"
