#!/usr/bin/env bash
# Side-by-side throughput of tidesurf's DEM and LAMMPS 'pair_style granular' on the same
# settled bed, 1 and 2 cores, runs alternated, best of 3; our rate with the seed's contact
# (k_n per pair, dem.patch's default) on the same grains beside it.
# usage: [BUILD=build/release] [CORES="1 2"] [ORDER=as-is] bench/dem_vs_lammps/run.sh [BED.bin] [STEPS]
#   BED.bin defaults to build/dem_bench_bed.bin (made by bench_dem on first use). Use a poured
#   bed (one dem.patch built: out/bed_cache/bed_<key>.bed) for numbers that hold for real runs:
#   the documented bench bed is 9 identical tiles, whose repetition the branch predictor
#   learns (docs/performance.md). Our grains are renumbered in space first, as build_bed
#   delivers them (ORDER=as-is keeps the file's order); LAMMPS sorts its atoms itself.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bed=${1:-$root/build/dem_bench_bed.bin}
steps=${2:-2000}
work=${WORK:-$root/build/dem_vs_lammps}
mkdir -p "$work"
command -v lmp >/dev/null || { echo "lmp not found: apt-get install -y --no-install-recommends lammps"; exit 1; }

# The tool is a CMake target with the build's flags: BUILD=<folder> picks the build (one
# configured with -DTIDESURF_NATIVE=OFF gives the generic x86-64 baseline).
build=${BUILD:-$root/build/release}
cmake --build "$build" --target dem_tools
cp "$build/bench/dem_tools" "$work/dem_tools"
"$work/dem_tools" export "$bed" "$work/bed.data" > "$work/constants.sh"
# shellcheck disable=SC1091
source "$work/constants.sh"
sed -e "s|@DATA@|$work/bed.data|" -e "s|@KN@|$KN|g" -e "s|@KT@|$KT|g" \
    -e "s|@XGAMMAT@|$XGAMMAT|g" -e "s|@MUS@|$MUS|g" -e "s|@KROLL@|$KROLL|g" \
    -e "s|@GAMMAROLL@|$GAMMAROLL|g" -e "s|@MUROLL@|$MUROLL|g" -e "s|@DT@|$DT|" \
    -e "s|@STEPS@|$steps|" "$here/in.granular.template" > "$work/in.granular"
echo "bed: $N spheres, $CONTACTS contacts, dt = $DT s, k_n = $KN N/m, $steps steps"

best() { sort -g | tail -1; }
declare -A rate
for trial in 1 2 3; do
  for np in ${CORES:-1 2}; do
    # libgomp's default waiting (spin a while, then sleep), as tidesurf runs for users: on
    # the idle machine 1.72x on 2 threads, against 1.50x with OMP_WAIT_POLICY=passive. On an
    # oversubscribed machine set OMP_WAIT_POLICY=passive: spinning threads then stall each
    # other at every barrier (measured: 0.2 M vs 6.5 M particle-steps/s with 2 threads).
    r=$(OMP_NUM_THREADS=$np "$work/dem_tools" run "$bed" "$steps" "$np" "${ORDER:-sorted}" | sed 's/.*rate=\([^ ]*\).*/\1/')
    rate[ours_$np]="${rate[ours_$np]:-} $r"
    # Our rate with the seed's contact (k_n per pair) on the same grains, beside: LAMMPS's
    # pair_style takes one k_n, so the ratio is taken at the constant k_n above.
    rs=$(OMP_NUM_THREADS=$np "$work/dem_tools" run-seed "$bed" "$steps" "$np" | sed 's/.*rate=\([^ ]*\).*/\1/')
    rate[seed_$np]="${rate[seed_$np]:-} $rs"
    (cd "$work" && OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np "$np" \
       lmp -in in.granular -log "$work/lammps_$np.log" -screen none >/dev/null)
    loop=$(grep "Loop time" "$work/lammps_$np.log" | tail -1)
    t=$(echo "$loop" | awk '{print $4}')
    l=$(python3 -c "print($N*$steps/$t)")
    rate[lammps_$np]="${rate[lammps_$np]:-} $l"
    cpu=$(grep "CPU use" "$work/lammps_$np.log" | tail -1)
    echo "trial $trial np=$np: tidesurf $r (seed contact $rs), LAMMPS $l particle-steps/s ($loop; $cpu)"
  done
done
for np in ${CORES:-1 2}; do for k in ours_$np seed_$np lammps_$np; do
  echo "best of 3, $k: $(echo ${rate[$k]} | tr ' ' '\n' | best) particle-steps/s"
done; done
