#!/usr/bin/python3
"""Pictures of the faces that sweep_mesh finds on the bundled CAD parts, for the manual.

    xvfb-run -a /usr/bin/python3 doc/Sweep_mesher_3/make_face_pictures.py --sweep-mesh PATH

runs `sweep_mesh PART --faces FACES.vtu` on each part of PARTS (test/Sweep_mesher_3/data/cad_parts),
reads the faces back with VTK and renders them side by side into doc/Sweep_mesher_3/fig/faces.png:
the source cap red, the target cap blue, every linking face in its own grey-green (composite
faces are one colour), and, for a refused part, every face at sharp edges in its own colour.
"""

import argparse
import os
import subprocess
import tempfile

import vtk

HERE = os.path.dirname(os.path.abspath(__file__))
PARTS_DIR = os.path.normpath(os.path.join(HERE, "..", "..", "test", "Sweep_mesher_3", "data", "cad_parts"))
PARTS = ["slab_rounded", "hex_nut_chamfered", "grooved_shaft", "curved_cover", "stepped_pin"]
# Where each part is seen from (default (1, -1.6, 1.1)); the cover from outside its outer cap.
VIEW_FROM = {"curved_cover": (2.2, 1.2, 1.1)}
LINKING = [(0.55, 0.75, 0.55), (0.75, 0.8, 0.6), (0.5, 0.65, 0.65), (0.7, 0.7, 0.5), (0.6, 0.8, 0.75)]
UNASSIGNED = [(0.9, 0.6, 0.2), (0.3, 0.7, 0.9), (0.8, 0.3, 0.6), (0.5, 0.8, 0.3), (0.9, 0.85, 0.3)]


def colored_faces(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    face = grid.GetCellData().GetArray("FaceId")
    role = grid.GetCellData().GetArray("Role")
    colors = vtk.vtkUnsignedCharArray()
    colors.SetNumberOfComponents(3)
    colors.SetName("Colors")
    for c in range(grid.GetNumberOfCells()):
        r, f = int(role.GetValue(c)), int(face.GetValue(c))
        rgb = {1: (0.85, 0.25, 0.2), 2: (0.2, 0.35, 0.85)}.get(r) or (LINKING if r == 0 else UNASSIGNED)[f % 5]
        colors.InsertNextTuple3(*(int(255 * x) for x in rgb))
    grid.GetCellData().SetScalars(colors)
    surface = vtk.vtkDataSetSurfaceFilter()
    surface.SetInputData(grid)
    normals = vtk.vtkPolyDataNormals()
    normals.SetInputConnection(surface.GetOutputPort())
    normals.SetFeatureAngle(30)
    normals.Update()
    return normals.GetOutput()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sweep-mesh", required=True)
    ap.add_argument("--out", default=os.path.join(HERE, "fig", "faces.png"))
    args = ap.parse_args()
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(400 * len(PARTS), 400)
    with tempfile.TemporaryDirectory() as work:
        for k, name in enumerate(PARTS):
            faces = os.path.join(work, name + "_faces.vtu")
            subprocess.run([args.sweep_mesh, os.path.join(PARTS_DIR, name + ".off"), "-o",
                            os.path.join(work, name + ".vtu"), "--faces", faces, "--quiet"], check=False)
            mapper = vtk.vtkPolyDataMapper()
            mapper.SetInputData(colored_faces(faces))
            actor = vtk.vtkActor()
            actor.SetMapper(mapper)
            renderer = vtk.vtkRenderer()
            renderer.SetViewport(k / len(PARTS), 0, (k + 1) / len(PARTS), 1)
            renderer.SetBackground(1, 1, 1)
            renderer.AddActor(actor)
            camera = renderer.GetActiveCamera()
            camera.SetPosition(*VIEW_FROM.get(name, (1, -1.6, 1.1)))
            camera.SetFocalPoint(0, 0, 0)
            camera.SetViewUp(0, 0, 1)
            renderer.ResetCamera()
            camera.Zoom(0.9)
            text = vtk.vtkTextActor()
            text.SetInput(name.replace("_", " "))
            text.GetTextProperty().SetColor(0, 0, 0)
            text.GetTextProperty().SetFontSize(18)
            text.SetPosition(10, 10)
            renderer.AddActor2D(text)
            window.AddRenderer(renderer)
        window.Render()
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(window)
        grab.Update()
        writer = vtk.vtkPNGWriter()
        writer.SetFileName(args.out)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
    print("wrote", args.out)


if __name__ == "__main__":
    main()
