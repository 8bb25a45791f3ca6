#!/usr/bin/python3
"""sweep_mesh against Gmsh's own structured extrusion, on the same volumes.

    /usr/bin/python3 benchmark/Sweep_mesher_3/compare_sweep_with_gmsh_extrusion.py [--build DIR]
        [--sweep-mesh EXE] [--scale HEXAHEDRA[,HEXAHEDRA...]]

For each volume Gmsh builds the section, meshes it with quadrilaterals (Frontal-Delaunay +
Blossom, the same options as compare_cap_mesher_with_gmsh.py) and extrudes it with `Layers` and
`Recombine` (translation, twist, rotation): it knows the exact transformation. Then the same
geometry, meshed with triangles only, is written as an OFF file, and `sweep_mesh` gets nothing
else: it finds the caps, meshes the source cap and sweeps, with the same number of layers and a
size giving about as many hexahedra. Both hex meshes are measured by VTK's vtkMeshQuality
(Verdict hex scaled Jacobian); times are wall times of Gmsh's `generate(3)` (in a child process,
since Gmsh and VTK crash when loaded together) and of the `sweep_mesh` process (reading, finding
the sweep, meshing, writing, from its JSON report). The table replaces the section
"sweep vs Gmsh extrusion" of benchmark/Sweep_mesher_3/RESULTS.md.

With --scale, the twisted extrusion alone at about each count of hexahedra (10^7 and up), one
thread each: Gmsh's generate(3) against the whole sweep_mesh process (reading the boundary
triangulated at a fixed size, 0.05, as for the table above; meshing and writing the binary VTU), with both peak memories
(GNU time); the quality is not measured there (the table above compares it). That table replaces
the section "sweep vs Gmsh extrusion at scale".
"""

import argparse
import json
import math
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_common import build_release_target, machine_line, replace_results_section, verdict_quality, vtu_hex_quality  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
MARKER = "<!-- section: sweep vs Gmsh extrusion -->"

# name: (description, section builder, extrusion steps, layers per step, section element size)
CASES = ["twisted_extrusion", "spring", "gear", "revolved_holed_block"]


def build_section(geo, name, size):
    """The section surface(s) of a case in Gmsh's built-in kernel; returns the surface tags."""
    def polygon(points):
        tags = [geo.addPoint(x, y, z, size) for x, y, z in points]
        lines = [geo.addLine(tags[i], tags[(i + 1) % len(tags)]) for i in range(len(tags))]
        return geo.addCurveLoop(lines)

    def circle_loop(cx, cy, cz, r, normal_axis="z"):
        centre = geo.addPoint(cx, cy, cz, size)
        pts = []
        for k in range(4):
            a = k * math.pi / 2
            if normal_axis == "z":
                pts.append(geo.addPoint(cx + r * math.cos(a), cy + r * math.sin(a), cz, size))
            else:  # in the xz plane
                pts.append(geo.addPoint(cx + r * math.cos(a), cy, cz + r * math.sin(a), size))
        arcs = [geo.addCircleArc(pts[k], centre, pts[(k + 1) % 4]) for k in range(4)]
        return geo.addCurveLoop(arcs)

    if name == "twisted_extrusion":
        return [geo.addPlaneSurface([polygon([(-0.6, -0.4, 0), (0.6, -0.4, 0), (0.6, 0.4, 0), (-0.6, 0.4, 0)])])]
    if name == "spring":
        return [geo.addPlaneSurface([circle_loop(1.0, 0, 0, 0.25, "xz")])]
    if name == "gear":
        corners = []
        for t in range(12):
            for c in range(4):
                a = 2 * math.pi * (t + c / 4) / 12
                r = 1.25 if c in (1, 2) else 1.0
                corners.append((r * math.cos(a), r * math.sin(a), 0))
        return [geo.addPlaneSurface([polygon(corners), circle_loop(0, 0, 0, 0.4)])]
    if name == "revolved_holed_block":
        outer = polygon([(1.0, 0, 0), (2.5, 0, 0), (2.5, 0, 1.2), (1.0, 0, 1.2)])
        holes = [circle_loop(x, 0, 0.6, 0.25, "xz") for x in (1.45, 2.05)]
        return [geo.addPlaneSurface([outer] + holes)]
    raise ValueError(name)


def extrude(geo, name, surfaces, layers, recombine):
    """Extrudes the section; returns nothing (the volumes are in the model)."""
    dim_tags = [(2, s) for s in surfaces]
    kw = dict(numElements=[layers] if layers else [], recombine=recombine)
    if name == "twisted_extrusion":
        geo.twist(dim_tags, 0, 0, 0, 0, 0, 3, 0, 0, 1, math.pi / 2, **kw)
    elif name == "spring":
        # one turn as four chained quarter twists about the z axis, rising 1.2 per turn
        current = dim_tags
        for _ in range(4):
            out = geo.twist(current, 0, 0, 0, 0, 0, 0.3, 0, 0, 1, math.pi / 2, **kw)
            current = [out[0]]
    elif name == "gear":
        geo.extrude(dim_tags, 0, 0, 1.0, **kw)
    elif name == "revolved_holed_block":
        geo.revolve(dim_tags, 0, 0, 0, 0, 0, 1, math.pi / 2, **kw)


LAYERS = {"twisted_extrusion": 24, "spring": 16, "gear": 10, "revolved_holed_block": 20}
SECTION_SIZE = {"twisted_extrusion": 0.1, "spring": 0.06, "gear": 0.08, "revolved_holed_block": 0.1}


def gmsh_child(name, out_json, out_off):
    import gmsh
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    gmsh.option.setNumber("Mesh.Algorithm", 6)  # 8 segfaults in Debian 12's Gmsh 4.8.4
    gmsh.option.setNumber("Mesh.RecombinationAlgorithm", 1)
    gmsh.option.setNumber("Mesh.RecombineAll", 1)
    # The hex mesh by extrusion.
    gmsh.model.add(name)
    geo = gmsh.model.geo
    size = SECTION_SIZE[name]
    sections = build_section(geo, name, size)
    extrude(geo, name, sections, LAYERS[name], True)
    geo.synchronize()
    start = time.perf_counter()
    gmsh.model.mesh.generate(3)
    seconds = time.perf_counter() - start
    tags, coords, _ = gmsh.model.mesh.getNodes()
    index = {int(t): i for i, t in enumerate(tags)}
    points = [coords[3 * i:3 * i + 3].tolist() for i in range(len(tags))]
    hexes = []
    for t, nodes in zip(*gmsh.model.mesh.getElements(3)[::2]):
        if t == 5:
            hexes += [[index[int(v)] for v in nodes[8 * i:8 * i + 8]] for i in range(len(nodes) // 8)]
    section_quads = 0
    for t, nodes in zip(*gmsh.model.mesh.getElements(2, sections[0])[::2]):
        if t == 3:
            section_quads += len(nodes) // 4
    gmsh.model.remove()
    # The same geometry's boundary, triangles only, finer than the hexahedra.
    gmsh.option.setNumber("Mesh.RecombineAll", 0)
    gmsh.model.add(name + "_boundary")
    geo = gmsh.model.geo
    sections = build_section(geo, name, 0.5 * size)
    extrude(geo, name, sections, 0, False)
    geo.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMax", 0.5 * size)
    gmsh.model.mesh.generate(2)
    tags, coords, _ = gmsh.model.mesh.getNodes()
    index = {int(t): i for i, t in enumerate(tags)}
    triangles = []
    for _, surface in gmsh.model.getEntities(2):
        if len(gmsh.model.getAdjacencies(2, surface)[0]) != 1:
            continue  # a section between two chained extrusions is inside the volume
        for t, nodes in zip(*gmsh.model.mesh.getElements(2, surface)[::2]):
            if t == 2:
                triangles += [[index[int(v)] for v in nodes[3 * i:3 * i + 3]] for i in range(len(nodes) // 3)]
    gmsh.finalize()
    # Merge coincident nodes (Gmsh keeps one per model entity) and drop unused ones.
    key, remap, unique = {}, {}, []
    for i in range(len(tags)):
        k = tuple(round(c, 9) for c in coords[3 * i:3 * i + 3])
        if k not in key:
            key[k] = len(unique)
            unique.append(coords[3 * i:3 * i + 3].tolist())
        remap[i] = key[k]
    triangles = [[remap[v] for v in t] for t in triangles]
    with open(out_off, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(unique), len(triangles)))
        for p in unique:
            f.write("%.17g %.17g %.17g\n" % tuple(p))
        for t in triangles:
            f.write("3 %d %d %d\n" % tuple(t))
    with open(out_json, "w") as f:
        json.dump(dict(points=points, hexes=hexes, seconds=seconds, section_quads=section_quads,
                       version=gmsh.__version__), f)
    return 0


SCALE_MARKER = "<!-- section: sweep vs Gmsh extrusion at scale -->"
SCALE_BOUNDARY_SIZE = 0.5 * SECTION_SIZE["twisted_extrusion"]  # the boundary of the table above


def gmsh_scale_child(hexahedra, out_json, out_off):
    """The twisted extrusion with about `hexahedra` cells (elements of size h: the section's
    1.2 x 0.8 in h-squares, 3 / h layers): Gmsh's time, cell count, and the boundary as OFF."""
    import gmsh
    name = "twisted_extrusion"
    h = (1.2 * 0.8 * 3.0 / hexahedra) ** (1.0 / 3.0)
    layers = int(round(3.0 / h))
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    gmsh.option.setNumber("Mesh.RecombinationAlgorithm", 1)
    gmsh.option.setNumber("Mesh.RecombineAll", 1)
    gmsh.model.add(name)
    geo = gmsh.model.geo
    sections = build_section(geo, name, h)
    extrude(geo, name, sections, layers, True)
    geo.synchronize()
    start = time.perf_counter()
    gmsh.model.mesh.generate(3)
    seconds = time.perf_counter() - start
    count = sum(len(tags) for t, tags in zip(*gmsh.model.mesh.getElements(3)[:2]) if t == 5)
    quads = sum(len(tags) for t, tags in zip(*gmsh.model.mesh.getElements(2, sections[0])[:2]) if t == 3)
    gmsh.finalize()
    with open(out_json, "w") as f:
        json.dump(dict(hexahedra=int(count), section_quads=int(quads), layers=layers, seconds=seconds,
                       size=h, version=gmsh.__version__), f)
    # The boundary for sweep_mesh, at a fixed size, in a child of its own (Gmsh's memory above
    # is measured without it).
    subprocess.run([sys.executable, os.path.abspath(__file__), "--gmsh-child", name, out_json + ".small.json", out_off],
                   check=True)
    return 0


def scale_runs(args, sweep_mesh, work):
    """The --scale table: rows of (our report, our wall time, our peak KiB, Gmsh's json, Gmsh's peak KiB)."""
    rows = []
    for target in [float(t) for t in args.scale.split(",")]:
        gjson, off = os.path.join(work, "scale.gmsh.json"), os.path.join(work, "scale.off")
        done = subprocess.run(["/usr/bin/time", "-f", "%M", sys.executable, os.path.abspath(__file__),
                               "--gmsh-scale-child", "%d" % target, gjson, off],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, check=True)
        gmsh_peak = int(done.stderr.strip().splitlines()[-1])
        g = json.load(open(gjson))
        out, report = os.path.join(work, "scale.vtu"), os.path.join(work, "scale.json")
        size = math.sqrt(1.2 * 0.8 / g["section_quads"])
        for attempt in range(2):
            start = time.perf_counter()
            done = subprocess.run(["/usr/bin/time", "-f", "%M", sweep_mesh, off, "-o", out, "--report", report,
                                   "--size", "%.6g" % size, "--layers", str(g["layers"]), "--threads", "1", "--quiet"],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, check=True)
            wall = time.perf_counter() - start
            r = json.load(open(report))
            if attempt == 0:
                size *= math.sqrt(r["source_cap_quadrilaterals"] / g["section_quads"])
        rows.append((r, wall, int(done.stderr.strip().splitlines()[-1]), g, gmsh_peak))
        print("%d hexahedra: ours %.2f s %d MiB, Gmsh %d hexahedra %.2f s %d MiB"
              % (r["hexahedra"], wall, rows[-1][2] // 1024, g["hexahedra"], g["seconds"], gmsh_peak // 1024), flush=True)
    return rows


def write_scale_table(args, rows):
    table = [SCALE_MARKER, "", "## sweep_mesh vs Gmsh %s structured extrusion at scale" % rows[0][3]["version"], "",
             "Generated by `/usr/bin/python3 benchmark/Sweep_mesher_3/compare_sweep_with_gmsh_extrusion.py --scale %s`; "
             "do not edit by hand. %s" % (args.scale, machine_line()), "",
             "The twisted extrusion (a 1.2 x 0.8 rectangle turned a quarter turn over a height of 3), one thread each. "
             "Gmsh: `generate(3)` of its quad mesh of the section extruded with `Layers` and `Recombine`, its process's "
             "peak memory (the Python process holding the model). sweep_mesh: the whole process (read and validate the "
             "boundary, triangulated by Gmsh at a size of %g, find the sweep, parameterize, mesh, quality, write the "
             "binary VTU), with the same number of layers and the size giving the section about Gmsh's number of "
             "quadrilaterals; peak memory by GNU time." % SCALE_BOUNDARY_SIZE, "",
             "| ours: hexahedra | min SJ | total (s) | of which meshing (s) | write (s) | peak (MiB) | B / hex "
             "| Gmsh: hexahedra | generate(3) (s) | peak (MiB) | B / hex | time ratio (ours total / Gmsh) "
             "| time ratio (ours meshing / Gmsh) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r, wall, peak, g, gpeak in rows:
        st = r["stage_seconds"]
        meshing = sum(v for k, v in st.items() if k in ("discretize", "mesh source cap", "project and sweep"))
        table.append("| %d | %.3f | %.2f | %.2f | %.2f | %d | %.0f | %d | %.2f | %d | %.0f | %.2f | %.2f |" % (
            r["hexahedra"], r["min_scaled_jacobian"], wall, meshing, st.get("write", 0.0), peak // 1024,
            peak * 1024.0 / r["hexahedra"], g["hexahedra"], g["seconds"], gpeak // 1024,
            gpeak * 1024.0 / g["hexahedra"], wall / g["seconds"], meshing / g["seconds"]))
    table.append("")
    replace_results_section(os.path.join(HERE, "RESULTS.md"), SCALE_MARKER, table)


def hex_quality(points, hexes):
    """Verdict hex scaled Jacobian (VTK): (min, mean, inverted count, count). Gmsh orders a
    hexahedron's nodes like VTK, so an inverted element shows as a non-positive value."""
    q = verdict_quality(points, hexes, "hexahedron")
    return float(q.min()), float(q.mean()), int((q <= 0).sum()), len(hexes)


def main():
    if len(sys.argv) == 5 and sys.argv[1] == "--gmsh-child":
        return gmsh_child(sys.argv[2], sys.argv[3], sys.argv[4])
    if len(sys.argv) == 5 and sys.argv[1] == "--gmsh-scale-child":
        return gmsh_scale_child(float(sys.argv[2]), sys.argv[3], sys.argv[4])
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build-bench"))
    parser.add_argument("--sweep-mesh", help="a Release sweep_mesh to use instead of building one in --build")
    parser.add_argument("--scale", help="hexahedra counts for the twisted extrusion at scale, comma separated")
    args = parser.parse_args()
    sweep_mesh = args.sweep_mesh
    if not sweep_mesh:
        build_release_target(ROOT, args.build, "sweep_mesh")
        sweep_mesh = os.path.join(args.build, "examples", "Sweep_mesher_3", "sweep_mesh")
    work = os.path.join(args.build, "benchmark", "Sweep_mesher_3", "extrusions")
    os.makedirs(work, exist_ok=True)
    if args.scale:
        write_scale_table(args, scale_runs(args, sweep_mesh, work))
        return 0
    rows, version = [], "?"
    for name in CASES:
        gjson, off = os.path.join(work, name + ".gmsh.json"), os.path.join(work, name + ".off")
        subprocess.run([sys.executable, os.path.abspath(__file__), "--gmsh-child", name, gjson, off], check=True)
        g = json.load(open(gjson))
        version = g["version"]
        theirs = hex_quality(g["points"], g["hexes"])
        # Our size: the one that gives the section Gmsh's number of quads (the area per quad).
        out, report = os.path.join(work, name + ".vtu"), os.path.join(work, name + ".json")
        # Our size: first the one that gives the section Gmsh's area per quad, then corrected once
        # by the ratio of the cap quad counts, for about as many hexahedra.
        size = math.sqrt(section_area(name) / g["section_quads"])
        for attempt in range(2):
            start = time.perf_counter()
            result = subprocess.run([sweep_mesh, off, "-o", out, "--report", report, "--size", "%.6g" % size,
                                     "--layers", str(LAYERS[name] * (4 if name == "spring" else 1)), "--quiet"],
                                    capture_output=True, text=True)
            wall = time.perf_counter() - start
            if result.returncode not in (0, 3) or attempt == 1:
                break
            size *= math.sqrt(json.load(open(report))["source_cap_quadrilaterals"] / g["section_quads"])
        if result.returncode not in (0, 3):
            rows.append((name, None, None, theirs, g["seconds"], result.stderr.strip()))
            print(name, "sweep_mesh failed:", result.stderr.strip())
            continue
        ours = vtu_hex_quality(out)
        stages = json.load(open(report))["stage_seconds"]
        rows.append((name, ours, wall, theirs, g["seconds"], stages))
        print("%-22s ours %6d hex min %.3f mean %.3f inverted %d %.3f s | gmsh %6d hex min %.3f mean %.3f inverted %d %.3f s"
              % (name, ours[3], ours[0], ours[1], ours[2], wall, theirs[3], theirs[0], theirs[1], theirs[2], g["seconds"]))
    table = [MARKER, "", "## sweep_mesh vs Gmsh %s structured extrusion" % version, "",
             "Generated by `/usr/bin/python3 benchmark/Sweep_mesher_3/compare_sweep_with_gmsh_extrusion.py`; do not edit "
             "by hand. " + machine_line(),
             "",
             "Gmsh extrudes its own quad mesh of the section (Frontal-Delaunay + Blossom) with `Layers` and `Recombine`, "
             "knowing the transformation; its time is `generate(3)` (section and extrusion). `sweep_mesh` gets only a "
             "triangulated boundary of the same volume (Gmsh triangles at half the size), the same number of layers and "
             "the size that gives the section Gmsh's number of quads; its time is the whole process (read, validate, "
             "find the caps, parameterize, mesh, write the VTU). Quality: VTK vtkMeshQuality hex scaled Jacobian of "
             "both meshes. Aim (issue): our minimum within 0.02 of Gmsh's, our time at most Gmsh's.", "",
             "| volume | ours: hexahedra | min | mean | inverted | time (s) | of which meshing (s) | Gmsh: hexahedra | min "
             "| mean | inverted | time (s) | min difference | time ratio |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, ours, wall, theirs, gt, extra in rows:
        if ours is None:
            table.append("| %s | failed: %s | | | | | | %d | %.3f | %.3f | %d | %.3f | | |" %
                         (name, extra.replace("|", "/"), theirs[3], theirs[0], theirs[1], theirs[2], gt))
        else:
            meshing = sum(v for k, v in extra.items() if k in ("discretize", "mesh source cap", "project and sweep"))
            table.append("| %s | %d | %.3f | %.3f | %d | %.3f | %.3f | %d | %.3f | %.3f | %d | %.3f | %+.3f | %.2f |" %
                         (name, ours[3], ours[0], ours[1], ours[2], wall, meshing, theirs[3], theirs[0], theirs[1],
                          theirs[2], gt, ours[0] - theirs[0], wall / gt))
    table += ["", "Of which meshing: the stages discretize, mesh source cap, and project and sweep of the report; the "
              "rest is reading and validating the triangulated input (self-intersection test included), finding the "
              "sweep, parameterizing its faces, and writing.", ""]
    table.append("")
    replace_results_section(os.path.join(HERE, "RESULTS.md"), MARKER, table)
    return 0


def section_area(name):
    if name == "twisted_extrusion":
        return 1.2 * 0.8
    if name == "spring":
        return math.pi * 0.25 ** 2
    if name == "gear":
        # 12 teeth: annulus 1.0 .. 0.4 plus 12 trapezoid-like teeth between r = 1 and 1.25
        return section_area_gear()
    if name == "revolved_holed_block":
        return 1.5 * 1.2 - 2 * math.pi * 0.25 ** 2
    raise ValueError(name)


def section_area_gear():
    corners = []
    for t in range(12):
        for c in range(4):
            a = 2 * math.pi * (t + c / 4) / 12
            r = 1.25 if c in (1, 2) else 1.0
            corners.append((r * math.cos(a), r * math.sin(a)))
    area = 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(corners, corners[1:] + corners[:1]))
    return area - math.pi * 0.4 ** 2


if __name__ == "__main__":
    sys.exit(main())
