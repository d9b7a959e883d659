#!/usr/bin/env bash
# The comparison of issue 5: `ompl_ip benchmark` on the three paper scenes, the easy scene and the two scenes
# of this project, for InteriorPoint, SeededInteriorPoint, RRTConnect, RRT, PRM (OMPL's simplifier on
# OMPL's planners), and the anytime RRTstar and BITstar (kBITstar) with fewer runs; two scenes at a time
# on the two cores. Logs, the Planner Arena database, pictures and the table go to benchmarks/results/.
#   benchmarks/run_comparison.sh [BUILD_DIR=build] [RUNS=10] [TIME_LIMIT=10] [ANYTIME_RUNS=5]
set -euo pipefail
build=${1:-build}
runs=${2:-10}
limit=${3:-10}
anytime_runs=${4:-5}
here=$(cd "$(dirname "$0")" && pwd)
out="$here/results"
mkdir -p "$out"
start=$(date +%s)
# One log per planner group; a crash of one (OMPL 1.5.2's kBITstar segfaults under Benchmark on some scenes,
# see benchmarks/README.md) loses only its own log.
bench() {
    local name=$1 planners=$2 count=$3 log=$4
    "$build/bin/ompl_ip" benchmark "$here/problems/$name.cfg" --seed 1 --runs "$count" --time "$limit" \
        --planners "$planners" --log "$out/$log.log" 2>/dev/null || echo "$name: $planners exited with $?" >&2
}
scene() {
    local name=$1
    bench "$name" "InteriorPoint,SeededInteriorPoint,RRTConnect,RRT,PRM" "$runs" "$name"
    bench "$name" RRTstar "$anytime_runs" "$name-anytime"
    bench "$name" kBITstar "$anytime_runs" "$name-bitstar"
}
(scene planar_narrow; scene cartesian_narrow; scene planar_easy) &
(scene cartesian_maze; scene planar_bugtrap; scene cartesian_two_holes)
wait
echo "wall time: $(( $(date +%s) - start )) s" >&2
rm -f "$out/comparison.db"
ompl_benchmark_statistics "$out"/*.log -d "$out/comparison.db" > /dev/null
python3 "$here/comparison_report.py" "$out/comparison.db" "$out"
