#!/usr/bin/python3
"""The bundled assemblies (examples/Sweep_mesher_3/data/assemblies, made by make_assemblies.py)
through sweep_mesh's assembly mode, each checked by readers we did not write:

    /usr/bin/python3 assemblies.py --sweep-mesh PATH [--data DIR] [--only NAME,...]
                                   [--family N [--not-imprinted] [--kinds KIND,...]]

A supported assembly must exit 0 and its VTU (read by VTK, quality by Verdict) must be one
conformal mesh: every quadrilateral face shared by at most two hexahedra; the faces between two
parts (different BlockId) as many as the report's interface quadrilaterals; no two nodes within
1e-9 of the diagonal; every boundary node on the assembly's exterior (the parts' triangles that
no other part shares, within 1e-6 of the diagonal, VTK's cell locator) and every node of a face
between two parts on their shared triangles (parts triangulated one by one: the exterior is the
triangles that do not lie on another part, a node between two parts lies on both, and within
1e-3 of the diagonal, what imprinting may move a curved border across its chords); one BlockId per part, with the report's counts;
no inverted hexahedron, minimum scaled Jacobian at least 0.3 (the actual is printed); mesh
volume within 1 % of the parts' sum. The MSH 4.1 output of the same run, read by meshio, has one
physical volume per part with the same hexahedra counts. An assembly that must be refused
(touching along curved faces without shared triangles, or not supported yet) must exit 1 with one line containing its `reason_words`
and write nothing. Exits 1 when any assembly fails. With --family N the first N assemblies of
the randomized family (make_assemblies.py --family N: stacks, pins on plates, segmented tubes,
gears and rows of boxes with random dimensions, fixed seeds) are made and checked instead.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import meshio
import vtk
from vtk.util.numpy_support import vtk_to_numpy

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.normpath(os.path.join(HERE, "..", "..", "..", "examples", "Sweep_mesher_3", "data", "assemblies"))
MIN_SCALED_JACOBIAN = 0.3
VOLUME_TOLERANCE = 0.01
ON_SURFACE = 1e-6
ON_SURFACE_NOT_IMPRINTED = 1e-3
DISTINCT = 1e-9

sys.path.insert(0, os.path.normpath(os.path.join(HERE, "..", "..", "..", "benchmark", "Sweep_mesher_3")))
from benchmark_common import HEX_FACES, hexahedra_volume  # noqa: E402
from cad_parts import read_off, read_vtu_grid  # noqa: E402


def read_vtu(path):
    grid, points, cells, q = read_vtu_grid(path)
    blocks = vtk_to_numpy(grid.GetCellData().GetArray("BlockId")).astype(int)
    return points, cells, blocks, q


def locator_of(triangles):
    """A VTK cell locator of a triangle soup given as (V, F) pairs."""
    poly = vtk.vtkPolyData()
    vp = vtk.vtkPoints()
    tris = vtk.vtkCellArray()
    base = 0
    for V, F in triangles:
        for p in V:
            vp.InsertNextPoint(*p)
        for t in F:
            tris.InsertNextCell(3, [base + i for i in t])
        base += len(V)
    poly.SetPoints(vp)
    poly.SetPolys(tris)
    locator = vtk.vtkCellLocator()
    locator.SetDataSet(poly)
    locator.BuildLocator()
    return locator, poly


def farthest(locator, points):
    worst = 0.0
    closest, cell, sub, d2 = [0.0, 0.0, 0.0], vtk.reference(0), vtk.reference(0), vtk.reference(0.0)
    for p in points:
        locator.FindClosestPoint(list(p), closest, cell, sub, d2)
        worst = max(worst, float(d2) ** 0.5)
    return worst


def close_pairs(points, distance):
    """Pairs of nodes within `distance` (voxel hashing, 27 neighbours)."""
    keys = np.floor(points / distance).astype(np.int64)
    voxels = {}
    for i, k in enumerate(map(tuple, keys)):
        voxels.setdefault(k, []).append(i)
    pairs = 0
    for k, members in voxels.items():
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    other = voxels.get((k[0] + dx, k[1] + dy, k[2] + dz))
                    if not other:
                        continue
                    for i in members:
                        for j in other:
                            if i < j and np.linalg.norm(points[i] - points[j]) < distance:
                                pairs += 1
    return pairs


def triangle_keys(V, F):
    return [tuple(sorted(tuple(V[i]) for i in t)) for t in F]


def check_assembly(sweep_mesh, a, folder, work):
    files = [os.path.join(folder, a["name"], p["file"]) for p in a["parts"]]
    out = os.path.join(work, a["name"] + ".vtu")
    report = os.path.join(work, a["name"] + ".json")
    msh = os.path.join(work, a["name"] + ".msh")
    run = subprocess.run([sweep_mesh] + files + ["-o", out, "--report", report, "--quiet"],
                         capture_output=True, text=True, timeout=600)
    message = run.stderr.strip()
    problems = []
    if not a["supported"]:
        if run.returncode != 1:
            problems.append("exit %d, expected 1" % run.returncode)
        if os.path.exists(out) or os.path.exists(report):
            problems.append("an output was written")
        if len(message.splitlines()) != 1:
            problems.append("%d lines of message" % len(message.splitlines()))
        missing = [w for w in a["reason_words"] if w not in message]
        if missing:
            problems.append("the message lacks %s" % missing)
        return "refused: %s" % message, problems
    if run.returncode != 0:
        return "exit %d: %s" % (run.returncode, message), ["exit %d, expected 0" % run.returncode]
    rep = json.load(open(report))
    points, cells, blocks, q = read_vtu(out)
    diagonal = float(np.linalg.norm(points.max(0) - points.min(0)))

    # Conformity: faces met once (boundary) or twice (inside), the inside ones between parts.
    count, block_of = {}, {}
    for c, b in zip(cells, blocks):
        for f in HEX_FACES:
            key = tuple(sorted(c[list(f)]))
            count[key] = count.get(key, 0) + 1
            block_of.setdefault(key, set()).add(int(b))
    if max(count.values()) > 2:
        problems.append("a face is shared by %d hexahedra" % max(count.values()))
    between = [k for k, n in count.items() if n == 2 and len(block_of[k]) == 2]
    expected_between = sum(i["quadrilaterals"] for i in rep["interfaces"])
    if len(between) != expected_between:
        problems.append("%d faces between parts, the report says %d" % (len(between), expected_between))
    boundary = sorted({v for k, n in count.items() if n == 1 for v in k})
    pairs = close_pairs(points, DISTINCT * diagonal)
    if pairs:
        problems.append("%d pairs of nodes within %.0e of the diagonal" % (pairs, DISTINCT))

    # The exterior: the parts' triangles that no other part has; the interfaces: the others.
    # Parts triangulated one by one have no triangle in common: there the interfaces are the
    # triangles that lie on another part (corners and centroid), and the nodes may lie off the
    # input by what imprinting moves a border (to the other part's points on a curve's chords).
    soups = [read_off(f) for f in files]
    on_surface = (ON_SURFACE if a["imprinted"] else ON_SURFACE_NOT_IMPRINTED) * diagonal
    exterior, shared = [], []
    if a["imprinted"]:
        keys = [triangle_keys(V, F) for V, F in soups]
        seen = {}
        for ks in keys:
            for k in ks:
                seen[k] = seen.get(k, 0) + 1
        for (V, F), ks in zip(soups, keys):
            exterior.append((V, [t for t, k in zip(F, ks) if seen[k] == 1]))
            shared.append((V, [t for t, k in zip(F, ks) if seen[k] == 2]))
    else:
        locators = [locator_of([soup])[0] for soup in soups]
        for p, (V, F) in enumerate(soups):
            touching = []
            for t in F:
                corners = V[list(t)]
                probes = np.vstack([corners, corners.mean(0)])
                touching.append(any(farthest(locators[o], probes) <= ON_SURFACE * diagonal
                                    for o in range(len(soups)) if o != p))
            exterior.append((V, [t for t, c in zip(F, touching) if not c]))
            shared.append((V, [t for t, c in zip(F, touching) if c]))
    locator, _ = locator_of(exterior)
    worst = farthest(locator, points[boundary])
    if worst > on_surface:
        problems.append("a boundary node %.3g off the exterior (diagonal %.3g)" % (worst, diagonal))
    interface_nodes = sorted({v for k in between for v in k})
    worst_interface = 0.0
    if interface_nodes:
        if not any(F for _, F in shared):
            problems.append("faces between parts but no shared triangles")
        elif a["imprinted"]:
            worst_interface = farthest(locator_of(shared)[0], points[interface_nodes])
            if worst_interface > on_surface:
                problems.append("an interface node %.3g off the shared triangles" % worst_interface)
        else:
            # each node of a face between two parts on both parts' surfaces
            for pair in sorted({tuple(sorted(block_of[k])) for k in between}):
                nodes = sorted({v for k in between if tuple(sorted(block_of[k])) == pair for v in k})
                for b in pair:
                    worst_interface = max(worst_interface, farthest(locators[b - 1], points[nodes]))
            if worst_interface > on_surface:
                problems.append("an interface node %.3g off a part it bounds" % worst_interface)

    # Blocks and quality.
    present = sorted(set(blocks.tolist()))
    if present != list(range(1, len(files) + 1)):
        problems.append("BlockId values %s" % present)
    per_part = [int((blocks == b).sum()) for b in range(1, len(files) + 1)]
    if per_part != [p["hexahedra"] for p in rep["parts"]]:
        problems.append("hexahedra per BlockId %s, the report says %s" % (per_part, [p["hexahedra"] for p in rep["parts"]]))
    if (q <= 0).any():
        problems.append("%d inverted" % int((q <= 0).sum()))
    if q.min() < MIN_SCALED_JACOBIAN:
        problems.append("min scaled Jacobian %.3f < %.1f" % (q.min(), MIN_SCALED_JACOBIAN))
    if abs(q.min() - rep["min_scaled_jacobian"]) > 1e-6:
        problems.append("Verdict's min %.6f, the report's %.6f" % (q.min(), rep["min_scaled_jacobian"]))
    volume = hexahedra_volume(points, cells)
    error = volume / a["total_volume"] - 1
    if abs(error) > VOLUME_TOLERANCE:
        problems.append("volume %+.2f %%" % (100 * error))

    # The same run to MSH 4.1: a physical volume per part (meshio).
    run = subprocess.run([sweep_mesh] + files + ["-o", msh, "--quiet"], capture_output=True, text=True, timeout=600)
    if run.returncode != 0:
        problems.append("the .msh run exits %d: %s" % (run.returncode, run.stderr.strip()))
    else:
        m = meshio.read(msh)
        physical = []
        for block, data in zip(m.cells, m.cell_data["gmsh:physical"]):
            if block.type == "hexahedron":
                physical.extend(np.asarray(data).tolist())
        counts = [physical.count(b) for b in range(1, len(files) + 1)]
        if counts != per_part:
            problems.append("MSH physical volumes hold %s hexahedra, the VTU %s" % (counts, per_part))
    # The paper's example at about the paper's count.
    paper = a.get("paper")
    if paper:
        run = subprocess.run([sweep_mesh] + files + ["-o", out, "--report", report, "--quiet"] + paper["arguments"],
                             capture_output=True, text=True, timeout=600)
        if run.returncode != 0:
            problems.append("the paper's run (%s) exits %d: %s" % (" ".join(paper["arguments"]), run.returncode, run.stderr.strip()))
        else:
            p_points, p_cells, _, p_q = read_vtu(out)
            if abs(len(p_cells) / paper["hexahedra"] - 1) > 0.25:
                problems.append("the paper's run: %d hexahedra, the paper's %d" % (len(p_cells), paper["hexahedra"]))
            if p_q.min() < MIN_SCALED_JACOBIAN:
                problems.append("the paper's run: min scaled Jacobian %.3f" % p_q.min())
            print("%-32s      paper's example %d (%s): %d hexahedra (the paper's %d), min scaled Jacobian %.3f, mean %.3f"
                  % (a["name"], paper["example"], " ".join(paper["arguments"]), len(p_cells), paper["hexahedra"],
                     p_q.min(), p_q.mean()))
    text = ("%d parts, %d hexahedra (%s), %d faces between parts, min scaled Jacobian %.3f (per part %s), mean %.3f, "
            "volume %+.2f %%, boundary within %.1e and interfaces within %.1e of the diagonal"
            % (len(files), len(cells), "+".join(map(str, per_part)), len(between), q.min(),
               "/".join("%.3f" % q[blocks == b].min() for b in range(1, len(files) + 1)), q.mean(), 100 * error,
               worst / diagonal, worst_interface / diagonal))
    return text, problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sweep-mesh", required=True)
    ap.add_argument("--data", default=DATA)
    ap.add_argument("--only", default="")
    ap.add_argument("--family", type=int, default=0, metavar="N",
                    help="make the first N assemblies of the randomized family (make_assemblies.py --family) and check those")
    ap.add_argument("--not-imprinted", action="store_true",
                    help="with --family: the parts triangulated one by one (make_assemblies.py --not-imprinted)")
    ap.add_argument("--kinds", default="",
                    help="with --family: the kinds, in turn (make_assemblies.py --kinds; e.g. crank)")
    args = ap.parse_args()
    family_dir = None
    if args.family:
        family_dir = tempfile.mkdtemp(prefix="assembly_family_")
        subprocess.run([sys.executable, os.path.join(DATA, "make_assemblies.py"), "--family", str(args.family),
                        "--out", family_dir] + (["--not-imprinted"] if args.not_imprinted else []) +
                       (["--kinds", args.kinds] if args.kinds else []),
                       check=True, capture_output=True)
        args.data = family_dir
    assemblies = json.load(open(os.path.join(args.data, "assemblies.json")))
    if args.only:
        names = args.only.split(",")
        assemblies = [a for a in assemblies if a["name"] in names]
    failed = 0
    with tempfile.TemporaryDirectory() as work:
        for a in assemblies:
            text, problems = check_assembly(args.sweep_mesh, a, args.data, work)
            failed += bool(problems)
            print("%-32s %s %s" % (a["name"], "FAIL" if problems else "ok  ", text))
            for p in problems:
                print("%-32s   - %s" % ("", p))
    print("%d of %d assemblies as expected" % (len(assemblies) - failed, len(assemblies)))
    if family_dir:
        import shutil
        shutil.rmtree(family_dir)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
