#!/usr/bin/python3
"""The cap mesher on a family of caps with narrow gaps, two builds side by side.

    /usr/bin/python3 benchmark/Sweep_mesher_3/narrow_gap_family.py --before TOOL --after TOOL [--write-results]

TOOL is a `cap_mesher_tool` (benchmark/Sweep_mesher_3/cap_mesher_tool.cpp, `mesh IN.loops OUT.off`).
The family, all at size 0.091, 112 caps per shape (gaps of 0.02 to 0.14, i.e. 0.22 to 1.54
elements; 14, 18, 22 or 26 nodes per hole; the nodes of one side turned by 0, 1/4, 1/2 or 3/4 of
their spacing against the other's):
- holes: the section of the revolved block of compare_sweep_with_gmsh_extrusion.py, a 1.5 x 1.2
  rectangle with two holes of radius 0.25 whose bridge is the gap;
- wall: a 1.2 square with a hole of radius 0.3 the gap away from its right side;
- annulus: a thin tube's cap, outer radius 1 and wall the gap (loops of different node counts,
  but at a gap of 0.02, where both have 68 and the cap is a thin ring).
Each mesh is read back from its OFF file and measured by VTK's Verdict (quad scaled Jacobian);
a quadrilateral with nodes on both sides of the gap counts as a single row across it.
"""

import argparse
import itertools
import math
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from benchmark_common import machine_line, replace_results_section  # noqa: E402
from compare_cap_mesher_with_gmsh import quality, read_off, write_loops  # noqa: E402

SIZE = 0.091
GAPS = [0.02, 0.04, 0.06, 0.08, 0.1, 0.12, 0.14]
NODES = [14, 18, 22, 26]
PHASES = [0, 0.25, 0.5, 0.75]
MARKER = "<!-- section: narrow gap family -->"


def side(a, b, count):
    return [(a[0] + (b[0] - a[0]) * i / count, a[1] + (b[1] - a[1]) * i / count) for i in range(count)]


def ring(cx, cy, r, n, turn, clockwise):
    sign = -1 if clockwise else 1
    return [(cx + r * math.cos(turn + sign * 2 * math.pi * i / n), cy + r * math.sin(turn + sign * 2 * math.pi * i / n))
            for i in range(n)]


def cap(shape, gap, nodes, phase):
    """The loops of one cap and a test of whether a node lies on the far side of the gap."""
    if shape == "holes":
        nx, nz = round(1.5 / SIZE), round(1.2 / SIZE)
        nz += (nx + nz) % 2
        corners = [(1, 0), (2.5, 0), (2.5, 1.2), (1, 1.2)]
        outer = sum((side(corners[i], corners[(i + 1) % 4], [nx, nz, nx, nz][i]) for i in range(4)), [])
        centres = [1.75 - 0.25 - gap / 2, 1.75 + 0.25 + gap / 2]
        holes = [ring(centres[k], 0.6, 0.25, nodes, phase * 2 * math.pi / nodes if k else 0, True) for k in range(2)]
        on = [lambda p, c=c: abs(math.hypot(p[0] - c, p[1] - 0.6) - 0.25) < 1e-9 for c in centres]
        return [outer] + holes, on
    if shape == "wall":
        n = round(1.2 / SIZE)
        corners = [(0, 0), (1.2, 0), (1.2, 1.2), (0, 1.2)]
        outer = sum((side(corners[i], corners[(i + 1) % 4], n) for i in range(4)), [])
        c = 1.2 - gap - 0.3
        hole = ring(c, 0.6, 0.3, nodes, phase * 2 * math.pi / nodes, True)
        return [outer, hole], [lambda p: abs(p[0] - 1.2) < 1e-12, lambda p: abs(math.hypot(p[0] - c, p[1] - 0.6) - 0.3) < 1e-9]
    n = round(2 * math.pi / SIZE) // 2 * 2
    m = round(2 * math.pi * (1 - gap) / SIZE) // 2 * 2
    inner = ring(0, 0, 1 - gap, m, phase * 2 * math.pi / m, True)
    return [ring(0, 0, 1, n, 0, False), inner], [lambda p: abs(math.hypot(*p) - 1) < 1e-9,
                                                 lambda p: abs(math.hypot(*p) - (1 - gap)) < 1e-9]


def mesh(tool, loops, work):
    path, off = os.path.join(work, "cap.loops"), os.path.join(work, "cap.off")
    write_loops(path, "uniform %.17g" % SIZE, loops)
    if subprocess.run([tool, "mesh", path, off], capture_output=True, text=True).returncode != 0:
        return None
    points, quads = read_off(off)
    return points, quads


def measure(result, on_sides):
    if result is None:
        return None
    points, quads = result
    worst, mean, count, _ = quality([(u, v, 0.0) for u, v in points], quads)
    across = sum(1 for q in quads if any(on_sides[0](points[v]) for v in q) and any(on_sides[1](points[v]) for v in q))
    return worst, mean, count, across


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--before", required=True)
    parser.add_argument("--after", required=True)
    parser.add_argument("--write-results", action="store_true")
    parser.add_argument("--note", default="", help="a sentence for the section (what the two builds are)")
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for shape in ("holes", "wall", "annulus"):
            for gap, nodes, phase in itertools.product(GAPS, NODES, PHASES):
                loops, on_sides = cap(shape, gap, nodes, phase)
                rows.append((shape, gap, measure(mesh(args.before, loops, work), on_sides),
                             measure(mesh(args.after, loops, work), on_sides)))
    table = [MARKER, "", "## The cap mesher at narrow gaps (a family of 336 caps)", "",
             "`/usr/bin/python3 benchmark/Sweep_mesher_3/narrow_gap_family.py --before B --after A` (its docstring "
             "gives the family). Min / mean: the worst quad scaled Jacobian (VTK's Verdict) per cap, over the caps; "
             "one row: caps with a quadrilateral whose nodes touch both sides of the gap. " + args.note + " " + machine_line(), "",
             "| shape | gap (elements) | caps | before: min | mean of min | below 0.5 | one row | after: min | mean of min "
             "| below 0.5 | one row | after better / worse | largest drop |", "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|"]
    for shape in ("holes", "wall", "annulus"):
        for gaps, label in (([g for g in GAPS], "all"),) + tuple(([g], "%.2f" % (g / SIZE)) for g in GAPS):
            group = [r for r in rows if r[0] == shape and r[1] in gaps and r[2] and r[3]]
            if not group:
                continue
            cells = ["**%s**" % shape if label == "all" else shape, label, str(len(group))]
            for k in (2, 3):
                values = [r[k][0] for r in group]
                cells += ["%.3f" % min(values), "%.3f" % statistics.mean(values), str(sum(v < 0.5 for v in values)),
                          str(sum(r[k][3] > 0 for r in group))]
            cells.append("%d / %d" % (sum(r[3][0] > r[2][0] + 1e-9 for r in group), sum(r[3][0] < r[2][0] - 1e-9 for r in group)))
            cells.append("%.3f" % max(0.0, max(r[2][0] - r[3][0] for r in group)))
            table.append("| " + " | ".join(cells) + " |")
    failed = [(r[0], r[1]) for r in rows if not r[2] or not r[3]]
    table += ["", "Caps that a build failed to mesh: %d." % len(failed), ""]
    print("\n".join(table))
    if args.write_results:
        replace_results_section(os.path.join(HERE, "RESULTS.md"), MARKER, table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
