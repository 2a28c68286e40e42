#!/usr/bin/env bash
# Do two builds of the DEM engine compute the same bits? Runs each dem_tools on the same beds
# (at rest and sliding under DEM_TOOLS_SIDEWAYS, one k_n and the seed contact, 1 and 2 threads)
# and compares the state hashes they print (FNV-1a of every position, velocity and spin).
#   bench/dem_vs_lammps/same_bits.sh OLD_DEM_TOOLS NEW_DEM_TOOLS BED... [-- STEPS]
# Exit 0 when every case gives the same hash in both; the table of cases goes to stdout.
set -euo pipefail
old=$1 new=$2
shift 2
beds=() steps=1500
while (($#)); do
  if [[ $1 == -- ]]; then steps=$2; break; fi
  beds+=("$1")
  shift
done
((${#beds[@]})) || { echo "usage: $0 OLD NEW BED... [-- STEPS]" >&2; exit 2; }
hash_of() {  # tool cmd bed sideways threads
  DEM_TOOLS_SIDEWAYS=$4 OMP_NUM_THREADS=$5 "$1" "$2" "$3" "$steps" "$5" | grep -o "state=[0-9a-f]*" || echo "state=none"
}
differ=0 cases=0
for bed in "${beds[@]}"; do
  for side in 0 2e-4; do for cmd in run run-seed; do for th in 1 2; do
    a=$(hash_of "$old" $cmd "$bed" $side $th) b=$(hash_of "$new" $cmd "$bed" $side $th)
    cases=$((cases + 1))
    [[ $a == "$b" && $a != state=none ]] || differ=$((differ + 1))
    echo "$(basename "$bed") sideways=$side $cmd threads=$th old $a new $b $([[ $a == "$b" ]] && echo same || echo DIFFERENT)"
  done; done; done
done
echo "$cases cases, $differ different"
((differ == 0))
