#!/usr/bin/env bash
# Copy the figures a response-table study drew into docs/ (issue 16 item 2), with their provenance.
#
#   scripts/plots/publish_table_figures.sh RUN_DIR [DEST]
#
# RUN_DIR is the output folder of a study run over orientations, e.g. of
#   build/release/tidesurf run scenarios/apophis_2029_table.yaml --out out/table_final
# (with every patch in the store this computes no patch: dynamics, maps and figures only).
# DEST defaults to docs/figures/apophis_2029. The study draws every figure itself with
# scripts/plots/*.py; this script only copies them under stable names and writes DEST/README.md
# saying which run, which table (patches, interim or not, engine, DEM digest) and which command.
set -euo pipefail
run=${1:?usage: publish_table_figures.sh RUN_DIR [DEST]}
dest=${2:-docs/figures/apophis_2029}
table="$run/response/response.json"
[[ -f "$table" ]] || { echo "publish_table_figures: $table not found: RUN_DIR must be a finished study run" >&2; exit 2; }

# stable name in DEST <- file in RUN_DIR
figures=(
  "bins.png:response/bins.png"
  "motion_times.png:response/motion_times.png"
  "map_x.png:x/resurfacing_map.png"
  "map_y.png:y/resurfacing_map.png"
  "map_z.png:z/resurfacing_map.png"
  "orientations.png:orientations.png"
  "probability_ge3.png:resurfacing_probability.png"
  "mean_over_orientations.png:resurfacing_mean.png"
)
for f in "${figures[@]}"; do
  src="$run/${f#*:}"
  [[ -f "$src" ]] || { echo "publish_table_figures: $src not found (was the run a sweep over x, y, z and the random orientations?)" >&2; exit 2; }
done
mkdir -p "$dest"
for f in "${figures[@]}"; do cp "$run/${f#*:}" "$dest/${f%%:*}"; done

# Provenance from the table's own record (python3 with json only).
/usr/bin/env python3 - "$table" "$run" "$dest" "${figures[@]}" <<'EOF'
import csv, json, os, sys
table, run, dest, figs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
t = json.load(open(table))
rows = list(csv.DictReader(open(os.path.join(os.path.dirname(table), "patches.csv"))))
moved = sum(1 for r in rows if float(r.get("moved_count") or 0) > 0)
lines = [
    "# Figures of the Apophis 2029 response table",
    "",
    "Copied by `scripts/plots/publish_table_figures.sh " + run + "` from the run's own figures",
    "(the study draws them with scripts/plots/*.py). The table:",
    "",
    f"- patches: {len(rows)} ({moved} of them moved grains)",
    f"- interim: {'yes (finished_only: the finished patches only, not a result)' if t.get('interim') else 'no'}",
    f"- the run's tidesurf: {t.get('engine', '?')}; DEM digest {t.get('dem_digest', '?')} "
    "(each patch's own engine: its result.json, data/response/apophis_2029/README.md)",
    f"- written: {t.get('date_utc', '?')}",
    f"- command: `{t.get('command_line', '?')}`",
    "",
    "| figure | from |",
    "| --- | --- |",
]
lines += [f"| {f.split(':', 1)[0]} | `{run}/{f.split(':', 1)[1]}` |" for f in figs]
open(os.path.join(dest, "README.md"), "w").write("\n".join(lines) + "\n")
EOF
echo "publish_table_figures: ${#figures[@]} figures from $run into $dest (README.md: provenance)"
