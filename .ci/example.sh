#!/usr/bin/env bash
# The README's main-job command: install, build, then adapt a bundled input to the UGAWG polar-1
# metric (a curved 100:1 layer) and write the mesh, its quality report and a picture to ./out.
#   PASSES (default 3)  adaptation passes; each re-evaluates the analytic metric on the last mesh
#   H0     (default 0.001) layer size;  PLACEMENT (default orthogonal)
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/setup.sh
bash .ci/build.sh
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-out}
PASSES=${PASSES:-3}
H0=${H0:-0.001}
PLACEMENT=${PLACEMENT:-orthogonal}
cli="$BUILD_DIR/bin/metricalign"
mkdir -p "$OUT"

# UGAWG protocol: each pass's output, with the analytic metric re-evaluated at its points, is the
# next pass's input. The start mesh is the unit box as 10^3 hexahedra split into 6 tets each.
"$cli" analytic Data/box_10.vtu --kind polar-1 --h0 "$H0" --h 0.1 -o "$OUT/polar1_pass0.vtu"
for pass in $(seq 1 "$PASSES"); do
  "$cli" adapt "$OUT/polar1_pass$((pass - 1)).vtu" -o "$OUT/polar1_adapted.vtu" \
    --placement "$PLACEMENT" --json "$OUT/polar1_adapt_pass$pass.json" > /dev/null
  "$cli" analytic "$OUT/polar1_adapted.vtu" --kind polar-1 --h0 "$H0" --h 0.1 \
    -o "$OUT/polar1_pass$pass.vtu"
  python3 -c 'import json, sys; q = json.load(open(sys.argv[1]))
print("pass %s: %d tets, %.2f%% of edges in band, quality mean %.3f min %.3f, %.1f%% aligned, %.1f s" % (
    sys.argv[2], q["tets"], 100 * q["edges_in_band"], q["quality_mean"], q["quality_min"],
    100 * q["aligned_edge_fraction"], q["seconds_total"]))' "$OUT/polar1_adapt_pass$pass.json" "$pass"
done
cp "$OUT/polar1_pass$PASSES.vtu" "$OUT/polar1_mesh.vtu"
"$cli" quality "$OUT/polar1_mesh.vtu" --json "$OUT/polar1_quality.json" > /dev/null
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  pvpython Plugin/examples/render_alignment.py "$OUT/polar1_mesh.vtu" "$OUT/polar1_alignment.png" \
  --plugin "$BUILD_DIR/lib/paraview-5.11/plugins/MetricAlign/MetricAlign.so"
echo "wrote $OUT/polar1_mesh.vtu, $OUT/polar1_quality.json, $OUT/polar1_alignment.png"
