#!/usr/bin/env bash
# Runs `ompl_ip plan` with one planner on each problem, several seeds, and prints a table of success
# (exact and independently valid), median planning time and median length after OMPL's simplifier.
#   benchmarks/plan_paper_scenes.sh [BUILD_DIR] [PLANNER] [RUNS] [TIME]
set -euo pipefail
build=${1:-build}
planner=${2:-RRTConnect}
runs=${3:-10}
limit=${4:-60}
here=$(cd "$(dirname "$0")" && pwd)
printf '| problem | planner | runs | exact & valid | median time (s) | max time (s) | median length |\n|---|---|---|---|---|---|---|\n'
for problem in planar_narrow cartesian_narrow cartesian_maze planar_easy; do
    for seed in $(seq 1 "$runs"); do
        "$build/bin/ompl_ip" plan "$here/problems/$problem.cfg" --planner "$planner" --time "$limit" --seed "$seed" --json 2>/dev/null || true
    done | python3 -c '
import json, statistics, sys
rows = [json.loads(l) for l in sys.stdin if l.startswith("{")]
ok = [r for r in rows if r["exact"] and r["valid"]]
times = sorted(r["time"] for r in ok)
lengths = [r["length"] for r in ok]
med = lambda v: "%.3f" % statistics.median(v) if v else "-"
print("| %s | %s | %d | %d | %s | %s | %s |" % (sys.argv[1], sys.argv[2], len(rows), len(ok), med(times),
      "%.3f" % times[-1] if times else "-", med(lengths)))
' "$problem" "$planner"
done
