#!/bin/sh
# Geometry sweep (prints figures; not a test): the mesher on curved and multi-region domains it
# was not tuned on, with analytic and solution-derived (Hessian) metrics, both placements. Each
# output is checked for validity (geometries/check_output.py) and summarised from its --json:
# tets (and the count the metric predicts), edges in band, quality mean/min, metric length
# range, aligned share, orthogonality median, user CPU seconds and peak RSS of `metricalign adapt`.
# Usage: Testing/Benchmarks/bench_geometries.sh BUILD_DIR [OUT_DIR]   (needs pvpython)
set -eu
build=${1:?usage: bench_geometries.sh BUILD_DIR [OUT_DIR]}
out=${2:-bench_geometries_results}
here=$(cd "$(dirname "$0")" && pwd)
cli="$build/bin/metricalign"
mkdir -p "$out"

# Domains: 12^3 and 30^3 box grids mapped onto curved shapes, and 8^3 hexes with two regions.
"$cli" box 12 -o "$out/box12.vtu" > /dev/null
"$cli" box 30 -o "$out/box30.vtu" > /dev/null
pvpython "$here/geometries/make_domain.py" "$out/box12.vtu" annulus "$out/annulus.vtu"
pvpython "$here/geometries/make_domain.py" "$out/box30.vtu" twist "$out/twist30.vtu" --field
pvpython "$here/geometries/make_domain.py" "$out/box12.vtu" hex-regions "$out/hex.vtu"
"$cli" analytic "$out/annulus.vtu" --kind polar-1 --h0 0.005 -o "$out/annulus-polar1.vtu" > /dev/null
"$cli" analytic "$out/hex.vtu" --kind cube-linear --h0 0.005 -o "$out/hex-cubelinear.vtu" > /dev/null
"$cli" metric "$out/twist30.vtu" --field u --complexity 6000 -o "$out/twist-hessian.vtu" > /dev/null
"$cli" analytic "$out/twist30.vtu" --kind uniform --h 0.15 -o "$out/twist-coarsen.vtu" > /dev/null

printf '%-16s %-10s %7s %8s %6s %6s %7s %-11s %6s %6s %7s %6s  %s\n' case placement tets predicted band Qmean Qmin len align orth "user s" "MB" validity
for name in annulus-polar1 hex-cubelinear twist-hessian twist-coarsen; do
  for placement in standard orthogonal; do
    base="$out/$name.$placement"
    /usr/bin/time -f "%U %M" -o "$base.time" "$cli" adapt "$out/$name.vtu" -o "$base.vtu" \
      --placement "$placement" --json "$base.json" > "$base.log" 2>&1 || { echo "$name $placement: adapt failed (see $base.log)"; continue; }
    validity=$(pvpython "$here/geometries/check_output.py" "$out/$name.vtu" "$base.vtu" 2>/dev/null | grep -E "VALID" | head -1)
    python3 - "$base.json" "$base.time" "$name" "$placement" "$validity" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
a = d["adapt"]
user, kb = open(sys.argv[2]).read().split()[-2:]
print("%-16s %-10s %7d %8d %5.1f%% %6.3f %7.4f %5.2f-%-5.2f %5.1f%% %5.1f %7.2f %6d  %s" % (
    sys.argv[3], sys.argv[4], d["tets"], a["predicted_tets"], 100 * d["edges_in_band"], d["quality_mean"],
    d["quality_min"], d["edge_length_min"], d["edge_length_max"], 100 * d["aligned_edge_fraction"],
    d["orthogonality_median_deg"], float(user), int(kb) // 1024, sys.argv[5]))
PY
  done
done
