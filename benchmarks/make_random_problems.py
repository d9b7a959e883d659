#!/usr/bin/env python3
"""Random narrow-passage problems the project has never been tuned on (issue 13): planar slots for the bar in
SE(2) and square holes in a wall for the bar in SE(3), each a cfg in OMPL.app's format with our [robot] and
[obstacles] sections, written to a folder of the caller's (not the repository).

  benchmarks/make_random_problems.py OUT_DIR [--seed S] [--count N]

Per problem: a wall across x at a random place and thickness with one passage (a slot 0.13-0.20 wide in 2D, a
square hole 0.30-0.45 wide in 3D, for the bar 1.0 long and 0.1 thick) at a random height; start and goal on
either side at random heights and random orientations (always free: the bar's half length from the wall and
the bounds)."""
import argparse
import math
import os
import random


def planar(rng, name):
    x, thickness = rng.uniform(-0.3, 0.3), rng.uniform(0.3, 0.7)
    centre, width = rng.uniform(-1.0, 1.0), rng.uniform(0.13, 0.20)
    low, high = -2.0, 2.0
    lower = (low - 1.0, centre - width / 2)   # the wall below the slot, reaching past the bounds
    upper = (centre + width / 2, high + 1.0)  # and above it
    boxes = [(x, (a + b) / 2, thickness, b - a) for a, b in (lower, upper)]
    start = (-1.4, rng.uniform(-1.2, 1.2), rng.uniform(0.0, math.pi))
    goal = (1.4, rng.uniform(-1.2, 1.2), rng.uniform(0.0, math.pi))
    lines = [f"# A random slot (benchmarks/make_random_problems.py): wall at x = {x:.3f}, {thickness:.3f} thick,",
             f"# slot {width:.3f} wide at y = {centre:.3f}.",
             "[problem]", f"name = {name}",
             f"start.x = {start[0]}", f"start.y = {start[1]:.4f}", f"start.theta = {start[2]:.6f}",
             f"goal.x = {goal[0]}", f"goal.y = {goal[1]:.4f}", f"goal.theta = {goal[2]:.6f}",
             "volume.min.x = -2.0", "volume.min.y = -2.0", "volume.max.x = 2.0", "volume.max.y = 2.0",
             "[robot]", "bar = 1.0 0.1 10", "[obstacles]"]
    lines += [f"box.{i + 1} = {cx:.4f} {cy:.4f} {sx:.4f} {sy:.4f}" for i, (cx, cy, sx, sy) in enumerate(boxes)]
    return lines


def axis_angle(rng):
    z, phi = rng.uniform(-1.0, 1.0), rng.uniform(0.0, 2.0 * math.pi)
    r = math.sqrt(1.0 - z * z)
    return (r * math.cos(phi), r * math.sin(phi), z), rng.uniform(0.0, math.pi)


def spatial(rng, name):
    x, thickness = rng.uniform(-0.3, 0.3), rng.uniform(0.1, 0.4)
    cy, cz, side = rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8), rng.uniform(0.30, 0.45)
    far = 3.0
    h = side / 2
    boxes = [  # four slabs around the hole, reaching past the bounds
        (x, (cy + h + far) / 2, 0.0, thickness, far - cy - h, 2 * far),
        (x, (cy - h - far) / 2, 0.0, thickness, far + cy - h, 2 * far),
        (x, cy, (cz + h + far) / 2, thickness, side, far - cz - h),
        (x, cy, (cz - h - far) / 2, thickness, side, far + cz - h)]
    lines = [f"# A random square hole (benchmarks/make_random_problems.py): wall at x = {x:.3f}, {thickness:.3f} "
             f"thick, hole {side:.3f} wide at y = {cy:.3f}, z = {cz:.3f}.", "[problem]", f"name = {name}"]
    for key, px in (("start", -1.4), ("goal", 1.4)):
        axis, theta = axis_angle(rng)
        lines += [f"{key}.x = {px}", f"{key}.y = {rng.uniform(-1.2, 1.2):.4f}",
                  f"{key}.z = {rng.uniform(-1.2, 1.2):.4f}", f"{key}.axis.x = {axis[0]:.6f}",
                  f"{key}.axis.y = {axis[1]:.6f}", f"{key}.axis.z = {axis[2]:.6f}", f"{key}.theta = {theta:.6f}"]
    lines += ["volume.min.x = -2.0", "volume.min.y = -2.0", "volume.min.z = -2.0",
              "volume.max.x = 2.0", "volume.max.y = 2.0", "volume.max.z = 2.0",
              "[robot]", "bar = 1.0 0.1 10", "[obstacles]"]
    lines += [f"box.{i + 1} = " + " ".join(f"{v:.4f}" for v in b) for i, b in enumerate(boxes)]
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("out")
    parser.add_argument("--seed", type=int, default=2026)
    parser.add_argument("--count", type=int, default=5, help="problems of each kind")
    args = parser.parse_args()
    rng = random.Random(args.seed)
    os.makedirs(args.out, exist_ok=True)
    for i in range(args.count):
        for kind, make in (("slot", planar), ("hole", spatial)):
            name = f"random_{kind}_{i + 1}"
            lines = make(rng, name) + ["[benchmark]", "time_limit = 10", "mem_limit = 4096", "run_count = 10"]
            with open(os.path.join(args.out, name + ".cfg"), "w") as f:
                f.write("\n".join(lines) + "\n")
            print(os.path.join(args.out, name + ".cfg"))


if __name__ == "__main__":
    main()
