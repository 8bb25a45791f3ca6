#!/usr/bin/env python3
"""Compare the hexahedron qualities of Sweep_mesher_3 with VTK's Verdict.

Reads the file written by test_quality (one hexahedron a line: label, 24 coordinates in
VTK_HEXAHEDRON order, our scaled Jacobian, our condition number), builds one
vtkUnstructuredGrid of all the hexahedra, runs vtkMeshQuality with the hexahedron measure
set to ScaledJacobian and then to Condition, and compares each value with ours.

Tolerance: |ours - vtk| <= 1e-9 * max(1, |ours|, |vtk|) (relative, with an absolute floor
of 1e-9 since scaled Jacobians lie in [-1, 1] and may be 0). Verdict's "huge" values
(1e30 for a degenerate scaled Jacobian, 1e30/3 for the condition number of an inverted or
flat hexahedron) are plain numbers for this rule: both sides must report the same huge
value, and a huge value on one side only is a mismatch.

Exit status 0 if everything matches, 1 on a mismatch, 2 on a bad input file.
Run with Debian's /usr/bin/python3 (python3-vtk9).
"""
import sys

from vtkmodules.vtkCommonCore import vtkPoints, vtkVersion
from vtkmodules.vtkCommonDataModel import vtkUnstructuredGrid, VTK_HEXAHEDRON
from vtkmodules.vtkFiltersVerdict import vtkMeshQuality

REL_TOL = 1e-9
HUGE = 1e29  # anything above is one of Verdict's "undefined" values


def read_samples(path):
    samples = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith('#'):
                continue
            fields = line.split()
            if len(fields) != 27:
                raise ValueError(f"{path}:{number}: expected 27 fields, got {len(fields)}")
            values = [float(x) for x in fields[1:]]
            points = [tuple(values[3 * i:3 * i + 3]) for i in range(8)]
            samples.append((fields[0], points, values[24], values[25]))
    if not samples:
        raise ValueError(f"{path}: no samples")
    return samples


def vtk_quality(grid, measure):
    quality = vtkMeshQuality()
    quality.SetInputData(grid)
    if measure == 'scaled_jacobian':
        quality.SetHexQualityMeasureToScaledJacobian()
    else:
        quality.SetHexQualityMeasureToCondition()
    quality.Update()
    array = quality.GetOutput().GetCellData().GetArray('Quality')
    return [array.GetValue(i) for i in range(array.GetNumberOfTuples())]


def same(ours, theirs):
    if (ours > HUGE) != (theirs > HUGE):
        return False
    return abs(ours - theirs) <= REL_TOL * max(1.0, abs(ours), abs(theirs))


def main(argv):
    path = argv[1] if len(argv) > 1 else 'quality_samples.txt'
    try:
        samples = read_samples(path)
    except (OSError, ValueError) as e:
        print(f"quality_verdict: cannot read samples: {e}", file=sys.stderr)
        return 2

    points = vtkPoints()
    points.SetDataTypeToDouble()
    grid = vtkUnstructuredGrid()
    grid.Allocate(len(samples))
    for _, hex_points, _, _ in samples:
        first = points.GetNumberOfPoints()
        for p in hex_points:
            points.InsertNextPoint(*p)
        grid.InsertNextCell(VTK_HEXAHEDRON, 8, list(range(first, first + 8)))
    grid.SetPoints(points)

    vtk_values = {
        'scaled_jacobian': vtk_quality(grid, 'scaled_jacobian'),
        'condition': vtk_quality(grid, 'condition'),
    }
    failures = 0
    inverted = 0
    for i, (label, _, sj, cond) in enumerate(samples):
        vsj = vtk_values['scaled_jacobian'][i]
        vcond = vtk_values['condition'][i]
        if sj <= 0:
            inverted += 1
        for name, ours, theirs in (('scaled Jacobian', sj, vsj), ('condition', cond, vcond)):
            if not same(ours, theirs):
                failures += 1
                print(f"MISMATCH {label}: {name} ours {ours!r} VTK {theirs!r}", file=sys.stderr)
    print(f"quality_verdict: VTK {vtkVersion.GetVTKVersion()}, {len(samples)} hexahedra "
          f"({inverted} with scaled Jacobian <= 0), {failures} mismatch(es), "
          f"tolerance {REL_TOL} relative")
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
