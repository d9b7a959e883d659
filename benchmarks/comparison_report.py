"""The comparison's table and pictures from the Planner Arena database that ompl_benchmark_statistics makes of
`ompl_ip benchmark` logs: one Markdown table (stdout and RESULTS/comparison.md) and, per problem, an SVG with
the success rate and box plots of time, final length and acceleration cost per planner, like Planner Arena's
overview.   python3 comparison_report.py DATABASE RESULTS_DIR"""
import math
import os
import sqlite3
import statistics
import sys

OURS = ("InteriorPoint", "SeededInteriorPoint")
ANYTIME = ("RRTstar", "kBITstar", "BITstar")


def column(cursor, table):
    return {row[1] for row in cursor.execute("PRAGMA table_info(%s)" % table)}


def quartiles(values):
    v = sorted(values)
    if not v:
        return None
    def at(q):
        i = q * (len(v) - 1)
        lo, hi = math.floor(i), math.ceil(i)
        return v[lo] + (v[hi] - v[lo]) * (i - lo)
    return v[0], at(0.25), at(0.5), at(0.75), v[-1]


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
                    "acceleration": [math.log10(max(r["acceleration_cost"], 1e-3)) for r in good]},
    }


def svg_box_panel(x0, y0, w, h, title, series, log_label=False):
    """One panel: a box (quartiles) and whiskers (min/max) per planner."""
    out = ['<g class="panel"><text x="%.1f" y="%.1f" font-size="13" font-weight="bold">%s</text>'
           % (x0, y0 - 8, title)]
    values = [v for _, s in series for v in s]
    if not values:
        return out + ["</g>"]
    lo, hi = min(values), max(values)
    if hi - lo < 1e-12:
        lo, hi = lo - 1, hi + 1
    pad = 0.05 * (hi - lo)
    lo, hi = lo - pad, hi + pad
    ypos = lambda v: y0 + h - (v - lo) / (hi - lo) * h
    out.append('<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" fill="none" stroke="#999"/>' % (x0, y0, w, h))
    for k in range(5):
        v = lo + (hi - lo) * k / 4
        label = ("1e%.1f" % v) if log_label else ("%.3g" % v)
        out.append('<text x="%.1f" y="%.1f" font-size="10" text-anchor="end">%s</text>' % (x0 - 4, ypos(v) + 3, label))
    step = w / max(len(series), 1)
    for i, (name, s) in enumerate(series):
        cx = x0 + step * (i + 0.5)
        colour = "#c0392b" if name in OURS else "#2c7fb8"
        q = quartiles(s)
        if q:
            out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="%s"/>' % (cx, ypos(q[0]), cx, ypos(q[4]), colour))
            out.append('<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" fill="%s" fill-opacity="0.3" stroke="%s"/>'
                       % (cx - step * 0.3, ypos(q[3]), step * 0.6, max(ypos(q[1]) - ypos(q[3]), 1), colour, colour))
            out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="%s" stroke-width="2"/>'
                       % (cx - step * 0.3, ypos(q[2]), cx + step * 0.3, ypos(q[2]), colour))
        out.append('<text x="%.1f" y="%.1f" font-size="10" text-anchor="end" transform="rotate(-40 %.1f %.1f)">%s</text>'
                   % (cx, y0 + h + 14, cx, y0 + h + 14, name))
    return out + ["</g>"]


def svg_bar_panel(x0, y0, w, h, title, bars):
    out = ['<g class="panel"><text x="%.1f" y="%.1f" font-size="13" font-weight="bold">%s</text>' % (x0, y0 - 8, title),
           '<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" fill="none" stroke="#999"/>' % (x0, y0, w, h)]
    step = w / max(len(bars), 1)
    for k in range(5):
        v = k / 4
        out.append('<text x="%.1f" y="%.1f" font-size="10" text-anchor="end">%.2f</text>' % (x0 - 4, y0 + h - v * h + 3, v))
    for i, (name, rate) in enumerate(bars):
        cx = x0 + step * (i + 0.5)
        colour = "#c0392b" if name in OURS else "#2c7fb8"
        out.append('<rect class="bar" x="%.1f" y="%.1f" width="%.1f" height="%.1f" fill="%s"/>'
                   % (cx - step * 0.3, y0 + h - rate * h, step * 0.6, rate * h, colour))
        out.append('<text x="%.1f" y="%.1f" font-size="10" text-anchor="end" transform="rotate(-40 %.1f %.1f)">%s</text>'
                   % (cx, y0 + h + 14, cx, y0 + h + 14, name))
    return out + ["</g>"]


def main():
    database, results = sys.argv[1], sys.argv[2]
    limit = float(os.environ.get("TIME_LIMIT", "10"))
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
        width, height = 1100, 370
        svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif">' % (width, height),
               '<rect width="100%" height="100%" fill="white"/>',
               '<text x="10" y="20" font-size="15" font-weight="bold">%s: %d-second limit (red: ompl_ip, blue: OMPL)</text>'
               % (problem, limit)]
        panel_w, panel_h, top = 210, 200, 60
        svg += svg_bar_panel(50, top, panel_w, panel_h, "success", [(n, summaries[n]["success"]) for n in names])
        svg += svg_box_panel(320, top, panel_w, panel_h, "time (s)", [(n, summaries[n]["samples"]["time"]) for n in names])
        svg += svg_box_panel(590, top, panel_w, panel_h, "length", [(n, summaries[n]["samples"]["length"]) for n in names])
        svg += svg_box_panel(860, top, panel_w, panel_h, "acceleration cost (log10)",
                             [(n, summaries[n]["samples"]["acceleration"]) for n in names], log_label=True)
        svg.append("</svg>")
        with open(os.path.join(results, "%s.svg" % problem), "w") as f:
            f.write("\n".join(svg) + "\n")
    table = "\n".join(lines) + "\n"
    with open(os.path.join(results, "comparison.md"), "w") as f:
        f.write(table)
    sys.stdout.write(table)


if __name__ == "__main__":
    main()
