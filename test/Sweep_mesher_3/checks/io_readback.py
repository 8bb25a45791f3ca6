#!/usr/bin/python3
# Copyright (c) 2026 Sweep_mesher_3 contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Reads the files written by test_io (<stem>.vtu, <stem>.msh, <stem>.mesh) with independent
readers (meshio for all three, the gmsh Python API for the .msh, VTK's XML reader for the .vtu
when vtkmodules is importable) and compares them with
<stem>_expected.txt. Exits non-zero with a message naming the file and the mismatch.

Usage: io_readback.py [stem]   (default stem: io_box; run from test_io's working directory)
"""
import sys

import numpy as np

RELATIVE_TOLERANCE = 1e-14
TAG_NAMES = {1: "source_cap", 2: "target_cap", 3: "linking_sides"}

failures = []


def fail(message):
    failures.append(message)
    print("MISMATCH: " + message, file=sys.stderr)


def read_expected(filename):
    with open(filename) as f:
        tokens = f.read().split()
    pos = 0

    def section(name):
        nonlocal pos
        if tokens[pos] != name:
            raise ValueError(f"{filename}: expected section '{name}', found '{tokens[pos]}'")
        count = int(tokens[pos + 1])
        pos += 2
        return count

    def take(n, convert):
        nonlocal pos
        values = [convert(t) for t in tokens[pos:pos + n]]
        pos += n
        return values

    n = section("points")
    points = np.array(take(3 * n, float)).reshape(n, 3)
    n = section("hexahedra")
    hexahedra = np.array(take(8 * n, int), dtype=np.int64).reshape(n, 8)
    n = section("quads")
    quad_rows = np.array(take(5 * n, int), dtype=np.int64).reshape(n, 5)
    if tokens[pos] != "cell_field":
        raise ValueError(f"{filename}: expected section 'cell_field'")
    field_name = tokens[pos + 1]
    n = int(tokens[pos + 2])
    pos += 3
    field_values = np.array(take(n, float))
    return {
        "points": points,
        "hexahedra": hexahedra,
        "quads": quad_rows[:, :4],
        "quad_tags": quad_rows[:, 4],
        "field_name": field_name,
        "field_values": field_values,
    }


def compare_points(source, points, expected):
    if points.shape != expected.shape:
        fail(f"{source}: {points.shape[0]} points, expected {expected.shape[0]}")
        return
    scale = np.max(np.abs(expected))
    tolerance = RELATIVE_TOLERANCE * np.maximum(np.abs(expected), scale * 1e-3)
    error = np.abs(points - expected)
    if np.any(error > tolerance):
        i = int(np.argmax(np.max(error / tolerance, axis=1)))
        fail(f"{source}: point {i} is {points[i].tolist()}, expected {expected[i].tolist()} "
             f"(relative tolerance {RELATIVE_TOLERANCE})")
    return float(np.max(error))


def compare_cells(source, what, cells, expected):
    cells = np.asarray(cells, dtype=np.int64)
    if cells.shape != expected.shape:
        fail(f"{source}: {what} array has shape {cells.shape}, expected {expected.shape}")
        return
    bad = np.nonzero(np.any(cells != expected, axis=1))[0]
    if bad.size:
        i = int(bad[0])
        fail(f"{source}: {what} {i} is {cells[i].tolist()}, expected {expected[i].tolist()} "
             f"({bad.size} differ)")


def compare_tagged_quads(source, quads, tags, expected):
    """Quads may come back grouped differently; compare them as (vertices, tag) multisets,
    keeping the vertex order (the orientation is part of what is checked)."""
    quads = np.asarray(quads, dtype=np.int64).reshape(-1, 4)
    tags = np.asarray(tags, dtype=np.int64).reshape(-1)
    if quads.shape[0] != expected["quads"].shape[0]:
        fail(f"{source}: {quads.shape[0]} boundary quads, expected {expected['quads'].shape[0]}")
        return
    for tag in TAG_NAMES:
        got = int(np.count_nonzero(tags == tag))
        want = int(np.count_nonzero(expected["quad_tags"] == tag))
        if got != want:
            fail(f"{source}: {got} quads tagged {tag} ({TAG_NAMES[tag]}), expected {want}")
    got = sorted(tuple(q) + (t,) for q, t in zip(quads.tolist(), tags.tolist()))
    want = sorted(tuple(q) + (t,) for q, t in
                  zip(expected["quads"].tolist(), expected["quad_tags"].tolist()))
    if got != want:
        missing = sorted(set(want) - set(got))[:3]
        fail(f"{source}: tagged quads differ, e.g. expected (v0 v1 v2 v3 tag) {missing} not found")


def cells_of_type(mesh, cell_type):
    blocks = [i for i, block in enumerate(mesh.cells) if block.type == cell_type]
    return blocks


def check_meshio_vtu(meshio, filename, expected):
    mesh = meshio.read(filename)
    compare_points(f"meshio {filename}", mesh.points, expected["points"])
    if [b.type for b in mesh.cells] != ["hexahedron"]:
        fail(f"meshio {filename}: cell blocks {[b.type for b in mesh.cells]}, expected one hexahedron block")
        return
    compare_cells(f"meshio {filename}", "hexahedron", mesh.cells[0].data, expected["hexahedra"])
    name = expected["field_name"]
    if name not in mesh.cell_data:
        fail(f"meshio {filename}: no cell data '{name}' (found {sorted(mesh.cell_data)})")
    else:
        values = np.asarray(mesh.cell_data[name][0], dtype=float)
        if values.shape != expected["field_values"].shape or not np.array_equal(values, expected["field_values"]):
            fail(f"meshio {filename}: cell data '{name}' differs from the expected values")


def check_meshio_msh(meshio, filename, expected):
    mesh = meshio.read(filename)
    source = f"meshio {filename}"
    compare_points(source, mesh.points, expected["points"])
    hexahedron_blocks = cells_of_type(mesh, "hexahedron")
    quad_blocks = cells_of_type(mesh, "quad")
    if len(hexahedron_blocks) + len(quad_blocks) != len(mesh.cells):
        fail(f"{source}: unexpected cell types {[b.type for b in mesh.cells]}")
    hexahedra = np.concatenate([mesh.cells[i].data for i in hexahedron_blocks]) if hexahedron_blocks else np.zeros((0, 8))
    compare_cells(source, "hexahedron", hexahedra, expected["hexahedra"])
    physical = mesh.cell_data.get("gmsh:physical")
    if physical is None:
        fail(f"{source}: no gmsh:physical cell data")
        return
    for i in hexahedron_blocks:
        if np.any(np.asarray(physical[i]) != 1):
            fail(f"{source}: hexahedra with a physical tag other than 1 (volume)")
    quads = np.concatenate([mesh.cells[i].data for i in quad_blocks]) if quad_blocks else np.zeros((0, 4))
    tags = np.concatenate([physical[i] for i in quad_blocks]) if quad_blocks else np.zeros(0)
    compare_tagged_quads(source, quads, tags, expected)
    wanted_names = {"volume": (1, 3)}
    wanted_names.update({name: (tag, 2) for tag, name in TAG_NAMES.items()
                         if np.any(expected["quad_tags"] == tag)})
    found_names = {name: (int(v[0]), int(v[1])) for name, v in mesh.field_data.items()}
    if found_names != wanted_names:
        fail(f"{source}: physical names {found_names}, expected {wanted_names}")


def check_meshio_medit(meshio, filename, expected):
    mesh = meshio.read(filename)
    source = f"meshio {filename}"
    compare_points(source, mesh.points, expected["points"])
    hexahedron_blocks = cells_of_type(mesh, "hexahedron")
    quad_blocks = cells_of_type(mesh, "quad")
    if len(hexahedron_blocks) != 1 or len(quad_blocks) != 1 or len(mesh.cells) != 2:
        fail(f"{source}: cell blocks {[b.type for b in mesh.cells]}, expected quad and hexahedron")
        return
    refs = mesh.cell_data["medit:ref"]
    compare_cells(source, "hexahedron", mesh.cells[hexahedron_blocks[0]].data, expected["hexahedra"])
    if np.any(np.asarray(refs[hexahedron_blocks[0]]) != 1):
        fail(f"{source}: hexahedra with a reference other than 1")
    # MEDIT keeps the quads in mesh order: compare them one by one, not only as a set.
    compare_cells(source, "quad", mesh.cells[quad_blocks[0]].data, expected["quads"])
    compare_tagged_quads(source, mesh.cells[quad_blocks[0]].data, refs[quad_blocks[0]], expected)
    vertex_refs = mesh.point_data.get("medit:ref")
    if vertex_refs is None or np.any(np.asarray(vertex_refs) != 0):
        fail(f"{source}: vertex references are not all 0")


def check_gmsh_api(gmsh, filename, expected):
    source = f"gmsh {filename}"
    gmsh.initialize(["io_readback", "-v", "5"], readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.logger.start()
        gmsh.open(filename)
        messages = gmsh.logger.get()
        gmsh.logger.stop()
        # "Creating discrete ..." means an element block named an entity missing from $Entities.
        complaints = [m for m in messages
                      if m.startswith("Warning") or m.startswith("Error") or "Creating discrete" in m]
        if complaints:
            fail(f"{source}: gmsh reported {complaints}")

        node_tags, coordinates, _ = gmsh.model.mesh.getNodes()
        node_tags = np.asarray(node_tags, dtype=np.int64)
        order = np.argsort(node_tags)
        if not np.array_equal(node_tags[order], np.arange(1, len(node_tags) + 1)):
            fail(f"{source}: node tags are not 1..{len(node_tags)}")
        points = np.asarray(coordinates, dtype=float).reshape(-1, 3)[order]
        compare_points(source, points, expected["points"])

        types, element_tags, element_nodes = gmsh.model.mesh.getElements(3)
        if list(types) != [5]:
            fail(f"{source}: 3D element types {list(types)}, expected [5] (8-node hexahedron)")
        else:
            hexahedra = np.asarray(element_nodes[0], dtype=np.int64).reshape(-1, 8) - 1
            hexahedra = hexahedra[np.argsort(np.asarray(element_tags[0]))]
            compare_cells(source, "hexahedron", hexahedra, expected["hexahedra"])

        groups = sorted(gmsh.model.getPhysicalGroups())
        wanted_groups = sorted([(3, 1)] + [(2, t) for t in TAG_NAMES if np.any(expected["quad_tags"] == t)])
        if groups != wanted_groups:
            fail(f"{source}: physical groups {groups}, expected {wanted_groups}")
        if gmsh.model.getPhysicalName(3, 1) != "volume":
            fail(f"{source}: physical group (3, 1) is named '{gmsh.model.getPhysicalName(3, 1)}'")

        quads, tags = [], []
        for dim, tag in groups:
            if dim != 2:
                continue
            if gmsh.model.getPhysicalName(2, tag) != TAG_NAMES[tag]:
                fail(f"{source}: physical group (2, {tag}) is named '{gmsh.model.getPhysicalName(2, tag)}', "
                     f"expected '{TAG_NAMES[tag]}'")
            for entity in gmsh.model.getEntitiesForPhysicalGroup(2, tag):
                types, _, element_nodes = gmsh.model.mesh.getElements(2, entity)
                if list(types) != [3]:
                    fail(f"{source}: surface {entity} has element types {list(types)}, expected [3] (quadrangle)")
                    continue
                block = np.asarray(element_nodes[0], dtype=np.int64).reshape(-1, 4) - 1
                quads.append(block)
                tags.append(np.full(len(block), tag))
        if quads:
            compare_tagged_quads(source, np.concatenate(quads), np.concatenate(tags), expected)
        else:
            fail(f"{source}: no boundary quadrangles")
    finally:
        gmsh.finalize()


def check_vtk_reader(filename, expected):
    """VTK's own XML reader, the reference for .vtu (python3-vtk9; skipped if absent)."""
    source = f"vtk {filename}"
    try:
        from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
        from vtkmodules.vtkCommonCore import vtkCommand
    except ImportError:
        print(f"io_readback: vtkmodules not available, {source} skipped")
        return
    errors = []
    reader = vtkXMLUnstructuredGridReader()
    reader.AddObserver(vtkCommand.ErrorEvent, lambda *args: errors.append("error event"))
    reader.AddObserver(vtkCommand.WarningEvent, lambda *args: errors.append("warning event"))
    reader.SetFileName(filename)
    reader.Update()
    if errors:
        fail(f"{source}: the reader reported {errors}")
    grid = reader.GetOutput()
    points = np.array([grid.GetPoint(i) for i in range(grid.GetNumberOfPoints())]).reshape(-1, 3)
    compare_points(source, points, expected["points"])
    types = [grid.GetCellType(c) for c in range(grid.GetNumberOfCells())]
    if any(t != 12 for t in types):
        fail(f"{source}: cell types {sorted(set(types))}, expected only 12 (VTK_HEXAHEDRON)")
    cells = []
    for c in range(grid.GetNumberOfCells()):
        ids = grid.GetCell(c).GetPointIds()
        cells.append([ids.GetId(i) for i in range(ids.GetNumberOfIds())])
    compare_cells(source, "hexahedron", np.array(cells).reshape(-1, 8), expected["hexahedra"])
    array = grid.GetCellData().GetArray(expected["field_name"])
    if array is None:
        fail(f"{source}: no cell data '{expected['field_name']}'")
    else:
        values = np.array([array.GetValue(i) for i in range(array.GetNumberOfTuples())])
        if not np.array_equal(values, expected["field_values"]):
            fail(f"{source}: cell data '{expected['field_name']}' differs from the expected values")


def main():
    stem = sys.argv[1] if len(sys.argv) > 1 else "io_box"
    try:
        import meshio
        import gmsh
    except ImportError as e:
        print(f"io_readback: cannot import a reader ({e}); run with /usr/bin/python3", file=sys.stderr)
        return 2

    expected = read_expected(f"{stem}_expected.txt")
    checks = [
        (check_meshio_vtu, meshio, f"{stem}.vtu"),
        (check_meshio_msh, meshio, f"{stem}.msh"),
        (check_meshio_medit, meshio, f"{stem}.mesh"),
        (check_gmsh_api, gmsh, f"{stem}.msh"),
        (lambda _, filename, expected: check_vtk_reader(filename, expected), None, f"{stem}.vtu"),
    ]
    for check, module, filename in checks:
        try:
            check(module, filename, expected)
        except Exception as e:  # a reader that fails to parse is a mismatch too
            fail(f"reading {filename}: {type(e).__name__}: {e}")

    if failures:
        print(f"io_readback: {len(failures)} mismatch(es)", file=sys.stderr)
        return 1
    print(f"io_readback: {stem}.vtu, {stem}.msh, {stem}.mesh match {stem}_expected.txt "
          f"({len(expected['points'])} points, {len(expected['hexahedra'])} hexahedra, "
          f"{len(expected['quads'])} boundary quads)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
