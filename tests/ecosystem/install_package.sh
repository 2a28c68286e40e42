#!/usr/bin/env bash
# ctest install_package: `cmake --install` into a fresh prefix, then a project outside the
# sources (examples/downstream) is configured and built against it with find_package(tidesurf);
# it adds gravity.uniform_sphere and runs a scenario with it. Checks:
#   - the installed tree: bin/tidesurf, libtidesurf.so, headers, config + version files,
#     scenarios, data, plot scripts; the installed binary runs an installed scenario;
#   - the downstream binary knows the new type (describe) and every built-in one;
#   - its run: facets.csv's potential is the homogeneous sphere's inside it, GM (3R^2 - r^2)/(2R^3),
#     at every facet centroid to 1e-8 (facets.csv prints 9 digits), and its field outside
#     (`field`, 17 digits) is U = GM / r, |a| = GM / r^2 to 1e-12,
#     with GM = G rho V of the icosahedron (V = 5/12 (3 + sqrt 5) e^3, e its edge) and R the
#     volume-equivalent radius (the component's default);
#   - the installed Python package imports from the prefix and finds the installed plot
#     scripts (when it was built).
# usage: install_package.sh SOURCE_DIR BUILD_DIR WORK_DIR [COMPILER_LAUNCHER]
set -euo pipefail
src=$1 build=$2 work=$3 launcher=${4:-}
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
log=$work/log.txt
step() { echo "== $*"; }
fail() { echo "FAIL: $*"; [[ -f $log ]] && tail -30 "$log"; exit 1; }

step "cmake --install $build --prefix $prefix"
cmake --install "$build" --prefix "$prefix" >"$log" 2>&1 || fail "cmake --install"
for f in bin/tidesurf lib/libtidesurf.so lib/libtidesurf_cli.so lib/cmake/tidesurf/tidesurfConfig.cmake \
         lib/cmake/tidesurf/tidesurfConfigVersion.cmake lib/cmake/tidesurf/tidesurfTargets.cmake \
         include/tidesurf/framework/registry.hpp include/tidesurf/components/gravity/gravity_component_base.hpp \
         include/tidesurf/apps/cli.hpp share/tidesurf/scenarios/apophis_2029_trajectory.yaml \
         share/tidesurf/data/shapes/apophis_brozovic2018.obj share/tidesurf/scripts/plots/slope_figures.py; do
  [[ -e $prefix/$f ]] || fail "not installed: $f"
done
echo "installed: $(find "$prefix" -type f | wc -l) files, $(du -sh "$prefix" | cut -f1)"

step "installed binary runs an installed scenario"
"$prefix/bin/tidesurf" run "$prefix/share/tidesurf/scenarios/apophis_2029_trajectory.yaml" --out "$work/traj" \
  >"$log" 2>&1 || fail "installed tidesurf run"
grep -q "perigee" "$log" && grep "perigee" "$log" | head -2
[[ -s $work/traj/trajectory.csv ]] || fail "no trajectory.csv"

step "configure and build examples/downstream against $prefix"
cfg=(-S "$src/examples/downstream" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release)
[[ -n $launcher ]] && cfg+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
t0=$(date +%s)
cmake "${cfg[@]}" >"$log" 2>&1 || fail "downstream configure"
grep -q "tidesurf_DIR:PATH=$prefix/lib/cmake/tidesurf" "$work/build/CMakeCache.txt" || fail "found another tidesurf"
cmake --build "$work/build" -j2 >>"$log" 2>&1 || fail "downstream build"
echo "configured and built in $(($(date +%s) - t0)) s"
exe=$work/build/tidesurf-sphere

step "the new component is registered beside the built-in ones"
"$exe" describe gravity.uniform_sphere >"$log" 2>&1 || fail "describe gravity.uniform_sphere"
grep -q "radius" "$log" || fail "describe does not list radius"
"$exe" describe >"$log" 2>&1
for t in gravity.uniform_sphere gravity.polyhedron body.shape surface.acceleration; do
  grep -q "$t" "$log" || fail "describe lists no $t"
done

step "run examples/downstream/sphere.yaml with it"
"$exe" run "$src/examples/downstream/sphere.yaml" --out "$work/run" >"$log" 2>&1 || fail "downstream run"
cat "$log"
printf 'x_m,y_m,z_m\n3000,0,0\n0,-2500,1000\n1200,1300,-1400\n' >"$work/points.csv"
"$exe" field "$src/examples/downstream/sphere.yaml" --points "$work/points.csv" --out "$work/field.csv" \
  >"$log" 2>&1 || fail "downstream field"
grep -q uniform_sphere "$log" || fail "field did not use uniform_sphere: $(cat "$log")"

python3 - "$work" <<'EOF' || fail "downstream results"
import csv, math, sys
work = sys.argv[1]
def rows(p):
    with open(p) as f:
        return list(csv.DictReader(f))
G, rho = 6.67430e-11, 2000.0
edge = 1000.0 / math.sin(2 * math.pi / 5)        # circumradius 1 km
V = 5 / 12 * (3 + math.sqrt(5)) * edge**3
GM = G * rho * V
R = (3 * V / (4 * math.pi)) ** (1 / 3)            # the default radius: volume-equivalent
facets = rows(f"{work}/run/facets.csv")
worst = 0.0
for f in facets:
    c = [float(f[k]) for k in ("cx_m", "cy_m", "cz_m")]
    r = math.sqrt(sum(x * x for x in c))
    U = float(f["potential_m2ps2"])
    worst = max(worst, abs(U / (GM * (3 * R * R - r * r) / (2 * R**3)) - 1))
print(f"{len(facets)} facets: U = GM (3R^2 - r^2)/(2R^3) at the centroids within {worst:.1e} (R = {R:.3f} m)")
assert len(facets) == 20 and worst < 1e-8, worst  # facets.csv prints 9 significant digits
worst = 0.0
for p in rows(f"{work}/field.csv"):
    x = [float(p[k]) for k in ("x_m", "y_m", "z_m")]
    r = math.sqrt(sum(v * v for v in x))
    a = math.sqrt(sum(float(p[k]) ** 2 for k in ("ax_mps2", "ay_mps2", "az_mps2")))
    worst = max(worst, abs(a * r * r / GM - 1), abs(float(p["U_m2ps2"]) * r / GM - 1))
print(f"outside: |a| r^2 and U r = G rho V = {GM:.9e} m^3/s^2 within {worst:.1e}")
assert worst < 1e-12, worst
EOF

pydir=$(find "$prefix" -type d -path "*dist-packages/tidesurf" | head -1)
if [[ -n $pydir ]]; then
  step "the installed Python package"
  PYTHONPATH=$(dirname "$pydir") "${TIDESURF_TEST_PYTHON:-python3}" -c "
import tidesurf, sys
assert tidesurf.__file__.startswith(sys.argv[1]), tidesurf.__file__
# the figure scripts of the installed tree, found beside the installed libtidesurf.so
assert tidesurf.plots_dir() == sys.argv[1] + '/share/tidesurf/scripts/plots', tidesurf.plots_dir()
print('import tidesurf from', tidesurf.__file__, '-', tidesurf.version(), '-', len(tidesurf.describe()), 'types')
" "$prefix" || fail "import the installed tidesurf"
else
  echo "(no Python package installed: pybind11 was not found at configure time)"
fi
echo "install_package: all checks passed"
