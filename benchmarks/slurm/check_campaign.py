#!/usr/bin/env python3
"""Checks that a campaign's merged Planner Arena database holds every launched run exactly once.

    python3 benchmarks/slurm/check_campaign.py OUT DATABASE

OUT/tasks.tsv (written by campaign.sh) lists the tasks: problem, planner, shard, seed, runs, log. Each shard
log is one experiment in the database (ompl_benchmark_statistics makes one `experiments` row per log), named
after the log's "Experiment NAME" line and carrying the log's seed. A task is found when exactly one
experiment has its name and seed and runs of its planner, and that experiment holds exactly RUNS runs, all of
that planner. Also: no experiment or run that belongs to no task, and the total number of runs equals the sum
of RUNS over the tasks. Prints a summary per problem x planner; exits 1 listing every problem otherwise."""
import csv
import os
import sqlite3
import sys


def experiment_name(log):
    with open(log, errors="replace") as f:
        for line in f:
            if line.startswith("Experiment "):
                return line[len("Experiment "):].strip()
    return None


def planner_matches(db_name, spec):
    # ompl_benchmark_statistics names a planner by its log name, e.g. geometric_InteriorPoint[restarts=5].
    return db_name == spec or db_name.endswith("_" + spec)


def main(out, database):
    with open(os.path.join(out, "tasks.tsv"), newline="") as f:
        tasks = list(csv.DictReader(f, delimiter="\t"))
    problems = []
    db = sqlite3.connect(database)
    experiments = {row[0]: row[1:] for row in db.execute("SELECT id, name, seed FROM experiments")}
    planners = dict(db.execute("SELECT id, name FROM plannerConfigs"))
    counts = {}  # experiment id -> {planner name: runs}
    for expid, plannerid, n in db.execute(
            "SELECT experimentid, plannerid, count(*) FROM runs GROUP BY experimentid, plannerid"):
        counts.setdefault(expid, {})
        name = planners.get(plannerid, "?%s" % plannerid)
        counts[expid][name] = counts[expid].get(name, 0) + n
    total = db.execute("SELECT count(*) FROM runs").fetchone()[0]
    orphans = db.execute("SELECT count(*) FROM runs WHERE experimentid NOT IN (SELECT id FROM experiments) "
                         "OR plannerid NOT IN (SELECT id FROM plannerConfigs)").fetchone()[0]
    if orphans:
        problems.append("%d runs belong to no experiment or planner" % orphans)

    used = set()
    keys = {}
    summary = {}
    expected_total = 0
    for t in tasks:
        runs = int(t["runs"])
        expected_total += runs
        label = "task %s (%s, %s, shard %s, seed %s)" % (
            t["task"], os.path.basename(t["problem"]), t["planner"], t["shard"], t["seed"])
        log = os.path.join(out, t["log"])
        if not os.path.isfile(log):
            problems.append("%s: no log %s" % (label, log))
            continue
        name = experiment_name(log)
        key = (name, t["seed"], t["planner"])
        if key in keys:
            problems.append("%s and task %s have the same experiment name, seed and planner; they cannot be "
                            "told apart in the database" % (label, keys[key]))
        keys[key] = t["task"]
        found = [e for e, (ename, seed) in experiments.items()
                 if ename == name and str(seed) == t["seed"]
                 and any(planner_matches(p, t["planner"]) for p in counts.get(e, {}))]
        if len(found) != 1:
            problems.append("%s: %d experiments named %s with seed %s and runs of %s in the database, "
                            "expected 1" % (label, len(found), name, t["seed"], t["planner"]))
            used.update(found)
            continue
        e = found[0]
        used.add(e)
        per_planner = counts[e]
        mine = sum(n for p, n in per_planner.items() if planner_matches(p, t["planner"]))
        others = {p: n for p, n in per_planner.items() if not planner_matches(p, t["planner"])}
        if mine != runs:
            problems.append("%s: %d runs in the database, %d launched" % (label, mine, runs))
        if others:
            problems.append("%s: its experiment also holds runs of %s" % (label, others))
        s = summary.setdefault((name, t["planner"]), [0, 0, []])
        s[0] += 1
        s[1] += mine
        s[2].append(t["seed"])
    for e in sorted(set(experiments) - used):
        problems.append("experiment %d (%s, seed %s) belongs to no task: %s" % (
            e, experiments[e][0], experiments[e][1], counts.get(e, {})))
    if total != expected_total:
        problems.append("the database holds %d runs, %d were launched" % (total, expected_total))

    print("%-28s %-34s %6s %6s  seeds" % ("experiment", "planner", "shards", "runs"))
    for (name, planner), (shards, runs, seeds) in sorted(summary.items()):
        print("%-28s %-34s %6d %6d  %s" % (name, planner, shards, runs, ",".join(seeds)))
    print("runs launched: %d, runs in the database: %d, tasks: %d, experiments: %d"
          % (expected_total, total, len(tasks), len(experiments)))
    if problems:
        for p in problems:
            print("check: " + p, file=sys.stderr)
        print("check: FAILED (%d problems)" % len(problems), file=sys.stderr)
        return 1
    print("check: every launched run is in the database exactly once")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
