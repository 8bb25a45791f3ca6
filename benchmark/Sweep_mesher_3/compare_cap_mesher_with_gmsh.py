#!/usr/bin/python3
"""Source-cap quad mesher against Gmsh's Blossom recombination, on the same caps.

    /usr/bin/python3 benchmark/Sweep_mesher_3/compare_cap_mesher_with_gmsh.py [--build DIR]

Builds cap_mesher_tool (Release, in DIR, default <root>/build-bench), then for every cap:
- the source caps of the bundled test solids, as the solid sweep meets them (exported by
  `cap_mesher_tool export`, projected on their best-fit plane: the curved cap of
  curved_cap_cylinder becomes a plane domain, the same one for both meshers);
- a cap with a re-entrant 90-degree corner (turned 30 degrees), a square with five holes and a
  unit cube face graded towards one corner (paper example 7);
meshes it with our `make_quad_mesh_of_uv_domain()` (best wall time of 5 runs) and with Gmsh
(Python API, in a child process of this script, since Gmsh and VTK crash when loaded together: the same boundary nodes, one line per boundary edge so that Gmsh
adds no boundary node, Frontal-Delaunay (algorithm 6; algorithm 8 crashes in Debian's 4.8.4), Blossom recombination, Gmsh's own smoothing;
best of 3 runs of `generate(2)`), at the same element size. Both meshes' quality is computed by
VTK's vtkMeshQuality (Verdict quad scaled Jacobian), and the table replaces the section
"cap mesher vs Gmsh" of benchmark/Sweep_mesher_3/RESULTS.md.
"""

import argparse
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_common import build_release_target, machine_line, replace_results_section, verdict_quality  # noqa: E402


HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
SOLIDS = os.path.join(ROOT, "test", "Sweep_mesher_3", "data", "solids")
BUNDLED = ["extruded_disc", "twisted_elliptic_loft", "tilted_tube", "curved_cap_cylinder",
           "bent_block_two_holes", "toothed_prism", "l_shaped_prism"]
MARKER = "<!-- section: cap mesher vs Gmsh -->"


def polygon(corners, counts):
    loop = []
    for i, (a, b) in enumerate(zip(corners, corners[1:] + corners[:1])):
        for k in range(counts[i]):
            t = k / counts[i]
            loop.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
    return loop


def circle(cx, cy, r, n, ccw=True):
    return [(cx + r * math.cos(2 * math.pi * i / n * (1 if ccw else -1)),
             cy + r * math.sin(2 * math.pi * i / n * (1 if ccw else -1))) for i in range(n)]


def special_caps():
    """Extra caps: (name, size line, loops, size function)."""
    c, s = math.cos(math.pi / 6), math.sin(math.pi / 6)
    l_shape = [(c * x - s * y, s * x + c * y) for x, y in
               polygon([(0, 0), (2.3, 0), (2.3, 0.9), (0.9, 0.9), (0.9, 1.7), (0, 1.7)], [24, 10, 14, 8, 10, 18])]
    five = [polygon([(0, 0), (4, 0), (4, 4), (0, 4)], [44, 44, 44, 44])]
    five += [circle(x, y, 0.35, 24, False) for x, y in [(1, 1), (3, 1), (2, 2), (1, 3), (3, 3)]]

    def graded_size(x, y):
        return min(0.125, 0.02 + 0.3 * math.hypot(x, y))

    graded = []
    corners = [(0, 0), (1, 0), (1, 1), (0, 1)]
    for a, b in zip(corners, corners[1:] + corners[:1]):
        samples = 4000
        count = [0.0]
        for i in range(1, samples + 1):
            t = (i - 0.5) / samples
            count.append(count[-1] + (1 / samples) / graded_size(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
        n = 2 * max(1, round(count[-1] / 2))
        i = 0
        for k in range(n):
            wanted = count[-1] * k / n
            while count[i + 1] < wanted:
                i += 1
            t = (i + (wanted - count[i]) / (count[i + 1] - count[i])) / samples
            graded.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
    # The sections of two of compare_sweep_with_gmsh_extrusion.py's volumes at its sizes: the
    # spring's small disc (32 boundary nodes) and the revolved block's section with two holes.
    holed = [polygon([(1.0, 0), (2.5, 0), (2.5, 1.2), (1.0, 1.2)], [22, 18, 22, 18])]
    holed += [circle(x, 0.6, 0.25, 24, False) for x in (1.45, 2.05)]
    return [("small disc (spring section)", "uniform 0.0498", [circle(0, 0, 0.25, 32)], lambda x, y: 0.0498),
            ("block section with two holes", "uniform 0.068", holed, lambda x, y: 0.068),
            ("re-entrant 90-deg corner", "uniform 0.096", [l_shape], lambda x, y: 0.096),
            ("square with five holes", "uniform 0.0916", five, lambda x, y: 0.0916),
            ("graded cube face (ex. 7)", "graded 0.125 0.02 0.3 0 0", [graded], graded_size)]


def write_loops(path, size_line, loops):
    with open(path, "w") as f:
        f.write(size_line + "\n%d\n" % len(loops))
        for loop in loops:
            f.write("%d\n" % len(loop))
            for u, v in loop:
                f.write("%.17g %.17g\n" % (u, v))


def read_loops(path):
    with open(path) as f:
        words = f.read().split()
    kind = words[0]
    if kind == "uniform":
        h = float(words[1])
        size, pos = (lambda x, y: h), 2
    else:
        h0, c, g, x0, y0 = map(float, words[1:6])
        size, pos = (lambda x, y: min(h0, c + g * math.hypot(x - x0, y - y0))), 6
    loops = []
    count = int(words[pos]); pos += 1
    for _ in range(count):
        n = int(words[pos]); pos += 1
        loops.append([(float(words[pos + 2 * i]), float(words[pos + 2 * i + 1])) for i in range(n)])
        pos += 2 * n
    return loops, size


def quality(points, quads):
    """Verdict quad scaled Jacobian of the quads (VTK): (min, mean, count, irregular vertices)."""
    values = verdict_quality(points, quads, "quad")
    return float(values.min()), float(values.mean()), len(quads), irregular_interior_vertices(quads)


def irregular_interior_vertices(quads):
    """Interior vertices (not on an edge used once) whose valence is not 4."""
    edge_uses, valence = {}, {}
    for q in quads:
        for i in range(4):
            a, b = q[i], q[(i + 1) % 4]
            edge_uses[(min(a, b), max(a, b))] = edge_uses.get((min(a, b), max(a, b)), 0) + 1
            valence[a] = valence.get(a, 0) + 1
    border = {v for e, n in edge_uses.items() if n == 1 for v in e}
    return sum(1 for v, n in valence.items() if v not in border and n != 4)


def read_off(path):
    with open(path) as f:
        lines = [l for l in f.read().split("\n") if l.strip() and not l.startswith("#")]
    nv, nf, _ = map(int, lines[1].split())
    points = [tuple(map(float, l.split()[:2])) for l in lines[2:2 + nv]]
    quads = [list(map(int, l.split()[1:])) for l in lines[2 + nv:2 + nv + nf]]
    return points, quads


def signed_area(loop):
    return 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(loop, loop[1:] + loop[:1]))


def gmsh_mesh(loops, size_expression):
    """Meshes the domain with Gmsh; returns (points, quads, triangles, best seconds)."""
    import gmsh
    size = lambda u, v: 1.0  # the background field below sets the sizes
    gmsh.model.add("cap")
    geo = gmsh.model.geo
    outer = max(range(len(loops)), key=lambda k: abs(signed_area(loops[k])))
    curve_loops = []
    for k in [outer] + [k for k in range(len(loops)) if k != outer]:
        loop = loops[k]
        pts = [geo.addPoint(u, v, 0, size(u, v)) for u, v in loop]
        lines = [geo.addLine(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts))]
        curve_loops.append(geo.addCurveLoop(lines))
    surface = geo.addPlaneSurface(curve_loops)
    geo.synchronize()
    for _, tag in gmsh.model.getEntities(1):
        gmsh.model.mesh.setTransfiniteCurve(tag, 2)  # each boundary edge stays one edge
    field = gmsh.model.mesh.field.add("MathEval")
    gmsh.model.mesh.field.setString(field, "F", size_expression)
    gmsh.model.mesh.field.setAsBackgroundMesh(field)
    gmsh.model.mesh.setRecombine(2, surface)
    best = math.inf
    for _ in range(3):
        gmsh.model.mesh.clear()
        start = time.perf_counter()
        gmsh.model.mesh.generate(2)
        best = min(best, time.perf_counter() - start)
    tags, coords, _ = gmsh.model.mesh.getNodes()
    index = {int(t): i for i, t in enumerate(tags)}
    points = [(coords[3 * i], coords[3 * i + 1]) for i in range(len(tags))]
    quads, triangles = [], 0
    types, _, nodes = gmsh.model.mesh.getElements(2)
    for t, n in zip(types, nodes):
        if t == 3:
            quads += [[index[int(v)] for v in n[4 * i:4 * i + 4]] for i in range(len(n) // 4)]
        elif t == 2:
            triangles += len(n) // 3
    gmsh.model.remove()
    return points, quads, triangles, best


def size_expression_of(path):
    with open(path) as f:
        words = f.readline().split()
    if words[0] == "uniform":
        return words[1]
    h0, c, g, x0, y0 = words[1:6]
    return "Min(%s, %s + %s * Sqrt((x - %s)^2 + (y - %s)^2))" % (h0, c, g, x0, y0)


def gmsh_child(loops_path, out_path):
    """Runs in a child process: meshes one cap with Gmsh, writes the result as JSON."""
    import json
    import gmsh
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    # Frontal-Delaunay; "Frontal-Delaunay for quads" (8) segfaults in Debian 12's Gmsh 4.8.4
    # (the gmsh binary and the Python API alike, on a plain disc).
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    gmsh.option.setNumber("Mesh.RecombinationAlgorithm", 1)  # Blossom
    gmsh.option.setNumber("Mesh.RecombineAll", 1)
    gmsh.option.setNumber("Mesh.Smoothing", 1)
    gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
    loops, _ = read_loops(loops_path)
    points, quads, triangles, seconds = gmsh_mesh(loops, size_expression_of(loops_path))
    version = gmsh.__version__
    gmsh.finalize()
    with open(out_path, "w") as f:
        json.dump(dict(points=points, quads=quads, triangles=triangles, seconds=seconds, version=version), f)
    return 0


def main():
    import json
    if len(sys.argv) == 4 and sys.argv[1] == "--gmsh-child":
        return gmsh_child(sys.argv[2], sys.argv[3])
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build-bench"))
    args = parser.parse_args()
    build_release_target(ROOT, args.build, "cap_mesher_tool")
    tool = os.path.join(args.build, "benchmark", "Sweep_mesher_3", "cap_mesher_tool")
    work = os.path.join(args.build, "benchmark", "Sweep_mesher_3", "caps")
    os.makedirs(work, exist_ok=True)

    cases = []
    for name in BUNDLED:
        path = os.path.join(work, name + ".loops")
        subprocess.run([tool, "export", os.path.join(SOLIDS, name + ".off"), path], check=True, stdout=subprocess.DEVNULL)
        cases.append((name + " (source cap)", path))
    for name, size_line, loops, _ in special_caps():
        path = os.path.join(work, name.split(" ")[0] + ".loops")
        write_loops(path, size_line, loops)
        cases.append((name, path))

    rows = []
    all_ok = True
    version = "?"
    for name, path in cases:
        out = path.replace(".loops", ".off")
        line = subprocess.run([tool, "mesh", path, out, "5"], check=True, capture_output=True, text=True).stdout.split()
        ours_seconds = float(line[3])
        ours = quality(*read_off(out))
        gmsh_out = path.replace(".loops", ".gmsh.json")
        subprocess.run([sys.executable, os.path.abspath(__file__), "--gmsh-child", path, gmsh_out], check=True)
        with open(gmsh_out) as f:
            g = json.load(f)
        gpoints, gquads, gtriangles, gseconds, version = g["points"], g["quads"], g["triangles"], g["seconds"], g["version"]
        theirs = quality(gpoints, gquads)
        ok = ours[0] >= theirs[0] and ours[1] >= theirs[1] and ours_seconds <= 2 * gseconds
        all_ok &= ok
        rows.append((name, ours, ours_seconds, theirs, gtriangles, gseconds, ok))
        print("%-34s ours %5d quads %3d irregular min %.3f mean %.3f %.4f s | gmsh %5d quads (+%d tri) %3d irregular "
              "min %.3f mean %.3f %.4f s %s" %
              (name, ours[2], ours[3], ours[0], ours[1], ours_seconds, theirs[2], gtriangles, theirs[3], theirs[0],
               theirs[1], gseconds, "ok" if ok else "SHORT"))

    table = [MARKER, "", "## Source-cap quad mesher vs Gmsh %s (Blossom recombination)" % version, "",
             "Generated by `/usr/bin/python3 benchmark/Sweep_mesher_3/compare_cap_mesher_with_gmsh.py`; "
             "do not edit by hand. " + machine_line(),
             "",
             "Same boundary nodes and element size for both; Gmsh: Frontal-Delaunay (`Mesh.Algorithm` 6: "
             "Frontal-Delaunay for quads, 8, segfaults in Debian 12's Gmsh 4.8.4), Blossom recombination, "
             "its own smoothing, one line per boundary edge (no added boundary node), best of 3 `generate(2)`; "
             "ours: `make_quad_mesh_of_uv_domain()`, best of 5 runs (`cap_mesher_tool mesh`). "
             "Quality: VTK vtkMeshQuality quad scaled Jacobian of both meshes. Aim: our min and mean at least Gmsh's, "
             "our time within 2x of Gmsh's.", "",
             "Irregular: interior vertices whose valence is not 4.", "",
             "| cap | ours: quads | irregular | min | mean | time (ms) | Gmsh: quads (+triangles) | irregular | min | mean "
             "| time (ms) | time ratio | aim met |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, ours, ot, theirs, gtri, gt, ok in rows:
        table.append("| %s | %d | %d | %.3f | %.3f | %.2f | %d (+%d) | %d | %.3f | %.3f | %.2f | %.2f | %s |" %
                     (name, ours[2], ours[3], ours[0], ours[1], 1e3 * ot, theirs[2], gtri, theirs[3], theirs[0], theirs[1],
                      1e3 * gt, ot / gt, "yes" if ok else "no"))
    table.append("")
    replace_results_section(os.path.join(HERE, "RESULTS.md"), MARKER, table)
    return 0 if all_ok else 1


if __name__ == "__main__":
    sys.exit(main())
