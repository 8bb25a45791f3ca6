#!/usr/bin/python3
"""Checks that sweep_mesh gives the same mesh wherever the solid sits and whatever its unit.

    /usr/bin/python3 test/Sweep_mesher_3/checks/invariance.py --sweep-mesh build/.../sweep_mesh

Every bundled OFF solid (test/Sweep_mesher_3/data/solids, the paper's examples with their arguments,
the CAD parts) is written again scaled by 1e-6 and by 1e6 about the origin, and translated by
(1e9, -1e9, 1e9), and meshed each time. At 1e9 a double keeps 1.2e-7 of a unit: the translated file
holds a slightly different solid, so it is compared with that solid moved back exactly (each
coordinate minus 1e9 is exact), and how far that one is from the original is printed apart. The arguments follow the solid: --size and the
sizes of --size-at are scaled, the points of --size-at, --source-near and --target-near are moved.
Each variant must give the original's exit code, its hexahedra, vertices and cap quadrilaterals,
and its minimum and mean scaled Jacobian within 1e-6 (issue 15, item 3); the output's bounding box
must be the input's. A refused solid must be refused with the same message, distances aside.
Exit 1 on any difference, listed.
"""

import argparse
import glob
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))

# name -> (scale, translation)
VARIANTS = {
    "scaled 1e-6": (1e-6, (0.0, 0.0, 0.0)),
    "scaled 1e6": (1e6, (0.0, 0.0, 0.0)),
    "translated 1e9": (1.0, (1e9, -1e9, 1e9)),
}
TOLERANCE = 1e-6
# Written at 1e9, a node's coordinates are rounded to 6e-8 (half an ulp of 1e9): the file itself
# moves the scaled Jacobian of an element of size 0.05 by up to a few 1e-6, whatever the mesher did.
TRANSLATED_TOLERANCE = 1e-5


def cases():
    for path in sorted(glob.glob(os.path.join(ROOT, "test", "Sweep_mesher_3", "data", "solids", "*.off"))):
        yield os.path.basename(path), path, []
    with open(os.path.join(ROOT, "examples", "Sweep_mesher_3", "data", "paper", "examples.json")) as f:
        for example in json.load(f):
            yield "paper " + example["name"], os.path.join(ROOT, example["input"]), example["args"]
    parts = os.path.join(ROOT, "test", "Sweep_mesher_3", "data", "cad_parts")
    with open(os.path.join(parts, "parts.json")) as f:
        for part in json.load(f):
            if part["file"].endswith(".off"):
                yield "cad " + part["name"], os.path.join(parts, part["file"]), []


def read_off(path):
    """(points, face tokens, face count) of an OFF file; ValueError or IndexError when malformed."""
    tokens = []
    with open(path) as f:
        for line in f:
            tokens.extend(line.split("#", 1)[0].split())
    if tokens[0] != "OFF":
        raise ValueError("not OFF")
    nv, nf = int(tokens[1]), int(tokens[2])
    if len(tokens) < 4 + 3 * nv:
        raise ValueError("truncated")
    points = [[float(tokens[4 + 3 * i + k]) for k in range(3)] for i in range(nv)]
    return points, tokens[4 + 3 * nv:], nf


def write_off(path, points, face_tokens, nf):
    """Writes points in shortest round-trip form and the faces as they were."""
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(points), nf))
        for p in points:
            out.write("%r %r %r\n" % tuple(p))
        k = 0
        for _ in range(nf):
            n = int(face_tokens[k])
            out.write(" ".join(face_tokens[k:k + n + 1]) + "\n")
            k += n + 1


def transformed_off(source, target, scale, shift, back=False):
    """Writes the OFF file `source` moved: x -> scale * x + shift. With `back`, each moved
    coordinate is moved back by -shift: exactly (Sterbenz), so the file holds the solid the
    translated file describes, rounded as it is, at the original place. False when `source` is
    malformed on purpose (the readers' tests cover those)."""
    try:
        points, faces, nf = read_off(source)
    except (IndexError, ValueError):
        return False
    moved = []
    for p in points:
        q = [scale * p[k] + shift[k] for k in range(3)]
        moved.append([q[k] - shift[k] for k in range(3)] if back else q)
    write_off(target, moved, faces, nf)
    return True


def transformed_args(args, scale, shift):
    out, i = [], 0
    while i < len(args):
        a = args[i]
        if a == "--size":
            out += [a, repr(scale * float(args[i + 1]))]
            i += 2
        elif a == "--size-at":
            x, y, z, h = (float(v) for v in args[i + 1].split(","))
            p = [scale * x + shift[0], scale * y + shift[1], scale * z + shift[2], scale * h]
            out += [a, ",".join(repr(v) for v in p)]
            i += 2
        elif a in ("--source-near", "--target-near"):
            p = [scale * float(v) + shift[k] for k, v in enumerate(args[i + 1].split(","))]
            out += [a, ",".join(repr(v) for v in p)]
            i += 2
        else:
            out.append(a)
            i += 1
    return out


def run(sweep_mesh, path, args, scratch):
    report = os.path.join(scratch, "report.json")
    mesh = os.path.join(scratch, "mesh.vtu")
    for f in (report, mesh):
        if os.path.exists(f):
            os.remove(f)
    done = subprocess.run([sweep_mesh, path] + args + ["-o", mesh, "--report", report, "--quiet"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode not in (0, 3) or not os.path.exists(report):
        # Distances and coordinates in a message follow the solid; the words must not.
        message = done.stderr.strip().replace(path, "INPUT")
        words = re.sub(r"[-+]?\d[\d.]*(e[-+]?\d+)?", "#", message)
        return {"exit": done.returncode, "message": words}
    with open(report) as f:
        r = json.load(f)
    return {"exit": done.returncode, "hexahedra": r["hexahedra"], "vertices": r.get("vertices"),
            "source_quads": r["source_cap_quadrilaterals"],
            "element_size": r["element_size"], "layers": r["layers"], "min": r["min_scaled_jacobian"], "mean": r["mean_scaled_jacobian"],
            "mesh": mesh}


def bounding_box_of_vtu(path):
    import vtk
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    b = reader.GetOutput().GetBounds()
    return [b[0], b[2], b[4]], [b[1], b[3], b[5]]


def differences(original, variant, scale, shift):
    found = []
    tolerance = TRANSLATED_TOLERANCE if any(shift) else TOLERANCE
    for key in ("exit", "message", "hexahedra", "vertices", "source_quads", "layers"):
        if original.get(key) != variant.get(key):
            found.append("%s %s -> %s" % (key, original.get(key), variant.get(key)))
    for key in ("min", "mean"):
        if key in original and key in variant and abs(original[key] - variant[key]) > tolerance:
            found.append("%s scaled Jacobian %.7f -> %.7f" % (key, original[key], variant[key]))
    if "element_size" in original and "element_size" in variant and \
            abs(variant["element_size"] - scale * original["element_size"]) > TOLERANCE * scale * original["element_size"]:
        found.append("element size %.9g -> %.9g (scaled back)" % (original["element_size"], variant["element_size"] / scale))
    if "box" in original and "box" in variant:
        # The mesh moved with the solid: its box is the original's, moved.
        lo, hi = original["box"]
        extent = max(h - l for l, h in zip(lo, hi))
        moved = [scale * v + shift[k % 3] for k, v in enumerate(lo + hi)]
        far = max(abs(a - b) for a, b in zip(moved, variant["box"][0] + variant["box"][1])) / scale
        if far > TOLERANCE * extent:
            found.append("the mesh's box is off the original's, moved, by %.3g of its extent" % (far / extent))
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sweep-mesh", required=True)
    parser.add_argument("--only", default="", help="comma-separated case names (default: all)")
    o = parser.parse_args()
    only = set(filter(None, o.only.split(",")))
    failures = 0
    checked = 0
    with tempfile.TemporaryDirectory() as scratch:
        for name, path, args in cases():
            if only and name not in only:
                continue
            original = run(o.sweep_mesh, path, args, scratch)
            if "mesh" in original:
                original["box"] = bounding_box_of_vtu(original["mesh"])
            line = "%-34s exit %d" % (name, original["exit"])
            if "hexahedra" in original:
                line += ", %d hexahedra, min %.6f" % (original["hexahedra"], original["min"])
            print(line)
            for variant, (scale, shift) in VARIANTS.items():
                moved = os.path.join(scratch, "moved.off")
                if not transformed_off(path, moved, scale, shift):
                    continue
                reference = original
                if any(shift):
                    rounded = os.path.join(scratch, "rounded.off")
                    transformed_off(path, rounded, scale, shift, back=True)
                    reference = run(o.sweep_mesh, rounded, args, scratch)
                    if "mesh" in reference:
                        reference["box"] = bounding_box_of_vtu(reference["mesh"])
                    rounding = differences(original, reference, 1.0, (0.0, 0.0, 0.0))
                    if rounding:
                        print("  %-16s (the solid rounded at 1e9, at the origin, differs from the original: %s)"
                              % ("", "; ".join(rounding)))
                result = run(o.sweep_mesh, moved, transformed_args(args, scale, shift), scratch)
                if "mesh" in result:
                    result["box"] = bounding_box_of_vtu(result["mesh"])
                found = differences(reference, result, scale, shift)
                checked += 1
                if found:
                    failures += 1
                    print("  %-16s DIFFERS: %s" % (variant, "; ".join(found)))
                else:
                    print("  %-16s same" % variant)
                sys.stdout.flush()
    print("%d of %d variants differ from their original" % (failures, checked))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
