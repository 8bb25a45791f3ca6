#!/usr/bin/python3
"""Assemblies of 10 to 1000 volumes through sweep_mesh's assembly mode: time per volume, and the
share of the stages (reading, imprinting, ordering, the sweeps, writing), imprinted and not.

    /usr/bin/python3 assembly_scaling.py --sweep-mesh PATH [--counts 10,100,1000] [--shape row|array]
                                         [--threads 1,2]

The assembly is a row of N unit boxes along x (--shape row), or an n x n x n array of them (--shape
array, N = n^3: each inner box touches six, and meets meshed boxes on up to three faces round a
corner, which it takes as its source cap and linking sides given), each a closed triangulation
whose faces are grids of d x d squares split in two (the same d for all: touching faces have the
same triangles, as an imprinted export; or d = 4 and 5 alternately: each box triangulated on its
own, which sweep_mesh imprints first), meshed at --size 0.25 (64 hexahedra per box). Prints one line per run: volumes,
hexahedra, wall time, per volume, and the stage times that sweep_mesh's JSON report gives (summed
over parts for the per-part stages). The ratios against N = 10 show whether a stage grows faster
than the count. With --threads, each count runs once per thread count (sweep_mesh --threads) and
the line says how much faster than the first thread count. Writes nothing but temporary files.
"""

import argparse
import json
import os
import subprocess
import tempfile
import time


def grid_box(origin, d):
    """OFF text of the unit box at `origin`, faces as d x d grids."""
    index, points, triangles = {}, [], []

    def point(g):
        if g not in index:
            index[g] = len(points)
            points.append(tuple(origin[k] + g[k] / d for k in range(3)))
        return index[g]

    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3
        for side in (0, 1):
            for i in range(d):
                for j in range(d):
                    c = []
                    for a, b in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        g = [0, 0, 0]
                        g[axis], g[u], g[v] = side * d, i + a, j + b
                        c.append(point(tuple(g)))
                    if side:
                        triangles += [(c[0], c[1], c[2]), (c[0], c[2], c[3])]
                    else:
                        triangles += [(c[0], c[2], c[1]), (c[0], c[3], c[2])]
    lines = ["OFF", "%d %d 0" % (len(points), len(triangles))]
    lines += ["%.17g %.17g %.17g" % p for p in points]
    lines += ["3 %d %d %d" % t for t in triangles]
    return "\n".join(lines) + "\n"


def box_origins(count, shape):
    if shape == "row":
        return [(k, 0, 0) for k in range(count)]
    n = round(count ** (1 / 3))
    if n ** 3 != count:
        raise SystemExit("--shape array needs cubes as counts (8, 125, 1000), not %d" % count)
    return [(i, j, k) for k in range(n) for j in range(n) for i in range(n)]


def run(sweep_mesh, count, imprinted, work, shape, threads):
    files = []
    for origin in box_origins(count, shape):
        path = os.path.join(work, "box%04d.off" % len(files))
        with open(path, "w") as f:
            f.write(grid_box(origin, 4 if imprinted or sum(origin) % 2 == 0 else 5))
        files.append(path)
    report = os.path.join(work, "report.json")
    start = time.perf_counter()
    done = subprocess.run([sweep_mesh] + files + ["-o", os.path.join(work, "row.vtu"), "--size", "0.25",
                                                  "--report", report, "--quiet"] + (["--threads", str(threads)] if threads else []),
                          capture_output=True, text=True)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit("sweep_mesh failed on %d boxes: %s" % (count, done.stderr.strip()))
    rep = json.load(open(report))
    stages = {}
    for name, seconds in rep["stage_seconds"].items():
        key = name.split(": ")[-1]  # "part 3: project and sweep" -> "project and sweep"
        key = "read" if key.startswith("read part") else key
        stages[key] = stages.get(key, 0.0) + seconds
    return wall, rep["hexahedra"], stages


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sweep-mesh", required=True)
    ap.add_argument("--counts", default="10,100,1000")
    ap.add_argument("--shape", choices=("row", "array"), default="row")
    ap.add_argument("--threads", default="", help="thread counts to run each assembly with, e.g. 1,2 (default: sweep_mesh's)")
    args = ap.parse_args()
    counts = [int(c) for c in args.counts.split(",")]
    for imprinted in (True, False):
        base = {}
        print("%s boxes in %s:" % ("imprinted" if imprinted else "triangulated one by one (imprinted by sweep_mesh)",
                                   "a row" if args.shape == "row" else "an array"))
        thread_counts = [int(t) for t in args.threads.split(",")] if args.threads else [0]
        for count in counts:
            first_threads = None
            for threads in thread_counts:
                with tempfile.TemporaryDirectory() as work:
                    wall, hexahedra, stages = run(args.sweep_mesh, count, imprinted, work, args.shape, threads)
                per = wall / count
                base.setdefault(threads, per)
                first_threads = first_threads or wall
                shown = ", ".join("%s %.3f s" % (k, v) for k, v in sorted(stages.items(), key=lambda kv: -kv[1])[:6])
                on = " on %d thread%s (x%.2f faster than the first)" % (threads, "s" if threads > 1 else "", first_threads / wall) \
                    if threads else ""
                print("  %5d volumes, %7d hexahedra%s: %7.2f s, %6.2f ms per volume (x%.2f of the first); %s"
                      % (count, hexahedra, on, wall, 1000 * per, per / base[threads], shown))


if __name__ == "__main__":
    main()
