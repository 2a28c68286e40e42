#!/usr/bin/env bash
# examples/cluster/ at a tiny size: the mpirun host-list script runs a 2-case study with a
# 3-patch response table on 2 local ranks, a rerun skips both cases and the table; the Slurm
# script, through a stand-in `srun` (mpirun underneath), resumes it after a simulated kill and
# refuses a launcher that starts no ranks.
# usage: cluster_scripts.sh SOURCE_DIR TIDESURF_BINARY WORK_DIR
set -euo pipefail
src=$1 bin=$2 work=$3
command -v mpirun >/dev/null || { echo "SKIP: mpirun not installed (scripts/setup installs openmpi-bin)"; exit 77; }
rm -rf "$work" && mkdir -p "$work/bin"
sed "s|@SRC@|$src|g; s|@WORK@|$work|g" "$src/tests/ecosystem/tiny_study.yaml" > "$work/tiny.yaml"
fail() { echo "FAIL: $*"; exit 1; }
# Each launch gets 5 minutes (a tiny study takes seconds): a hung rank fails the test with
# its log instead of running into ctest's timeout with nothing printed.
launch() {
  local log=$1; shift
  local rc=0
  timeout --kill-after=10 300 "$@" > "$log" 2>&1 || rc=$?
  if [[ $rc -eq 124 || $rc -eq 137 ]]; then cat "$log"; fail "hung for 5 minutes: $*"; fi
  return $rc
}
export TIDESURF_BIN=$bin SCENARIO=$work/tiny.yaml OVERSUBSCRIBE=1

OUT=$work/hosts RANKS=2 launch "$work/first.log" "$src/examples/cluster/apophis_study_mpirun.sh" || { cat "$work/first.log"; fail "mpirun script"; }
[[ -s $work/hosts/response/bins.csv && -s $work/hosts/response/patches.csv ]] || { cat "$work/first.log"; fail "no response table"; }
for c in x y; do
  [[ -s $work/hosts/$c/summary.json ]] || { cat "$work/first.log"; fail "case $c has no summary"; }
done
# rank 0 runs units 0 and 2 of the round-robin split, rank 1 unit 1
grep -q "response table, round 0: 3 patches, 1 finished earlier or on other ranks, 2 to run here" "$work/first.log" \
  || { cat "$work/first.log"; fail "the patches were not split over 2 ranks"; }
[[ -d $work/hosts/x/.rank1 ]] || fail "no rank 1 folder: MPI did not start 2 ranks"
OUT=$work/hosts RANKS=2 launch "$work/second.log" "$src/examples/cluster/apophis_study_mpirun.sh" || { cat "$work/second.log"; fail "rerun"; }
[[ $(grep -c "finished earlier with the same inputs, skipped" "$work/second.log") -eq 2 ]] \
  || { cat "$work/second.log"; fail "the rerun did not skip both finished cases"; }
grep -q "response table .* finished earlier .*3 patches, 0 computed" "$work/second.log" \
  || { cat "$work/second.log"; fail "the rerun recomputed the finished table"; }

# A stand-in srun: takes --ntasks=N, ignores the other srun options, starts N ranks with mpirun.
cat > "$work/bin/srun" <<'SH'
#!/usr/bin/env bash
n=1
while [[ $1 == --* ]]; do [[ $1 == --ntasks=* ]] && n=${1#--ntasks=}; shift; done
exec mpirun --allow-run-as-root --oversubscribe -np "$n" "$@"
SH
chmod +x "$work/bin/srun"
# The Slurm script resumes the same study after a kill mid-table (response.json not yet
# written, one patch's result missing): the cases are skipped, the one patch is recomputed and
# the table ends with the same bins.
cp "$work/hosts/response/bins.csv" "$work/bins.csv"
rm "$work/hosts/response/response.json"
victim=$(ls -d "$work"/hosts/response/units/y/patch_* | head -1)
rm "$victim/result.json"
PATH=$work/bin:$PATH SLURM_NTASKS=2 OUT=$work/hosts launch "$work/slurm.log" bash "$src/examples/cluster/apophis_study.slurm" \
  || { cat "$work/slurm.log"; fail "slurm script"; }
[[ $(grep -c "finished earlier with the same inputs, skipped" "$work/slurm.log") -eq 2 ]] || { cat "$work/slurm.log"; fail "cases not skipped"; }
grep -q "response table, round 0: 3 patches, [23] finished earlier or on other ranks, [01] to run here" "$work/slurm.log" \
  || { cat "$work/slurm.log"; fail "the table did not resume from its finished patches"; }
grep -q "3 patches, 1 computed in this run" "$work/slurm.log" || { cat "$work/slurm.log"; fail "not exactly one patch recomputed"; }
[[ -s $victim/result.json ]] || fail "the lost patch was not recomputed"
cmp -s "$work/bins.csv" "$work/hosts/response/bins.csv" || fail "the resumed table's bins differ"

# A launcher without MPI ranks is refused before any work (exit 2, says what to set).
printf '#!/usr/bin/env bash\nwhile [[ $1 == --* ]]; do shift; done\nexec env -u PMIX_RANK "$@"\n' > "$work/bin/srun"
set +e
PATH=$work/bin:$PATH SLURM_NTASKS=2 OUT=$work/norank launch "$work/norank.log" bash "$src/examples/cluster/apophis_study.slurm"
rc=$?
set -e
[[ $rc -eq 2 ]] && grep -q "SRUN_MPI=pmix" "$work/norank.log" || { cat "$work/norank.log"; fail "a rank-less launcher was not refused (rc $rc)"; }
[[ ! -e $work/norank ]] || fail "the refused launch wrote output"
echo "PASS: cluster scripts (2 ranks, rerun skips, Slurm script resumes a killed table, rank-less launcher refused)"
