#!/usr/bin/env python3
"""Reads the examples' output with readers we did not write and checks it.

- elliptic_loft.vtu and twisted_tube.vtu (VTK's XML reader): cell count, and the
  "scaled_jacobian" array written by Sweep_mesher_3 against VTK's own Verdict
  (vtkMeshQuality) computed on the same cells, to 1e-9; no inverted cell.
- solid_hexahedra.vtu (make_sweep_mesh_3 in sweep_solid): cell count and quality;
- toothed_prism.vtu and toothed_prism.json from sweep_mesh: the report's counts against the mesh.
- assembly_hexahedra.vtu from sweep_assembly (meshio): one BlockId per part (1, 2, 3), and VTK's
  quality of the whole;
- bent_rod.vtu / .msh / .mesh (meshio): the same points and hexahedra in all three files,
  and the counts the example reports (768 hexahedra, 949 vertices, 320 boundary quads).
- target_cap_*.svg from smooth_target_cap (Python's XML parser): the same quadrilaterals in all
  three pictures, the folded ones (found here from the corners' turns) exactly the red ones,
  some after the projection, none on the source cap or after the smoothing.
Exit status 1 on any mismatch.
"""
import sys

import meshio
import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersVerdict import vtkMeshQuality
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def check_quality(path, expected_cells, min_scaled_jacobian):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    check(grid.GetNumberOfCells() == expected_cells,
          f"{path}: {grid.GetNumberOfCells()} cells, expected {expected_cells}")
    ours = vtk_to_numpy(grid.GetCellData().GetArray("scaled_jacobian"))
    quality = vtkMeshQuality()
    quality.SetInputData(grid)
    quality.SetHexQualityMeasureToScaledJacobian()
    quality.Update()
    verdict = vtk_to_numpy(quality.GetOutput().GetCellData().GetArray("Quality"))
    worst = np.max(np.abs(ours - verdict) / np.maximum(1.0, np.abs(verdict)))
    check(worst <= 1e-9, f"{path}: our scaled Jacobian differs from VTK's Verdict by {worst}")
    check(verdict.min() >= min_scaled_jacobian,
          f"{path}: Verdict minimum scaled Jacobian {verdict.min()} < {min_scaled_jacobian}")
    print(f"{path}: {len(verdict)} hexahedra, Verdict scaled Jacobian min {verdict.min():.4f} "
          f"mean {verdict.mean():.4f}, agrees with ours to {worst:.1e}")
    return verdict.min()


def cells_of(mesh, kind):
    return np.concatenate([block.data for block in mesh.cells if block.type == kind]) \
        if any(block.type == kind for block in mesh.cells) else np.zeros((0, 4), dtype=int)


def check_formats(basename, hexahedra, vertices, quads):
    meshes = {ext: meshio.read(basename + ext) for ext in (".vtu", ".msh", ".mesh")}
    reference = meshes[".vtu"]
    check(len(reference.points) == vertices, f"{basename}.vtu: {len(reference.points)} points, expected {vertices}")
    for ext, mesh in meshes.items():
        check(np.array_equal(mesh.points, reference.points), f"{basename}{ext}: points differ from the .vtu")
        hexes = cells_of(mesh, "hexahedron")
        check(len(hexes) == hexahedra, f"{basename}{ext}: {len(hexes)} hexahedra, expected {hexahedra}")
        check(np.array_equal(hexes, cells_of(reference, "hexahedron")), f"{basename}{ext}: hexahedra differ")
        if ext != ".vtu":
            check(len(cells_of(mesh, "quad")) == quads, f"{basename}{ext}: {len(cells_of(mesh, 'quad'))} quads, expected {quads}")
    print(f"{basename}.vtu/.msh/.mesh: {hexahedra} hexahedra and {vertices} points, identical in all three")


check_quality("solid_hexahedra.vtu", 1002, 0.7)  # sweep_solid: the toothed prism at size 0.25 (min 0.761)
check_quality("elliptic_loft.vtu", 2112, 0.5)
check_quality("twisted_tube.vtu", 1280, 0.2)
check_formats("bent_rod", 768, 949, 320)

# sweep_assembly: the plate and its two pins, one mesh with a BlockId per part.
assembly = meshio.read("assembly_hexahedra.vtu")
blocks = np.concatenate(assembly.cell_data["BlockId"])
check(sorted(set(blocks.tolist())) == [1, 2, 3], f"assembly_hexahedra.vtu: BlockId values {sorted(set(blocks.tolist()))}")
check_quality("assembly_hexahedra.vtu", len(blocks), 0.7)  # measured 0.749
print(f"assembly_hexahedra.vtu: hexahedra per BlockId {[int((blocks == b).sum()) for b in (1, 2, 3)]}")

# smooth_target_cap: the folded quadrilaterals of each picture, counted here.
import xml.etree.ElementTree as ElementTree


def svg_quads(path):
    quads = []
    for polygon in ElementTree.parse(path).getroot().iter("{http://www.w3.org/2000/svg}polygon"):
        corners = np.array([[float(x) for x in pair.split(",")] for pair in polygon.get("points").split()])
        edges = np.roll(corners, -1, axis=0) - corners
        turns = edges[:, 0] * np.roll(edges, -1, axis=0)[:, 1] - edges[:, 1] * np.roll(edges, -1, axis=0)[:, 0]
        quads.append((len(corners), bool((turns <= 0).any()), polygon.get("fill") == "#e04030"))
    return quads


pictures = {stage: svg_quads(f"target_cap_{stage}.svg") for stage in ("source", "projected", "smoothed")}
for stage, quads in pictures.items():
    folded = sum(q[1] for q in quads)
    check(all(q[0] == 4 for q in quads), f"target_cap_{stage}.svg: a polygon without 4 corners")
    check(len(quads) == len(pictures["source"]), f"target_cap_{stage}.svg: {len(quads)} quadrilaterals")
    check(all(q[1] == q[2] for q in quads), f"target_cap_{stage}.svg: the red quadrilaterals are not the folded ones")
    check((folded > 0) == (stage == "projected"), f"target_cap_{stage}.svg: {folded} folded quadrilaterals")
    print(f"target_cap_{stage}.svg: {len(quads)} quadrilaterals, {folded} folded")

# sweep_mesh on the bundled toothed prism: its mesh and its JSON report agree.
import json
with open("toothed_prism.json") as f:
    report = json.load(f)
check(report["inverted"] == 0, f"toothed_prism.json: {report['inverted']} inverted")
verdict_min = check_quality("toothed_prism.vtu", report["hexahedra"], 0.2)
check(abs(report["min_scaled_jacobian"] - verdict_min) <= 1e-9,
      f"toothed_prism.json: min scaled Jacobian {report['min_scaled_jacobian']} but VTK finds {verdict_min}")
for f in failures:
    print("FAILED:", f, file=sys.stderr)
sys.exit(1 if failures else 0)
