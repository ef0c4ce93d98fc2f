#!/bin/sh
# Runs the mesher benchmark (UGAWG protocol, see bench_adapt.cxx) and keeps each part's output.
# Usage: Testing/Benchmarks/run_bench_adapt.sh BUILD_DIR [OUT_DIR]
# Parts: default (h0 = 0.01, all cases and placements, up to 3 passes), h0 = 0.001 (up to 5
# passes), the interpolated path (40^3 BackgroundMesh), and the scaling run.
set -eu
build=${1:?usage: run_bench_adapt.sh BUILD_DIR [OUT_DIR]}
out=${2:-bench_adapt_results}
bench="$build/bin/bench_adapt"
mkdir -p "$out"
"$bench" | tee "$out/h0_0.01.txt"
"$bench" --h0 0.001 --passes 5 | tee "$out/h0_0.001.txt"
"$bench" --case cube-linear --h0 0.001 --placement standard --passes 2 --background | tee "$out/background.txt"
"$bench" --scaling | tee "$out/scaling.txt"
