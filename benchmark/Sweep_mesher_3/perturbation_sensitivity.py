#!/usr/bin/python3
"""How much sweep_mesh's result moves when the input's vertices move by a tiny random amount.

    /usr/bin/python3 benchmark/Sweep_mesher_3/perturbation_sensitivity.py --sweep-mesh PATH [--seeds 3]

Each bundled OFF solid that meshes (the solids of test/Sweep_mesher_3/data/solids, the paper's
examples with their arguments, the CAD parts) is meshed as it is and then with every vertex moved
by a uniform random offset of at most eps times the bounding box's largest side in each coordinate
(eps = 1e-12, 1e-9, 1e-6; seeds 1..N, fixed). For each eps: how many runs changed the hexahedra
count, and the largest and median change of the minimum scaled Jacobian. A mesher that is
continuous in its input would change nothing at 1e-12 (the rounding of the coordinates of a
part 1e4 away from the origin) and the minimum by about eps at 1e-9.
"""

import argparse
import json
import os
import random
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "test", "Sweep_mesher_3", "checks"))
from invariance import cases, read_off, write_off  # noqa: E402  the invariance check's solids and OFF helpers
from benchmark_common import machine_line  # noqa: E402

EPSILONS = (1e-12, 1e-9, 1e-6)


def run(sweep_mesh, path, args, scratch):
    report = os.path.join(scratch, "report.json")
    if os.path.exists(report):
        os.remove(report)
    done = subprocess.run([sweep_mesh, path] + args + ["-o", os.path.join(scratch, "m.vtu"), "--report", report, "--quiet"],
                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    if done.returncode != 0 or not os.path.exists(report):
        return None
    with open(report) as f:
        r = json.load(f)
    return r["hexahedra"], r["min_scaled_jacobian"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sweep-mesh", required=True)
    parser.add_argument("--seeds", type=int, default=3)
    o = parser.parse_args()
    print(machine_line())
    changed = {eps: 0 for eps in EPSILONS}
    moves = {eps: [] for eps in EPSILONS}
    runs = 0
    with tempfile.TemporaryDirectory() as scratch:
        for name, path, args in cases():
            try:
                points, faces, nf = read_off(path)
            except (IndexError, ValueError):
                continue
            base = run(o.sweep_mesh, path, args, scratch)
            if base is None:
                continue
            extent = max(max(p[k] for p in points) - min(p[k] for p in points) for k in range(3))
            line = "%-34s %6d hex, min %.4f |" % (name, base[0], base[1])
            for eps in EPSILONS:
                worst = 0.0
                count_changes = 0
                for seed in range(1, o.seeds + 1):
                    rng = random.Random(seed)
                    moved = [[x + rng.uniform(-1, 1) * eps * extent for x in p] for p in points]
                    target = os.path.join(scratch, "moved.off")
                    write_off(target, moved, faces, nf)
                    result = run(o.sweep_mesh, target, args, scratch)
                    if result is None:
                        count_changes += 1
                        worst = float("inf")
                        continue
                    count_changes += result[0] != base[0]
                    worst = max(worst, abs(result[1] - base[1]))
                    moves[eps].append(abs(result[1] - base[1]))
                changed[eps] += count_changes
                line += " eps %.0e: %d/%d counts, min moved %.2g |" % (eps, count_changes, o.seeds, worst)
            runs += o.seeds
            print(line)
            sys.stdout.flush()
    for eps in EPSILONS:
        print("eps %.0e: hexahedra count changed in %d of %d runs; |min SJ change| median %.2g, max %.2g"
              % (eps, changed[eps], runs, statistics.median(moves[eps]) if moves[eps] else 0,
                 max(moves[eps]) if moves[eps] else 0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
