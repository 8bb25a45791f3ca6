#!/usr/bin/python3
"""The bundled CAD parts (test/Sweep_mesher_3/data/cad_parts, made by make_cad_parts.py) through
sweep_mesh at its defaults, each checked by readers we did not write:

    /usr/bin/python3 cad_parts.py --sweep-mesh PATH [--parts DIR] [--only NAME,...] [--float-stl OFFSET]

A sweepable part must exit 0 with no inverted hexahedron and a minimum scaled Jacobian of at
least 0.2 (Verdict, through VTK's reader of the VTU), its mesh volume within 3 % of the CAD
volume and every boundary node of the mesh on the input surface (within 1e-6 of the bounding-box
diagonal, VTK's cell locator). A part that is not one-to-one sweepable must exit 1 with one line
naming its reason (the part's `reason_words`) and write nothing. Prints one line per part (the
actual figures) and exits 1 when any part fails.

With --float-stl OFFSET each part is first moved by OFFSET along every axis and written as a
binary STL, as a CAD system exports it: its coordinates rounded to 32-bit floats (6e-8 of their
magnitude: 1.5e-6 of a part of size 4 at OFFSET 100). The expectations are the same; volume and
boundary are checked against the rounded triangles.
"""

import argparse
import json
import os
import struct
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

HERE = os.path.dirname(os.path.abspath(__file__))
PARTS = os.path.normpath(os.path.join(HERE, "..", "data", "cad_parts"))
MIN_SCALED_JACOBIAN = 0.2
VOLUME_TOLERANCE = 0.03
ON_SURFACE = 1e-6

sys.path.insert(0, os.path.normpath(os.path.join(HERE, "..", "..", "..", "benchmark", "Sweep_mesher_3")))
from benchmark_common import HEX_FACES, hexahedra_volume  # noqa: E402

def read_vtu(path):
    return read_vtu_grid(path)[1:]


def read_vtu_grid(path):
    """VTK's grid of a VTU file of hexahedra, its points, its cells and Verdict's scaled Jacobians."""
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    cells = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 8)
    quality = vtk.vtkMeshQuality()
    quality.SetInputData(grid)
    quality.SetHexQualityMeasureToScaledJacobian()
    quality.Update()
    q = vtk_to_numpy(quality.GetOutput().GetCellData().GetArray("Quality"))
    return grid, points, cells, q


def boundary_nodes(cells):
    count = {}
    for c in cells:
        for f in HEX_FACES:
            key = tuple(sorted(c[list(f)]))
            count[key] = count.get(key, 0) + 1
    return sorted({v for key, n in count.items() if n == 1 for v in key})


def distance_to_input(path, points):
    # VTK 9.1 of Debian 12 has no OFF reader: read the ASCII OFF (our own make_cad_parts output) here.
    V, F = read_off(path)
    poly = vtk.vtkPolyData()
    vp = vtk.vtkPoints()
    for p in V:
        vp.InsertNextPoint(*p)
    poly.SetPoints(vp)
    tris = vtk.vtkCellArray()
    for t in F:
        tris.InsertNextCell(3, t)
    poly.SetPolys(tris)
    locator = vtk.vtkCellLocator()
    locator.SetDataSet(poly)
    locator.BuildLocator()
    worst = 0.0
    closest, cell, sub, d2 = [0.0, 0.0, 0.0], vtk.reference(0), vtk.reference(0), vtk.reference(0.0)
    for p in points:
        locator.FindClosestPoint(list(p), closest, cell, sub, d2)
        worst = max(worst, float(d2) ** 0.5)
    return worst, float(np.linalg.norm(V.max(0) - V.min(0)))


def read_off(path):
    lines = [l for l in open(path) if l.strip() and not l.startswith("#")]
    nv, nf = map(int, lines[1].split()[:2])
    V = np.array([list(map(float, l.split()[:3])) for l in lines[2:2 + nv]])
    F = [list(map(int, l.split()[1:4])) for l in lines[2 + nv:2 + nv + nf]]
    return V, F


def as_float_stl(path, offset, work):
    """The part moved by `offset` as a binary STL of 32-bit floats, and the same triangles as an
    OFF file of the rounded coordinates (for the checks)."""
    V, F = read_off(path)
    rounded = (V + offset).astype(np.float32)
    name = os.path.splitext(os.path.basename(path))[0]
    stl = os.path.join(work, name + ".stl")
    with open(stl, "wb") as out:
        out.write(b"float STL of %s" % name.encode() + b" " * (80 - 13 - len(name)))
        out.write(struct.pack("<I", len(F)))
        for t in F:
            out.write(struct.pack("<3f", 0, 0, 0))
            for v in t:
                out.write(struct.pack("<3f", *rounded[v]))
            out.write(struct.pack("<H", 0))
    off = os.path.join(work, name + "_rounded.off")
    with open(off, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        for p in rounded.astype(float):
            out.write("%r %r %r\n" % tuple(p))
        for t in F:
            out.write("3 %d %d %d\n" % tuple(t))
    return stl, off


def check_part(sweep_mesh, part, folder, work, float_stl_offset=None):
    path = os.path.join(folder, part["file"])
    mesh_input = path
    if float_stl_offset is not None:
        mesh_input, path = as_float_stl(path, float_stl_offset, work)
    out = os.path.join(work, part["name"] + ".vtu")
    run = subprocess.run([sweep_mesh, mesh_input, "-o", out, "--quiet"], capture_output=True, text=True, timeout=600)
    message = run.stderr.strip()
    problems = []
    if not part["sweepable"]:
        if run.returncode != 1:
            problems.append("exit %d, expected 1" % run.returncode)
        if os.path.exists(out):
            problems.append("an output was written")
        if len(message.splitlines()) != 1:
            problems.append("%d lines of message" % len(message.splitlines()))
        missing = [w for w in part["reason_words"] if w not in message]
        if missing:
            problems.append("the message lacks %s" % missing)
        return "refused: %s" % message, problems
    if run.returncode != 0:
        return "exit %d: %s" % (run.returncode, message), ["exit %d, expected 0" % run.returncode]
    points, cells, q = read_vtu(out)
    volume = hexahedra_volume(points, cells)
    error = volume / part["volume"] - 1
    worst, diagonal = distance_to_input(path, points[boundary_nodes(cells)])
    if (q <= 0).any():
        problems.append("%d inverted" % int((q <= 0).sum()))
    if q.min() < MIN_SCALED_JACOBIAN:
        problems.append("min scaled Jacobian %.3f < %.1f" % (q.min(), MIN_SCALED_JACOBIAN))
    if abs(error) > VOLUME_TOLERANCE:
        problems.append("volume %+.2f %%" % (100 * error))
    if worst > ON_SURFACE * diagonal:
        problems.append("a boundary node %.3g off the input (diagonal %.3g)" % (worst, diagonal))
    return ("%d hexahedra, min scaled Jacobian %.3f, mean %.3f, volume %+.2f %%, boundary within %.1e of the diagonal"
            % (len(cells), q.min(), q.mean(), 100 * error, worst / diagonal)), problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sweep-mesh", required=True)
    ap.add_argument("--parts", default=PARTS)
    ap.add_argument("--only", default="")
    ap.add_argument("--float-stl", type=float, default=None, metavar="OFFSET",
                    help="mesh each part moved by OFFSET and written as a float binary STL")
    args = ap.parse_args()
    parts = json.load(open(os.path.join(args.parts, "parts.json")))
    if args.only:
        names = args.only.split(",")
        parts = [p for p in parts if p["name"] in names]
    failed = 0
    with tempfile.TemporaryDirectory() as work:
        for part in parts:
            text, problems = check_part(args.sweep_mesh, part, args.parts, work, args.float_stl)
            failed += bool(problems)
            print("%-18s %s %s" % (part["name"], "FAIL" if problems else "ok  ", text))
            for p in problems:
                print("%-18s   - %s" % ("", p))
    print("%d of %d parts as expected" % (len(parts) - failed, len(parts)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
