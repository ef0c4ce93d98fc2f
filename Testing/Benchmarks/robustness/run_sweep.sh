#!/bin/sh
# Robustness sweep (prints figures; not a test): `metricalign adapt` on 36 small inputs it
# was not tuned on (make_inputs.py: scale and offset, L-shape, thin slabs, mixed cells, several
# components, 10^3..10^4 anisotropy, metric jumps, rotated 6/9-component and float32 metrics, and
# inputs it must refuse), with both placements and a time limit per run. Each output is checked
# for validity (../geometries/check_output.py) and summarised from its --json, one line per run
# (summarize.py; columns in README.md). A line starts with "!" when the run did not do what its
# case expects: a valid mesh, or for c06_cyl_field, c07_shock_field (a field, no metric) and
# c11_rot9_nonsym (non-symmetric metric) exit 1 with a message ("refused as expected: ...").
# Usage: Testing/Benchmarks/robustness/run_sweep.sh BUILD_DIR [OUT_DIR]   (needs pvpython)
#   uses BUILD_DIR/bin/metricalign; inputs go to OUT_DIR/inputs (made when missing), each run's
#   .vtu .json .log .rc .check .expect to OUT_DIR/CASE.PLACEMENT.*
#   env: CASES="c00_ref c03_L_uniform" (default: all)  PLACEMENTS="orthogonal standard"
#        TIMEOUT=300 (seconds per run)  SLOW=1 (also run c09_aniso1e4_cl and c09_aniso1e4_rot,
#        over 300 s each)  CHECK_TIMEOUT=600 (seconds per validity check)
#   Exit status 1 when a run was flagged. One core: taskset -c 1 sh run_sweep.sh ...
set -eu
build=${1:?usage: run_sweep.sh BUILD_DIR [OUT_DIR]}
out=${2:-robustness_results}
here=$(cd "$(dirname "$0")" && pwd)
cli="$build/bin/metricalign"
timeout=${TIMEOUT:-300}
check_timeout=${CHECK_TIMEOUT:-600}
placements=${PLACEMENTS:-"orthogonal standard"}
[ -x "$cli" ] || { echo "run_sweep.sh: no executable $cli" >&2; exit 2; }
mkdir -p "$out/inputs"

# NAME EXPECT [slow] per case, in sweep order
list=$(pvpython "$here/make_inputs.py" --list | grep -E '^c[0-9]+_') \
  || { echo "run_sweep.sh: pvpython make_inputs.py --list failed" >&2; exit 2; }
cases=${CASES:-$(echo "$list" | cut -d' ' -f1)}
missing=""
for name in $cases; do
  echo "$list" | awk -v c="$name" '$1 == c { found = 1 } END { exit !found }' \
    || { echo "run_sweep.sh: unknown case $name (see make_inputs.py --list)" >&2; exit 2; }
  [ -f "$out/inputs/$name.vtu" ] || missing="$missing $name"
done
if [ -n "$missing" ]; then
  echo "making inputs:$missing"
  # shellcheck disable=SC2086  # one argument per case name
  METRICALIGN="$cli" pvpython "$here/make_inputs.py" "$out/inputs" $missing \
    > "$out/inputs/make_inputs.log" 2>&1 \
    || { echo "run_sweep.sh: make_inputs.py failed, see $out/inputs/make_inputs.log" >&2; exit 2; }
fi

python3 "$here/summarize.py" --header
runs=0 flagged=0 skipped=0
for name in $cases; do
  expect=$(echo "$list" | awk -v c="$name" '$1 == c { print $2 }')
  slow=$(echo "$list" | awk -v c="$name" '$1 == c { print $3 }')
  input="$out/inputs/$name.vtu"
  for placement in $placements; do
    base="$out/$name.$placement"
    if [ "$slow" = slow ] && [ "${SLOW:-0}" != 1 ]; then
      printf '  %-22s %-10s skipped: over 300 s per run (SLOW=1 runs it)\n' "$name" "$placement"
      skipped=$((skipped + 1))
      continue
    fi
    rm -f "$base.vtu" "$base.json" "$base.log" "$base.rc" "$base.check"
    echo "$expect" > "$base.expect"
    start=$(date +%s%N)
    rc=0
    timeout -k 10 "$timeout" "$cli" adapt "$input" -o "$base.vtu" --placement "$placement" \
      --json "$base.json" > "$base.log" 2>&1 || rc=$?
    end=$(date +%s%N)
    seconds=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", (b - a) / 1e9 }')
    echo "$rc $seconds" > "$base.rc"
    if [ -f "$base.vtu" ]; then
      timeout -k 10 "$check_timeout" pvpython "$here/../geometries/check_output.py" "$input" \
        "$base.vtu" 2>&1 | tail -n 1 > "$base.check" || true
    fi
    line=$(python3 "$here/summarize.py" "$out" "$name.$placement" --no-header)
    echo "$line"
    runs=$((runs + 1))
    case $line in '!'*) flagged=$((flagged + 1)) ;; esac
  done
done
echo "$runs run(s), $flagged flagged, $skipped skipped (table: python3 $here/summarize.py $out)"
[ "$flagged" -eq 0 ]
