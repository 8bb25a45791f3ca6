#!/usr/bin/python3
# Copyright (c) 2026 Sweep_mesher_3 contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Checks of sweep_mesh --picture, with VTK's own PNG reader (independent of the writer's code).

  check_picture.py PICTURE.png [--width W --height H] [--no-cut | --blocks]
      the picture has the size asked, is not blank, and (unless --no-cut) has colored pixels
      from the scaled Jacobian view (with --blocks: from an assembly's parts, colored by part);
      no temporary file is left next to it
  check_picture.py --without-display SWEEP_MESH INPUT
      without DISPLAY, sweep_mesh --picture exits non-zero with a clear message, writes nothing
  check_picture.py --without-vtk SWEEP_MESH INPUT
      a build without VTK refuses --picture as a usage error (exit 2) and writes nothing
"""
import glob
import os
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def fail(message):
    print("check_picture.py: FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def read_png(filename):
    reader = vtkPNGReader()
    if not reader.CanReadFile(filename):
        fail(f"{filename} is not a PNG that VTK can read")
    reader.SetFileName(filename)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)
    return width, height, pixels[:, :, :3].astype(np.int32)


def check_png(filename, width, height, cut, what="scaled Jacobian view"):
    if not os.path.isfile(filename):
        fail(f"no picture {filename}")
    leftovers = glob.glob(glob.escape(filename) + ".tmp*")
    if leftovers:
        fail(f"temporary files left behind: {leftovers}")
    w, h, rgb = read_png(filename)
    if (w, h) != (width, height):
        fail(f"{filename} is {w}x{h}, not {width}x{height}")
    not_white = np.any(rgb < 245, axis=2).mean()
    if not_white < 0.05:
        fail(f"only {100 * not_white:.2f}% of the pixels differ from the white background")
    # Grey surface, black edges and text have equal channels; the scaled Jacobian colors do not.
    colored = (rgb.max(axis=2) - rgb.min(axis=2) > 60).mean()
    if cut and colored < 0.005:
        fail(f"only {100 * colored:.3f}% colored pixels: no {what}")
    if not cut and colored > 0.001:
        fail(f"{100 * colored:.3f}% colored pixels in a picture without the cut view")
    print(f"{filename}: {w}x{h}, {100 * not_white:.1f}% drawn, {100 * colored:.2f}% colored, "
          f"{os.path.getsize(filename)} bytes")


def check_refusal(sweep_mesh, solid, env, expected_status, expected_message, stem):
    outputs = [stem + ".png", stem + ".vtu"]
    for f in outputs:
        if os.path.exists(f):
            os.remove(f)
    run = subprocess.run([sweep_mesh, solid, "--size", "0.25", "-o", outputs[1], "--picture", outputs[0],
                          "--picture-cut"], env=env, capture_output=True, text=True, timeout=600)
    if expected_status is None and run.returncode == 0:
        fail(f"exit status 0 {stem}")
    if expected_status is not None and run.returncode != expected_status:
        fail(f"exit status {run.returncode}, not {expected_status} {stem}: {run.stderr}")
    if expected_message not in run.stderr:
        fail(f"stderr lacks '{expected_message}': {run.stderr!r}")
    written = [f for f in outputs + glob.glob(glob.escape(stem) + ".png.tmp*") if os.path.exists(f)]
    if written:
        fail(f"files written {stem}: {written}")
    print(f"{stem}: exit {run.returncode}, '{run.stderr.strip().splitlines()[0]}', nothing written")


def main(argv):
    if len(argv) == 3 and argv[0] == "--without-display":
        env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
        check_refusal(argv[1], argv[2], env, None, "no X display for the offscreen renderer", "without_display")
    elif len(argv) == 3 and argv[0] == "--without-vtk":
        check_refusal(argv[1], argv[2], dict(os.environ), 2,
                      "--picture needs a build with -DSWEEP_MESHER_3_WITH_VTK=ON", "without_vtk")
    elif argv and not argv[0].startswith("--"):
        width, height, cut, what = 1200, 900, True, "scaled Jacobian view"
        rest = argv[1:]
        while rest:
            if rest[0] == "--no-cut":
                cut = False
                rest = rest[1:]
            elif rest[0] == "--blocks":
                what = "colors of the parts"
                rest = rest[1:]
            elif rest[0] in ("--width", "--height") and len(rest) >= 2:
                if rest[0] == "--width":
                    width = int(rest[1])
                else:
                    height = int(rest[1])
                rest = rest[2:]
            else:
                fail(f"unknown argument {rest[0]}")
        check_png(argv[0], width, height, cut, what)
    else:
        print(__doc__, file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main(sys.argv[1:])
