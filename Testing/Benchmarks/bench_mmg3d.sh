#!/bin/sh
# Side-by-side benchmark: MetricAlign (`metricalign adapt`) and mmg3d on the UGAWG cases, run
# in the same sitting so the speed comparison is a ratio on one machine (prints figures; not a
# test). Protocol (shared/reference/benchmarks.md): unit box, 10^3 hexes x 6 tets, analytic
# metric at the vertices; each pass's output, with the analytic metric re-evaluated at its
# points, is the next pass's input. Quality is measured by `metricalign quality` for both tools.
# mmg3d is not part of MetricAlign: put one on PATH (or MMG3D=/path/to/mmg3d) to compare;
# without it only MetricAlign runs.
# Usage: Testing/Benchmarks/bench_mmg3d.sh BUILD_DIR [OUT_DIR]
#   env: CASES="cube-linear polar-1" H0=0.001 PASSES=5 PLACEMENTS="standard orthogonal"
#        MMG_ARGS="" (extra mmg3d options, e.g. "-hgrad -1")
set -eu
build=${1:?usage: bench_mmg3d.sh BUILD_DIR [OUT_DIR]}
out=${2:-bench_mmg3d_results}
cli="$build/bin/metricalign"
cases=${CASES:-"cube-linear polar-1"}
h0=${H0:-0.001}
passes=${PASSES:-5}
placements=${PLACEMENTS:-"standard orthogonal"}
mmg=${MMG3D:-$(command -v mmg3d || true)}
mkdir -p "$out"
timer=/usr/bin/time

# figures JSON_FILE SECONDS RSS_KB -> one table row tail
figures() {
  python3 - "$1" "$2" "$3" <<'EOF'
import json, sys
q = json.load(open(sys.argv[1]))
s, kb = float(sys.argv[2]), float(sys.argv[3])
print("%7d %8d %6.2f%% %6.3f %6.3f %5.1f%% %5.3f-%5.3f %8.2f %9.0f %7.0f" % (
    q["vertices"], q["tets"], 100 * q["edges_in_band"], q["quality_mean"], q["quality_min"],
    100 * q["aligned_edge_fraction"], q["edge_length_min"], q["edge_length_max"], s,
    q["tets"] / max(s, 1e-9), kb / 1024.0))
EOF
}

# timed SECONDS_FILE RSS_FILE command... (wall seconds and peak RSS of the command)
timed() {
  sfile=$1
  rfile=$2
  shift 2
  $timer -f "%e %M" -o "$sfile.time" "$@" > "$sfile.log" 2>&1 || { cat "$sfile.log"; return 1; }
  cut -d' ' -f1 "$sfile.time" > "$sfile"
  cut -d' ' -f2 "$sfile.time" > "$rfile"
}

header() {
  printf '%-11s %-22s %4s %7s %8s %7s %6s %6s %6s %-11s %8s %9s %7s\n' case tool pass verts tets band Qmean Qmin \
    align "len" "s/pass" "tets/s" "RSS MB"
}

header
for c in $cases; do
  dir="$out/$c"
  mkdir -p "$dir"
  "$cli" box 10 -o "$dir/box.vtu" > /dev/null
  "$cli" analytic "$dir/box.vtu" --kind "$c" --h0 "$h0" -o "$dir/start.vtu" > /dev/null
  tools="$placements"
  [ -n "$mmg" ] && tools="$tools mmg3d"
  for tool in $tools; do
    cur="$dir/start.vtu"
    p=1
    while [ "$p" -le "$passes" ]; do
      base="$dir/$tool.$p"
      if [ "$tool" = mmg3d ]; then
        "$cli" convert "$cur" "$base.in.meshb" --metric Metric > /dev/null
        # shellcheck disable=SC2086
        timed "$base.s" "$base.kb" "$mmg" -in "$base.in.meshb" -sol "$base.in.solb" -out "$base.out.meshb" \
          -v 1 ${MMG_ARGS:-}
        "$cli" convert "$base.out.meshb" "$base.out.vtu" --no-solution --tets-only > /dev/null
        raw="$base.out.vtu"
      else
        timed "$base.s" "$base.kb" "$cli" adapt "$cur" --metric Metric -o "$base.out.vtu" --placement "$tool" \
          --json "$base.adapt.json"
        raw="$base.out.vtu"
      fi
      "$cli" analytic "$raw" --kind "$c" --h0 "$h0" -o "$base.vtu" > /dev/null
      "$cli" quality "$base.vtu" --metric Metric --json "$base.quality.json" > /dev/null
      printf '%-11s %-22s %4d ' "$c" "$tool" "$p"
      figures "$base.quality.json" "$(cat "$base.s")" "$(cat "$base.kb")"
      cur="$base.vtu"
      p=$((p + 1))
    done
  done
  if [ -n "$mmg" ]; then
    for tool in $placements; do
      python3 - "$dir" "$tool" "$passes" <<'EOF'
import sys
d, tool, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
ratios = []
for p in range(1, n + 1):
    ours = float(open("%s/%s.%d.s" % (d, tool, p)).read())
    theirs = float(open("%s/mmg3d.%d.s" % (d, p)).read())
    ratios.append(theirs / max(ours, 1e-9))
print("  speed-up of %s over mmg3d per pass (wall, same sitting): %s" % (
    tool, " ".join("%.1fx" % r for r in ratios)))
EOF
    done
  else
    echo "  mmg3d not on PATH: comparison skipped"
  fi
done
