#!/usr/bin/env bash
# The mesh problems of issue 6 (benchmarks/problems/meshes/, made by make_mesh_problems): `ompl_ip benchmark`
# with RRTConnect (OMPL's simplifier on its paths), InteriorPoint (default, and without its trust region) and
# SeededInteriorPoint, two problems at a time on the two cores. Logs, the Planner Arena database, one SVG per problem and the table (comparison.md) go
# to benchmarks/results/meshes/.
#   benchmarks/run_mesh_problems.sh [BUILD_DIR=build] [RUNS=10] [TIME_LIMIT=10] [MOTION_CHECKING=discrete]
set -euo pipefail
build=${1:-build}
runs=${2:-10}
limit=${3:-10}
checking=${4:-discrete}
here=$(cd "$(dirname "$0")" && pwd)
out="$here/results/meshes"
mkdir -p "$out"
start=$(date +%s)
bench() {
    local name=$1
    "$build/bin/ompl_ip" benchmark "$here/problems/meshes/$name.cfg" --seed 1 --runs "$runs" --time "$limit" \
        --planners "RRTConnect,InteriorPoint,InteriorPoint[preset=paper],SeededInteriorPoint" --motion-checking "$checking" \
        --log "$out/$name.log" 2>/dev/null || echo "$name exited with $?" >&2
}
(bench wall_hole_L; bench maze_planar) &
(bench rod_trap; bench bugtrap_planar)
wait
echo "wall time: $(( $(date +%s) - start )) s" >&2
rm -f "$out/comparison.db"
ompl_benchmark_statistics "$out"/*.log -d "$out/comparison.db" > /dev/null
TIME_LIMIT=$limit python3 "$here/comparison_report.py" "$out/comparison.db" "$out"
