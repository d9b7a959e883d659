#!/usr/bin/env bash
# Issue 13's random problems (benchmarks/make_random_problems.py: five planar slots, five square holes in SE(3),
# never tuned on): `ompl_ip benchmark` with InteriorPoint, SeededInteriorPoint and RRTConnect (OMPL's simplifier on
# its paths), one problem at a time so that SeededInteriorPoint's portfolio has both cores, as a user's machine
# would give it. Problems, logs, the Planner Arena database and the table (comparison.md) go to OUT_DIR.
#   benchmarks/run_random_problems.sh OUT_DIR [BUILD_DIR=build] [RUNS=5] [TIME_LIMIT=10] [SEED=2026]
set -euo pipefail
out=$1
build=${2:-build}
runs=${3:-5}
limit=${4:-10}
seed=${5:-2026}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
start=$(date +%s)
for cfg in $(python3 "$here/make_random_problems.py" "$out" --seed "$seed"); do
    name=$(basename "$cfg" .cfg)
    "$build/bin/ompl_ip" benchmark "$cfg" --seed 1 --runs "$runs" --time "$limit" \
        --planners "InteriorPoint,SeededInteriorPoint,RRTConnect" --log "$out/$name.log" 2>/dev/null ||
        echo "$name exited with $?" >&2
done
echo "wall time: $(( $(date +%s) - start )) s" >&2
rm -f "$out/comparison.db"
ompl_benchmark_statistics "$out"/*.log -d "$out/comparison.db" > /dev/null
TIME_LIMIT=$limit python3 "$here/comparison_report.py" "$out/comparison.db" "$out"
