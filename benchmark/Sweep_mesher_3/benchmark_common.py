"""Pieces shared by the benchmark scripts of Sweep_mesher_3 (run with /usr/bin/python3)."""

import json
import subprocess
import math
import os
import platform


def cpu_model():
    """The CPU model from /proc/cpuinfo, or the machine type."""
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.machine()


def machine_line():
    return "Machine: %s, %d cores, %s; one thread each." % (cpu_model(), os.cpu_count(), platform.platform())


def verdict_quality(points, cells, cell_type):
    """VTK vtkMeshQuality scaled Jacobian (Verdict) of the cells: a numpy array, one per cell.
    `cell_type` is "quad" (points in the plane, z = 0) or "hexahedron"."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    grid = vtk.vtkUnstructuredGrid()
    vp = vtk.vtkPoints()
    for p in points:
        vp.InsertNextPoint(p[0], p[1], p[2] if len(p) > 2 else 0.0)
    grid.SetPoints(vp)
    vtk_type = vtk.VTK_QUAD if cell_type == "quad" else vtk.VTK_HEXAHEDRON
    for c in cells:
        ids = vtk.vtkIdList()
        for v in c:
            ids.InsertNextId(int(v))
        grid.InsertNextCell(vtk_type, ids)
    mq = vtk.vtkMeshQuality()
    mq.SetInputData(grid)
    if cell_type == "quad":
        mq.SetQuadQualityMeasureToScaledJacobian()
    else:
        mq.SetHexQualityMeasureToScaledJacobian()
    mq.Update()
    return vtk_to_numpy(mq.GetOutput().GetCellData().GetArray("Quality"))


def vtu_hex_quality(path):
    """(min, mean, inverted count, count) of the hexahedra of a VTU file, read by VTK's own reader
    and measured by its Verdict (vtkMeshQuality, hex scaled Jacobian)."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    quality = vtk.vtkMeshQuality()
    quality.SetInputData(reader.GetOutput())
    quality.SetHexQualityMeasureToScaledJacobian()
    quality.Update()
    q = vtk_to_numpy(quality.GetOutput().GetCellData().GetArray("Quality"))
    return float(q.min()), float(q.mean()), int((q <= 0).sum()), len(q)


# The 6 faces of a VTK hexahedron (0-3 bottom, 4-7 top), each oriented outward for a positive cell.
HEX_FACES = ((0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7))


def read_vtu_hexahedra(path):
    """(points, hexahedra as an n x 8 index array) of a VTU file, read by VTK's own reader."""
    import numpy as np
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    types = vtk_to_numpy(grid.GetCellTypesArray())
    if not np.all(types == 12):
        raise ValueError("%s: cells other than hexahedra" % path)
    cells = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 8)
    return points, cells


def hexahedra_volume(points, cells):
    """The sum of the hexahedra's signed volumes, each split into 24 tetrahedra joining its centre
    to the 4 triangles of each face around the face's centre (exact for trilinear hexahedra)."""
    import numpy as np
    X = points[cells]                                   # n x 8 x 3
    centre = X.mean(axis=1)
    total = 0.0
    for face in HEX_FACES:
        Q = X[:, list(face)]                            # n x 4 x 3
        c = Q.mean(axis=1)
        for k in range(4):
            a, b = Q[:, k] - centre, Q[:, (k + 1) % 4] - centre
            total += float(np.sum(np.einsum("ij,ij->i", np.cross(a, b), c - centre))) / 6.0
    return total


def replace_results_section(results, marker, lines):
    """Writes `lines` (starting with `marker`) in place of that section of `results`: from the
    marker to the next "<!-- section: " marker or the end; appended when it is not there."""
    text = open(results).read() if os.path.exists(results) else ""
    start = text.find(marker)
    if start >= 0:
        end = text.find("<!-- section: ", start + len(marker))
        text = text[:start] + "\n".join(lines) + ("\n" + text[end:] if end >= 0 else "")
    else:
        text = text.rstrip("\n") + "\n\n" + "\n".join(lines)
    open(results, "w").write(text)


def build_release_target(root, build, target):
    """Configures `root` in `build` (Release, benchmarks on) and builds `target`; returns nothing."""
    import subprocess
    subprocess.run(["cmake", "-S", root, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                    "-DSWEEP_MESHER_3_BUILD_BENCHMARKS=ON"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", build, "--target", target], check=True, stdout=subprocess.DEVNULL)


def log_log_slope(xs, ys):
    """Least-squares slope of log y against log x: 1 is linear growth."""
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)


def run_with_report(sweep_mesh, arguments, report):
    """Runs sweep_mesh ARGUMENTS --report REPORT under GNU time; its report, with "peak_kib"."""
    command = ["/usr/bin/time", "-f", "%M", sweep_mesh] + arguments + ["--report", report]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, check=True)
    with open(report) as f:
        r = json.load(f)
    r["peak_kib"] = int(done.stderr.strip().splitlines()[-1])
    return r
