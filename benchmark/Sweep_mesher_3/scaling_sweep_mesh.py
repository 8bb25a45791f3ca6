#!/usr/bin/python3
"""How sweep_mesh's cost grows with the mesh: the paper's spring from 10^4 to 10^6 hexahedra.

    /usr/bin/python3 benchmark/Sweep_mesher_3/scaling_sweep_mesh.py [--build DIR] [--repeat N]

The same input (examples/Sweep_mesher_3/data/paper/spring.off, 17,800 triangles) is meshed at
element sizes chosen for about 10^4, 3x10^4, 10^5, 3x10^5 and 10^6 hexahedra (one correction of
the size after a first run). Each run is its own process: the stage times come from its JSON
report (best of --repeat runs), the peak resident memory from GNU time (`/usr/bin/time -f %M`,
the largest of the runs). Time per hexahedron is also given relative to the smallest run of the
same invocation, the baseline. The output mesh goes to a temporary directory (VTU, ASCII,
full precision: its writing is a stage of its own). The table replaces the "sweep_mesh scaling" section of
benchmark/Sweep_mesher_3/RESULTS.md.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_common import build_release_target, machine_line, replace_results_section  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
MARKER = "<!-- section: sweep_mesh scaling -->"
SPRING = os.path.join(ROOT, "examples", "Sweep_mesher_3", "data", "paper", "spring.off")
TARGETS = [1e4, 3e4, 1e5, 3e5, 1e6]


def run(sweep_mesh, size, out_dir):
    report = os.path.join(out_dir, "spring.json")
    command = ["/usr/bin/time", "-f", "%M", sweep_mesh, SPRING, "--size", "%.6g" % size,
               "-o", os.path.join(out_dir, "spring.vtu"), "--report", report, "--quiet"]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, check=True)
    with open(report) as f:
        r = json.load(f)
    r["peak_kib"] = int(done.stderr.strip().splitlines()[-1])
    return r


def measure(sweep_mesh, size, out_dir, repeat):
    runs = [run(sweep_mesh, size, out_dir) for _ in range(repeat)]
    best = min(runs, key=lambda r: sum(r["stage_seconds"].values()))
    best["peak_kib"] = max(r["peak_kib"] for r in runs)
    best["size"] = size
    return best


def slope(xs, ys):
    """Least-squares slope of log y against log x: 1 is linear growth."""
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    parser.add_argument("--build", default=os.path.join(ROOT, "build-bench"), help="Release build directory")
    parser.add_argument("--repeat", type=int, default=3, help="runs per size (best time, largest memory)")
    args = parser.parse_args()
    build_release_target(ROOT, args.build, "sweep_mesh")
    sweep_mesh = os.path.join(args.build, "examples", "Sweep_mesher_3", "sweep_mesh")

    rows = []
    with tempfile.TemporaryDirectory() as out_dir:
        for target in TARGETS:
            size = 0.048 * (22740.0 / target) ** (1.0 / 3.0)  # the paper's example 1 at size 0.048
            first = run(sweep_mesh, size, out_dir)
            size *= (first["hexahedra"] / target) ** (1.0 / 3.0)
            rows.append(measure(sweep_mesh, size, out_dir, args.repeat))
            print("size %.5f: %d hexahedra, %.3f s, %d KiB" % (
                size, rows[-1]["hexahedra"], sum(rows[-1]["stage_seconds"].values()), rows[-1]["peak_kib"]), flush=True)

    stages = list(rows[0]["stage_seconds"].keys())
    base = rows[0]
    base_per_hex = sum(base["stage_seconds"].values()) / base["hexahedra"]
    header = ["Hexahedra", "Size", "Layers x cap quads"] + ["%s (s)" % s for s in stages] + \
             ["Total (s)", "us / hex", "vs baseline", "Peak RSS (MiB)", "Peak B / hex", "Min SJ"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        total = sum(r["stage_seconds"].values())
        lines.append("| " + " | ".join(
            ["%d" % r["hexahedra"], "%.4f" % r["size"], "%d x %d" % (r["layers"], r["source_cap_quadrilaterals"])]
            + ["%.3f" % r["stage_seconds"][s] for s in stages]
            + ["%.2f" % total, "%.2f" % (1e6 * total / r["hexahedra"]), "%.2f" % (total / r["hexahedra"] / base_per_hex),
               "%.1f" % (r["peak_kib"] / 1024.0), "%.0f" % (r["peak_kib"] * 1024.0 / r["hexahedra"]),
               "%.3f" % r["min_scaled_jacobian"]]) + " |")
    hexes = [r["hexahedra"] for r in rows]
    meshing = [sum(v for k, v in r["stage_seconds"].items() if k not in ("read and validate", "parameterize", "find sweep"))
               for r in rows]
    totals = [sum(r["stage_seconds"].values()) for r in rows]
    largest = rows[-1]
    verdict = ("Aim (10^6 hexahedra end to end in under 10 s, under 200 B of peak memory per hexahedron, "
               "linear growth): largest run %d hexahedra in %.2f s, %.0f B/hex peak; growth exponent "
               "(log-log slope of time against hexahedra) %.2f end to end, %.2f for the stages after "
               "parameterization (discretize, cap, project and sweep, quality, write), %.2f for peak memory."
               % (largest["hexahedra"], totals[-1], largest["peak_kib"] * 1024.0 / largest["hexahedra"],
                  slope(hexes, totals), slope(hexes, meshing), slope(hexes, [r["peak_kib"] for r in rows])))
    print("\n".join(lines))
    print(verdict)
    replace_results_section(os.path.join(HERE, "RESULTS.md"), MARKER, [
        MARKER, "## sweep_mesh scaling on the spring (10^4 to 10^6 hexahedra)", "",
        "`/usr/bin/python3 benchmark/Sweep_mesher_3/scaling_sweep_mesh.py --repeat %d` (Release build, "
        "one process per run; times: best of %d, from sweep_mesh's JSON report; peak RSS: largest of the "
        "runs, GNU time). Input: the paper's spring, `examples/Sweep_mesher_3/data/paper/spring.off`; "
        "\"vs baseline\" is the time per hexahedron relative to the smallest run of the same invocation. "
        "The fixed cost (reading and validating 17,800 triangles, parameterizing the 3 faces) does not "
        "grow with the mesh." % (args.repeat, args.repeat), "", machine_line(), ""] + lines + ["", verdict, ""])
    return 0


if __name__ == "__main__":
    sys.exit(main())
