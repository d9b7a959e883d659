"""The comparison's table and pictures from the Planner Arena database that ompl_benchmark_statistics makes of
`ompl_ip benchmark` logs: one Markdown table (stdout and RESULTS/comparison.md) and, per problem, an SVG with
the success rate and box plots of time, final length and acceleration cost per planner, like Planner Arena's
overview, drawn with matplotlib (Debian's python3-matplotlib).
    python3 comparison_report.py DATABASE RESULTS_DIR"""
import math
import os
import sqlite3
import statistics
import sys

OURS = ("InteriorPoint", "SeededInteriorPoint")
ANYTIME = ("RRTstar", "kBITstar", "BITstar")


def column(cursor, table):
    return {row[1] for row in cursor.execute("PRAGMA table_info(%s)" % table)}


def median(values):
    return statistics.median(values) if values else float("nan")


def load(path):
    db = sqlite3.connect(path)
    c = db.cursor()
    have = column(c, "runs")
    wanted = ["time", "solved", "approximate_solution", "correct_solution_strict", "final_length",
              "acceleration_cost", "minimum_clearance", "independently_valid", "postprocessing_time"]
    select = ", ".join("runs.%s" % w if w in have else "NULL" for w in wanted)
    rows = c.execute("SELECT experiments.name, plannerConfigs.name, runs.id, %s FROM runs "
                     "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
                     "JOIN experiments ON runs.experimentid = experiments.id" % select).fetchall()
    # Time to the first solution from the progress samples of the anytime planners (best cost finite).
    first = {}
    if "best_cost" in column(c, "progress"):
        for runid, t, cost in c.execute("SELECT runid, time, best_cost FROM progress ORDER BY runid, time"):
            if runid not in first and cost is not None and math.isfinite(float(cost)):
                first[runid] = float(t)
    data = {}
    for problem, planner, runid, *values in rows:
        record = dict(zip(wanted, values))
        record["first"] = first.get(runid)
        data.setdefault(problem, {}).setdefault(planner.replace("geometric_", ""), []).append(record)
    return data


def summarize(name, runs, limit):
    exact = [r for r in runs if r["solved"] and not r["approximate_solution"]]
    good = [r for r in exact if r["independently_valid"]]
    anytime = name in ANYTIME
    # A failed run counts as the whole limit; OMPL's planners' time includes their simplifier.
    times = [(r["time"] or 0.0) + (r["postprocessing_time"] or 0.0) if r in good else limit for r in runs]
    return {
        "runs": len(runs),
        "success": len(good) / len(runs) if runs else 0.0,
        "time": median(times),
        # Solved before the first progress sample (every 0.05 s): the first solution came within the run's time.
        "first": median([r["first"] if r["first"] is not None else min(r["time"], 0.05) for r in good])
        if anytime else None,
        "length": median([r["final_length"] for r in good]),
        "acceleration": median([r["acceleration_cost"] for r in good]),
        "clearance": median([r["minimum_clearance"] for r in good]),
        "failed_check": sum(1 for r in exact if not r["independently_valid"]),
        "not_strict": sum(1 for r in exact if r["correct_solution_strict"] == 0),
        "samples": {"time": [t for r, t in zip(runs, times) if r in good],
                    "length": [r["final_length"] for r in good],
                    "acceleration": [max(r["acceleration_cost"], 1e-3) for r in good]},
    }


def pyplot():
    """matplotlib's pyplot on the non-interactive Agg backend, or a clear exit naming the Debian package."""
    try:
        import matplotlib
    except ImportError:
        sys.exit("comparison_report.py draws its plots with matplotlib, which %s cannot import: install Debian's "
                 "python3-matplotlib (apt-get install python3-matplotlib) and run this with /usr/bin/python3"
                 % sys.executable)
    matplotlib.use("Agg")
    # Deterministic SVG: fixed ids, no date, so that a rerun on the same data leaves the files as they are.
    matplotlib.rcParams["svg.hashsalt"] = "ompl_ip"
    import matplotlib.pyplot as plt
    return plt


def colour(name):
    # Ours in red, also in a variant such as InteriorPoint[preset=paper].
    return "#c0392b" if name.split("[")[0] in OURS else "#2c7fb8"


def box_panel(ax, title, ylabel, names, series, log=False):
    """One panel: a box (quartiles, median line) and whiskers (min/max) per planner; no box for a planner without
    a successful run."""
    ax.set_title(title, fontsize=11, fontweight="bold")
    ax.set_ylabel(ylabel)
    ax.set_xticks(range(1, len(names) + 1), names, rotation=40, ha="right", fontsize=9)
    ax.set_xlim(0.5, len(names) + 0.5)
    filled = [(i + 1, n, s) for i, (n, s) in enumerate(zip(names, series)) if s]
    if log:
        ax.set_yscale("log")
        # Label some minor ticks (2, 3, 5 ×10^k) too, so that a range of under two decades has more than one label.
        from matplotlib.ticker import LogFormatterSciNotation
        ax.yaxis.set_minor_formatter(LogFormatterSciNotation(labelOnlyBase=False, minor_thresholds=(1.5, 0.5)))
    if not filled:
        return
    boxes = ax.boxplot([s for _, _, s in filled], positions=[i for i, _, _ in filled], whis=(0, 100),
                       widths=0.6, showfliers=False, patch_artist=True, manage_ticks=False)
    for k, (_, n, _) in enumerate(filled):
        c = colour(n)
        boxes["boxes"][k].set(facecolor=c + "4d", edgecolor=c)
        boxes["medians"][k].set(color=c, linewidth=2)
        for line in boxes["whiskers"][2 * k:2 * k + 2] + boxes["caps"][2 * k:2 * k + 2]:
            line.set(color=c)


def plot_problem(plt, path, problem, limit, names, summaries):
    """Success rate and box plots of time, length and acceleration cost per planner, as Planner Arena's overview."""
    fig, axes = plt.subplots(1, 4, figsize=(13, 4.4))
    fig.suptitle("%s: %g-second limit (red: ompl_ip, blue: OMPL)" % (problem, limit), fontsize=13,
                 fontweight="bold", x=0.01, ha="left")
    ax = axes[0]
    ax.set_title("success", fontsize=11, fontweight="bold")
    ax.set_ylabel("success rate (exact and valid)")
    ax.bar(range(1, len(names) + 1), [summaries[n]["success"] for n in names], width=0.6,
           color=[colour(n) for n in names])
    ax.set_ylim(0, 1)
    ax.set_xticks(range(1, len(names) + 1), names, rotation=40, ha="right", fontsize=9)
    ax.set_xlim(0.5, len(names) + 0.5)
    samples = lambda key: [summaries[n]["samples"][key] for n in names]
    box_panel(axes[1], "time (successful runs)", "time (s)", names, samples("time"))
    box_panel(axes[2], "length", "state-space length", names, samples("length"))
    box_panel(axes[3], "acceleration cost", "acceleration cost, log scale (sum of squared\nC-space accelerations; 0 drawn at 0.001)",
              names, samples("acceleration"), log=True)
    fig.tight_layout()
    fig.savefig(path, format="svg", metadata={"Date": None})
    plt.close(fig)


def main():
    database, results = sys.argv[1], sys.argv[2]
    limit = float(os.environ.get("TIME_LIMIT", "10"))
    plt = pyplot()
    data = load(database)
    order = ["planar_narrow", "cartesian_narrow", "cartesian_maze", "planar_easy", "planar_bugtrap",
             "cartesian_two_holes"]
    planners = ["InteriorPoint", "SeededInteriorPoint", "RRTConnect", "RRT", "PRM", "RRTstar", "kBITstar"]
    lines = ["| problem | planner | runs | success | median time (s) | median time to first solution (s) | "
             "median length | median acceleration cost | median min clearance | exact but failing our check | "
             "exact but not OMPL-strict |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for problem in sorted(data, key=lambda p: order.index(p) if p in order else len(order)):
        names = sorted(data[problem], key=lambda n: planners.index(n) if n in planners else len(planners))
        summaries = {n: summarize(n, data[problem][n], limit) for n in names}
        for n in names:
            s = summaries[n]
            first = "%.3f" % s["first"] if s["first"] is not None else "-"
            lines.append("| %s | %s | %d | %.2f | %.3f | %s | %.3f | %.1f | %.4f | %d | %d |" % (
                problem, n, s["runs"], s["success"], s["time"], first, s["length"], s["acceleration"],
                s["clearance"], s["failed_check"], s["not_strict"]))
        plot_problem(plt, os.path.join(results, "%s.svg" % problem), problem, limit, names, summaries)
    table = "\n".join(lines) + "\n"
    with open(os.path.join(results, "comparison.md"), "w") as f:
        f.write(table)
    sys.stdout.write(table)


if __name__ == "__main__":
    main()
