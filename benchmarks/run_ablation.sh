#!/usr/bin/env bash
# Reruns the paper's Table III (benchmarks/ablation_benchmark.cpp) on both cores and prints the Markdown table
# next to the paper's figures.   benchmarks/run_ablation.sh [BUILD_DIR=build] [TIME_LIMIT=5] [OPTIONS...]
# (OPTIONS go to ablation_benchmark: --scene S, --attractor A, --initialization I)
set -euo pipefail
build=${1:-build}
limit=${2:-5}
out=$(mktemp -d)
start=$(date +%s)
"$build/bin/ablation_benchmark" "$limit" 0 2 "${@:3}" > "$out/0.csv" &
"$build/bin/ablation_benchmark" "$limit" 1 2 "${@:3}" > "$out/1.csv"
wait
echo "wall time: $(( $(date +%s) - start )) s, time limit $limit s per run" >&2
cat "$out/0.csv" "$out/1.csv" | python3 "$(dirname "$0")/ablation_table.py"
