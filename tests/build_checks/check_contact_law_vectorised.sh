#!/usr/bin/env bash
# The DEM contact law's common-case loop (contact_law_common) must compile to packed vector
# code where the CPU has AVX2: on 12-21 it had silently run scalar for days on an AVX2 host
# (-ftrapping-math kept its selects as branches; docs/performance.md). This checks the code the
# compiler generated, not a speed. Exit 77 (skipped) without AVX2 or a native build.
#   check_contact_law_vectorised.sh LIBTIDESURF_DEM_ENGINE.a NATIVE(ON|OFF)
set -euo pipefail
lib=$1 native=$2
[[ $native == ON ]] || { echo "skipped: built without -march=native (TIDESURF_NATIVE=OFF)"; exit 77; }
grep -qw avx2 /proc/cpuinfo 2>/dev/null || { echo "skipped: this CPU has no AVX2"; exit 77; }
command -v objdump >/dev/null || { echo "skipped: objdump not found (binutils)"; exit 77; }
body=$(objdump -d --no-show-raw-insn "$lib" | awk '/<_ZN8tidesurf3dem12_GLOBAL__N_118contact_law_common.*>:$/ {p = 1; next} p && /^$/ {p = 0} p')
[[ -n $body ]] || { echo "FAIL: contact_law_common not found in $lib (renamed? update this check)"; exit 1; }
packed=$(grep -cE "v(sqrt|div)pd" <<<"$body" || true)
scalar=$(grep -cE "v(sqrt|div)sd" <<<"$body" || true)
echo "contact_law_common: $packed packed and $scalar scalar square roots and divisions"
(( packed > 0 )) || { echo "FAIL: the contact law compiled to scalar code (g++ -fopt-info-vec-missed on dem_system.cpp says why)"; exit 1; }
