#!/usr/bin/env bash
# The full Apophis study (scenarios/apophis_2029_study.yaml) with a plain `mpirun` over a host
# list, no batch system. One rank per core listed in the host file:
#
#   printf 'node1 slots=64\nnode2 slots=64\n' > hosts      # Open MPI host file
#   HOSTFILE=hosts examples/cluster/apophis_study_mpirun.sh
#   RANKS=2 examples/cluster/apophis_study_mpirun.sh         # this machine only
#
# Every host must see the repository's build and OUT at the same path (a shared file system).
# Resume: run the same command again (same OUT): finished cases and patches are skipped, a
# patch cut off mid-way resumes from its last checkpoint. examples/cluster/README.md has the
# rank limit and the cost of one rank.
set -euo pipefail

ROOT=${TIDESURF_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
BIN=${TIDESURF_BIN:-$ROOT/build/release/tidesurf}
SCENARIO=${SCENARIO:-$ROOT/scenarios/apophis_2029_study.yaml}
OUT=${OUT:-$ROOT/out/apophis_2029_study}
read -r -a extra <<< "${EXTRA_SET:-}"
sets=(--set components.study.unit_threads=1)
for s in "${extra[@]}"; do sets+=(--set "$s"); done

[[ -x $BIN ]] || { echo "no tidesurf binary at $BIN (build it: scripts/build, with libopenmpi-dev present)" >&2; exit 2; }
command -v mpirun >/dev/null || { echo "mpirun not found (Debian: openmpi-bin, installed by scripts/setup)" >&2; exit 2; }

hosts=()
if [[ -n ${HOSTFILE:-} ]]; then
  [[ -r $HOSTFILE ]] || { echo "host file $HOSTFILE not readable" >&2; exit 2; }
  hosts=(--hostfile "$HOSTFILE")
  # Open MPI's host file: "name slots=N" per line; the ranks default to the sum of the slots.
  slots=$(awk '!/^[[:space:]]*(#|$)/ { n = 1; for (i = 2; i <= NF; ++i) if ($i ~ /^slots=/) { split($i, a, "="); n = a[2] } s += n } END { print s + 0 }' "$HOSTFILE")
  RANKS=${RANKS:-$slots}
fi
RANKS=${RANKS:-$(nproc)}
# As root (containers) Open MPI wants to be told; --oversubscribe only when asked for.
root_flags=()
[[ $(id -u) -eq 0 ]] && root_flags=(--allow-run-as-root)
[[ -n ${OVERSUBSCRIBE:-} ]] && root_flags+=(--oversubscribe)

echo "tidesurf study: $RANKS ranks, scenario $SCENARIO, output $OUT, $(date -u)"
# One thread per rank (-x passes the variable to every host).
OMP_NUM_THREADS=1 mpirun "${root_flags[@]}" "${hosts[@]}" -np "$RANKS" --bind-to core -x OMP_NUM_THREADS \
  "$BIN" run "$SCENARIO" --out "$OUT" "${sets[@]}"
echo "tidesurf study: finished $(date -u); results in $OUT"
