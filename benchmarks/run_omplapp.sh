#!/usr/bin/env bash
# OMPL.app's own problems (issue 11), from the folder OMPLAPP_RESOURCES names (OMPL.app's resources/, holding 2D/
# and 3D/; never copied into this project): for every problem and seed 1..RUNS, OMPL.app's way of planning with
# RRTConnect (omplapp_reference: OMPL.app's loading and FCL checking, OMPL's default resolution) beside
# `ompl_ip plan` with RRTConnect, InteriorPoint and SeededInteriorPoint, each run one process; `ompl_ip refine`
# on OMPL.app's reference paths; the validity check against a bare fcl::collide. Two workers, one per core, each
# running all planners of its problems, so the reference and ompl_ip see the same load. JSON lines, the validity
# table and the report (omplapp_report.py) go to OUT.
#   OMPLAPP_RESOURCES=/path/to/resources benchmarks/run_omplapp.sh [BUILD_DIR=build] [RUNS=10] [TIME=20] [OUT]
set -euo pipefail
build=${1:-build}
runs=${2:-10}
limit=${3:-20}
here=$(cd "$(dirname "$0")" && pwd)
out=${4:-$here/results/omplapp}
resources=${OMPLAPP_RESOURCES:?set OMPLAPP_RESOURCES to OMPL.app\'s resources folder (holding 2D/ and 3D/)}
mkdir -p "$out"
rm -f "$out"/plan-*.jsonl "$out"/reference-*.jsonl "$out"/refine-*.jsonl
problems=(2D/Maze_planar 2D/BugTrap_planar 2D/RandomPolygons_planar 2D/Barriers 2D/UniqueSolutionMaze
          3D/Easy 3D/cubicles 3D/Twistycool 3D/bugtrap 3D/alpha-1.5 3D/Abstract 3D/Home 3D/Apartment
          3D/spirelli 3D/escape)
planners=(RRTConnect InteriorPoint SeededInteriorPoint)
start=$(date +%s)

now() { date +%s.%N; }

# One problem: every seed of the reference and of each planner, then refine on its reference path.
run_problem() {
    local problem=$1 worker=$2
    local cfg="$resources/$problem.cfg" name=${problem#*/}
    for seed in $(seq 1 "$runs"); do
        local reference
        reference=$("$build/bin/omplapp_reference" "$cfg" --seeds "$seed" --time "$limit" 2>/dev/null) || true
        [ -n "$reference" ] || reference="{\"exact\": false}"
        echo "${reference%\}}, \"problem_file\": \"$name\"}" >> "$out/reference-$worker.jsonl"
        for planner in "${planners[@]}"; do
            local begin end line code=0
            begin=$(now)
            line=$("$build/bin/ompl_ip" plan "$cfg" --planner "$planner" --time "$limit" --seed "$seed" --json 2>/dev/null) || code=$?
            end=$(now)
            [ -n "$line" ] || line="{\"planner\": \"$planner\"}"
            echo "${line%\}}, \"problem_file\": \"$name\", \"exit_code\": $code, \"wall_time\": $(awk "BEGIN { print $end - $begin }")}" \
                >> "$out/plan-$worker.jsonl"
        done
    done
    if [ -f "$resources/$problem.path" ]; then
        local line code=0
        line=$("$build/bin/ompl_ip" refine "$cfg" --path-in "$resources/$problem.path" --time "$limit" --json 2>/dev/null) || code=$?
        [ -n "$line" ] || line="{\"refined\": null}"
        echo "${line%\}}, \"problem_file\": \"$name\", \"exit_code\": $code}" >> "$out/refine-$worker.jsonl"
    fi
}

worker() {
    local id=$1
    for ((i = id; i < ${#problems[@]}; i += 2)); do
        echo "[worker $id] ${problems[$i]}" >&2
        run_problem "${problems[$i]}" "$id"
    done
}
worker 0 &
worker 1
wait

cfgs=()
for problem in "${problems[@]}"; do cfgs+=("$resources/$problem.cfg"); done
"$build/bin/omplapp_validity_benchmark" --samples 20000 "${cfgs[@]}" > "$out/validity.md" 2>/dev/null
echo "wall time: $(( $(date +%s) - start )) s" >&2
python3 "$here/omplapp_report.py" "$out" "$limit" > "$out/report.md"
cat "$out/report.md"
