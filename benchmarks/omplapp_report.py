#!/usr/bin/env python3
"""The tables of benchmarks/run_omplapp.sh: OMPL.app's way against ompl_ip on OMPL.app's problems.

    omplapp_report.py OUT TIME_LIMIT

Reads OUT/reference-*.jsonl (omplapp_reference), OUT/plan-*.jsonl (`ompl_ip plan --json`, with problem_file,
exit_code and wall_time added), OUT/refine-*.jsonl and OUT/validity.md; prints markdown. A run counts as solved
when it is exact (OMPL.app's way: its own checker says so) or exact and independently valid (ompl_ip). Median
times are over all runs, an unsolved run counting as the time limit; lengths are medians over solved runs.
"""
import glob
import json
import os
import re
import statistics
import sys

ORDER = ["Maze_planar", "BugTrap_planar", "RandomPolygons_planar", "Barriers", "UniqueSolutionMaze", "Easy",
         "cubicles", "Twistycool", "bugtrap", "alpha-1.5", "Abstract", "Home", "Apartment", "spirelli", "escape"]


def read(pattern):
    rows = []
    for path in sorted(glob.glob(pattern)):
        with open(path) as f:
            for line in f:
                line = line.strip()
                if line:
                    # printf's nan (an unsolved run's length) is not JSON
                    rows.append(json.loads(re.sub(r"(?<=: )-?nan\b", "null", line)))
    return rows


def median(values):
    return statistics.median(values) if values else float("nan")


def fmt(x, digits=3):
    if x is None or (isinstance(x, float) and x != x):
        return "–"
    return f"{x:.{digits}f}"


def main():
    out, limit = sys.argv[1], float(sys.argv[2])
    reference = read(os.path.join(out, "reference-*.jsonl"))
    plans = read(os.path.join(out, "plan-*.jsonl"))
    refines = read(os.path.join(out, "refine-*.jsonl"))
    problems = [p for p in ORDER if any(r.get("problem_file") == p for r in plans + reference)]

    print("### RRTConnect: OMPL.app's way and `ompl_ip plan`\n")
    print("OMPL.app's way: `omplapp_reference` (OMPL.app's loading and FCL check, OMPL's default resolution, "
          "solved = exact by its own checker). ompl_ip: `ompl_ip plan --planner RRTConnect` (solved = exact and "
          "independently valid, after OMPL's simplifier and the repair of clipped segments).\n")
    print("| problem | OMPL.app solved | OMPL.app median time (s) | ompl_ip exact | ompl_ip solved (valid) | "
          "ompl_ip median time (s) | time ratio | median µs/check (OMPL.app) | median length, ompl_ip RRTConnect + "
          "simplifier |")
    print("|---|---|---|---|---|---|---|---|---|")
    for p in problems:
        ref = [r for r in reference if r.get("problem_file") == p]
        ours = [r for r in plans if r.get("problem_file") == p and r.get("planner") == "RRTConnect"]
        ref_time = median([r["time"] if r.get("exact") else limit for r in ref])
        our_time = median([r["time"] if r.get("valid") else limit for r in ours if "time" in r] or [limit])
        ratio = our_time / ref_time if ref_time and ref_time == ref_time and ref_time > 0 else float("nan")
        lengths = [r["length"] for r in ours if r.get("valid")]
        print(f"| {p} | {sum(bool(r.get('exact')) for r in ref)}/{len(ref)} | {fmt(ref_time)} | "
              f"{sum(bool(r.get('exact')) for r in ours)}/{len(ours)} | {sum(bool(r.get('valid')) for r in ours)}/{len(ours)} | "
              f"{fmt(our_time)} | {fmt(ratio, 2)} | {fmt(median([r['check_us'] for r in ref if r.get('check_us')]), 1)} | "
              f"{fmt(median(lengths), 1)} |")

    print("\n### ompl_ip's planners\n")
    print("Solved = exact and independently valid. Setup = problem loading plus the planner's setup() (heat method, "
          "distance grid), before the time limit. Over = runs whose solve exceeded the limit by more than 0.1 s. "
          "Length ratio: the planner's median length over RRTConnect + simplifier's.\n")
    print("| problem | planner | solved | median time (s) | max time (s) | over | median setup (s) | "
          "median length | length ratio |")
    print("|---|---|---|---|---|---|---|---|---|")
    for p in problems:
        rrt = [r["length"] for r in plans if r.get("problem_file") == p and r.get("planner") == "RRTConnect"
               and r.get("valid")]
        for planner in ["RRTConnect", "InteriorPoint", "SeededInteriorPoint"]:
            runs = [r for r in plans if r.get("problem_file") == p and r.get("planner") == planner]
            if not runs:
                continue
            timed = [r for r in runs if "time" in r]
            solved = [r for r in runs if r.get("valid")]
            lengths = [r["length"] for r in solved]
            ratio = median(lengths) / median(rrt) if lengths and rrt else float("nan")
            over = sum(r["time"] > limit + 0.1 for r in timed)
            setup = median([r.get("load_time", 0) + r.get("setup_time", 0) for r in timed])
            print(f"| {p} | {planner} | {len(solved)}/{len(runs)} | "
                  f"{fmt(median([r['time'] if r.get('valid') else limit for r in timed] or [limit]))} | "
                  f"{fmt(max([r['time'] for r in timed], default=float('nan')))} | {over} | {fmt(setup)} | "
                  f"{fmt(median(lengths), 1)} | {fmt(ratio, 2)} |")

    if refines:
        print("\n### `ompl_ip refine` on OMPL.app's reference paths\n")
        print("Optimized: the optimizer's path (else OMPL's shortcut of the input, B-spline smoothed, repaired).\n")
        print("| problem | exit | refined | optimized | time (s) | length before → after | "
              "acceleration cost before → after | valid before → after | repaired segments |")
        print("|---|---|---|---|---|---|---|---|---|")
        for p in problems:
            for r in [r for r in refines if r.get("problem_file") == p]:
                if "before_length" not in r:
                    print(f"| {p} | {r.get('exit_code')} | – | – | – | – | – | – | – |")
                    continue
                print(f"| {p} | {r['exit_code']} | {r['refined']} | {r.get('optimized', '–')} | {fmt(r['time'], 2)} | "
                      f"{fmt(r['before_length'], 1)} → {fmt(r['after_length'], 1)} | "
                      f"{r['before_acceleration_cost']:.3g} → {r['after_acceleration_cost']:.3g} | "
                      f"{r['before_valid']} → {r['after_valid']} | {r.get('repaired_segments', 0)} |")

    validity = os.path.join(out, "validity.md")
    if os.path.exists(validity):
        print("\n### One validity check against a bare fcl::collide (20000 uniform states)\n")
        with open(validity) as f:
            print(f.read())


if __name__ == "__main__":
    main()
