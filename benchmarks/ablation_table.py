"""Turns ablation_benchmark's CSV rows (stdin) into Table III with the paper's figures beside ours."""
import collections
import statistics
import sys

# Mainprice et al. 2020, Table III: (success, collision free, goal reached) per geodesic weight 0/10/50.
PAPER = {
    ("planar_narrow", 0): {"euclidean": [(0.00, 0.00, 1.00), (0.14, 0.14, 1.00), (0.04, 0.04, 1.00)],
                           "natural": [(0.07, 0.57, 0.39), (0.00, 0.57, 0.36), (0.00, 0.71, 0.21)],
                           "geodesic": [(0.04, 0.04, 0.96), (0.18, 0.25, 0.89), (0.29, 0.54, 0.71)]},
    ("planar_narrow", 1): {"euclidean": [(0.00, 0.04, 0.93), (0.18, 0.29, 0.86), (0.32, 0.46, 0.82)],
                           "natural": [(0.00, 0.18, 0.68), (0.04, 0.18, 0.57), (0.14, 0.54, 0.43)],
                           "geodesic": [(0.00, 0.00, 0.75), (0.14, 0.14, 0.86), (0.32, 0.32, 0.96)]},
    ("cartesian_narrow", 0): {"euclidean": [(0.00, 0.03, 0.97), (0.62, 0.72, 0.88), (0.62, 0.69, 0.94)],
                              "natural": [(0.00, 0.69, 0.31), (0.06, 0.81, 0.25), (0.28, 0.94, 0.34)],
                              "geodesic": [(0.00, 0.00, 1.00), (0.88, 0.88, 1.00), (0.91, 0.97, 0.94)]},
    ("cartesian_maze", 0): {"euclidean": [(0.00, 0.00, 0.97), (0.06, 0.08, 0.88), (0.42, 0.50, 0.94)],
                            "natural": [(0.00, 0.56, 0.31), (0.03, 0.64, 0.25), (0.19, 0.83, 0.34)],
                            "geodesic": [(0.00, 0.00, 1.00), (0.31, 0.31, 1.00), (0.53, 0.69, 0.94)]},
}

rows = collections.defaultdict(list)
for line in sys.stdin:
    scene, attractor, weight, flow, goal, success, free, reached, time = line.strip().split(",")
    rows[(scene, float(flow) > 0, attractor, float(weight))].append(
        (int(success), int(free), int(reached), float(time)))

print("| scene | flow | attractor | geodesic weight | runs | success (paper) | collision free (paper) "
      "| goal reached (paper) | median time (s) |")
print("|---|---|---|---|---|---|---|---|---|")
for (scene, flow, attractor, weight), runs in sorted(rows.items(), key=lambda kv: (
        ["planar_narrow", "cartesian_narrow", "cartesian_maze"].index(kv[0][0]), kv[0][1],
        ["euclidean", "natural", "geodesic"].index(kv[0][2]), kv[0][3])):
    n = len(runs)
    rate = [sum(r[i] for r in runs) / n for i in range(3)]
    paper = PAPER.get((scene, int(flow)), {}).get(attractor)
    ref = paper[[0.0, 10.0, 50.0].index(weight)] if paper else (float("nan"),) * 3
    print("| %s | %s | %s | %g | %d | %.2f (%.2f) | %.2f (%.2f) | %.2f (%.2f) | %.3f |" % (
        scene, "yes" if flow else "no", attractor, weight, n, rate[0], ref[0], rate[1], ref[1], rate[2], ref[2],
        statistics.median(r[3] for r in runs)))
