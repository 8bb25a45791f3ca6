#!/usr/bin/python3
"""Real-looking CAD parts for the segmentation and recognition tests of Sweep_mesher_3.

    /usr/bin/python3 make_cad_parts.py [--out DIR]

writes DIR/<name>.off (default: this folder) and DIR/parts.json. Each part is built with Gmsh's
OpenCASCADE kernel the way a designer draws it (boxes, cylinders, extruded profiles, booleans,
then fillets and chamfers on chosen edges), triangulated by Gmsh (Frontal-Delaunay, curvature
sizing: 24 elements per 2 pi, 10 or 16 on the parts with many small fillets, so that fillets are
resolved), merged into one closed outward
surface and checked (closed, oriented, vertex manifold, one component, triangulated volume
within 1 % of OCC's; OCC's volume is exact on these analytic faces) by the helpers of
../solids/make_solids.py. The output is deterministic (one thread, fixed options).

Sweepable parts (`sweepable: true`): each hides its sweep from a sharp-edge segmentation in
one of the ways issue 10 lists: tangent fillets that merge a cap with its side, side faces
stacked along the sweep (composite linking sides), shallow grooves and chamfers.
Refused parts (`sweepable: false`): not one-to-one sweepable (a step, a head, a filleted
step), with the reason the mesher must give (`reason_words`).
"""

import argparse
import json
import math
import os
import sys

import random

import numpy as np
import gmsh

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.normpath(os.path.join(HERE, "..", "solids")))
sys.path.insert(0, os.path.normpath(os.path.join(HERE, "..", "..", "checks")))
import make_solids as ms  # noqa: E402
import cad_family  # noqa: E402

PER_2PI = 24


def edges_of(volume, predicate):
    """The curves of the volume whose bounding box satisfies predicate(xmin, ymin, zmin, xmax, ymax, zmax)."""
    surfaces = gmsh.model.getBoundary([(3, volume)], oriented=False)
    curves = gmsh.model.getBoundary(surfaces, combined=False, oriented=False)
    out = []
    for dim, tag in curves:
        if dim != 1:
            continue
        if predicate(*gmsh.model.occ.getBoundingBox(1, tag)):
            out.append(tag)
    return sorted(set(out))


def circle_edges_at(volume, z, radius, tol=1e-6):
    def ok(x0, y0, z0, x1, y1, z1):
        return abs(z0 - z) < tol and abs(z1 - z) < tol and abs((x1 - x0) / 2 - radius) < 1e-3
    return edges_of(volume, ok)


def single_volume():
    gmsh.model.occ.synchronize()
    vols = gmsh.model.getEntities(3)
    assert len(vols) == 1, vols
    return vols[0][1]


def slab_filleted_top():
    occ = gmsh.model.occ
    v = occ.addBox(0, 0, 0, 4, 3, 1)
    occ.synchronize()
    top = edges_of(v, lambda x0, y0, z0, x1, y1, z1: abs(z0 - 1) < 1e-6 and abs(z1 - 1) < 1e-6)
    occ.fillet([v], top, [0.3])
    return dict(description="4 x 3 x 1 slab, the four edges of its top filleted (r 0.3)",
                sweepable=True, hides="tangent fillets merge the top cap with the sides; sides are walls and fillets stacked")


def slab_rounded():
    occ = gmsh.model.occ
    v = occ.addBox(0, 0, 0, 4, 3, 1)
    occ.synchronize()
    occ.fillet([v], edges_of(v, lambda *b: True), [0.2])
    return dict(description="4 x 3 x 1 slab, all twelve edges filleted (r 0.2)",
                sweepable=True, hides="every edge is tangent: one face at sharp edges", per_2pi=16)


def hex_nut(bore_edge="fillet"):
    occ = gmsh.model.occ
    R = 2 / math.sqrt(3)
    pts = [occ.addPoint(R * math.cos(math.pi / 3 * k), R * math.sin(math.pi / 3 * k), 0) for k in range(6)]
    lines = [occ.addLine(pts[k], pts[(k + 1) % 6]) for k in range(6)]
    face = occ.addPlaneSurface([occ.addCurveLoop(lines)])
    prism = occ.extrude([(2, face)], 0, 0, 0.8)
    hexv = [t for d, t in prism if d == 3][0]
    bore = occ.addCylinder(0, 0, -0.1, 0, 0, 1.0, 0.5)
    out, _ = occ.cut([(3, hexv)], [(3, bore)])
    v = out[0][1]
    occ.synchronize()
    edges = circle_edges_at(v, 0, 0.5) + circle_edges_at(v, 0.8, 0.5)
    if bore_edge == "fillet":
        occ.fillet([v], edges, [0.1])
    else:
        occ.synchronize()
        faces = [t for d, t in gmsh.model.getBoundary([(3, v)], oriented=False)
                 if gmsh.model.getType(2, t) == "Cylinder"]
        occ.chamfer([v], edges, faces * len(edges), [0.08] * len(edges))
    return dict(description="hexagonal nut, 2 across flats, 0.8 high, bore radius 0.5, both bore edges %s" %
                ("filleted (r 0.1)" if bore_edge == "fillet" else "chamfered (0.08)"),
                sweepable=True, hides="top, bore and bottom one face through the bore's %ss" % bore_edge)


def bearing_ring():
    occ = gmsh.model.occ
    outer = occ.addCylinder(0, 0, 0, 0, 0, 0.8, 2.0)
    inner = occ.addCylinder(0, 0, -0.1, 0, 0, 1.0, 1.6)
    out, _ = occ.cut([(3, outer)], [(3, inner)])
    v = out[0][1]
    occ.synchronize()
    edges = sum((circle_edges_at(v, z, r) for z in (0, 0.8) for r in (2.0, 1.6)), [])
    occ.fillet([v], edges, [0.1])
    return dict(description="bearing ring, radii 1.6 and 2, 0.8 high, its four circular edges filleted (r 0.1)",
                sweepable=True, hides="the end fillets merge the caps with both sides",
                per_2pi=10)  # its small fillets on long circles: 24 per 2 pi gives 85,000 triangles


def grooved_shaft():
    occ = gmsh.model.occ
    shaft = occ.addCylinder(0, 0, 0, 0, 0, 4, 1)
    groove = occ.addTorus(0, 0, 2, 1.0, 0.25)
    out, _ = occ.cut([(3, shaft)], [(3, groove)])
    return dict(description="shaft, radius 1, length 4, a round groove (r 0.25) at mid-length",
                sweepable=True, hides="its side is three faces stacked along the sweep")


def bent_sheet_clamp():
    occ = gmsh.model.occ
    t, ri, L1, L2 = 0.2, 0.3, 2.5, 2.0
    ro = ri + t
    # L-shaped bent sheet in the xy plane: the horizontal tab along +x from the bend, the
    # vertical tab along +y; the bend's centre at (0, 0); a shallow V groove across the
    # outside of the horizontal tab (along the extrusion), 0.05 deep and 0.2 wide.
    P = occ.addPoint
    c = P(0, 0, 0)
    a0, a1 = P(0, -ro, 0), P(L1, -ro, 0)
    g0, g1, g2 = P(1.4, -ro, 0), P(1.5, -ro + 0.05, 0), P(1.6, -ro, 0)
    b1, b0 = P(L1, -ri, 0), P(0, -ri, 0)
    d0, d1 = P(-ri, 0, 0), P(-ri, L2, 0)
    e1, e0 = P(-ro, L2, 0), P(-ro, 0, 0)
    curves = [occ.addLine(a0, g0), occ.addLine(g0, g1), occ.addLine(g1, g2), occ.addLine(g2, a1),
              occ.addLine(a1, b1), occ.addLine(b1, b0), occ.addCircleArc(b0, c, d0),
              occ.addLine(d0, d1), occ.addLine(d1, e1), occ.addLine(e1, e0), occ.addCircleArc(e0, c, a0)]
    face = occ.addPlaneSurface([occ.addCurveLoop(curves)])
    occ.extrude([(2, face)], 0, 0, 1.5)
    return dict(description="bent sheet clamp: an L of 0.2 sheet bent at radius 0.3, a shallow V groove on one tab, 1.5 wide",
                sweepable=True, hides="the groove's vertices along the cap edges look like corners")


def chamfered_ring():
    occ = gmsh.model.occ
    outer = occ.addCylinder(0, 0, 0, 0, 0, 1, 2.0)
    inner = occ.addCylinder(0, 0, -0.1, 0, 0, 1.2, 1.0)
    out, _ = occ.cut([(3, outer)], [(3, inner)])
    v = out[0][1]
    occ.synchronize()
    edges = circle_edges_at(v, 1, 1.0)
    faces = [t for d, t in gmsh.model.getBoundary([(3, v)], oriented=False)
             if gmsh.model.getType(2, t) == "Plane" and abs(gmsh.model.occ.getBoundingBox(2, t)[2] - 1) < 1e-6]
    # a shallow recess: 0.45 across the top, 0.2 down the bore (24 degrees from the top plane)
    occ.chamfer([v], edges, faces, [0.45, 0.2])
    return dict(description="ring, radii 1 and 2, 1 high, its bore recessed at the top by a shallow chamfer (0.45 x 0.2)",
                sweepable=True, hides="the chamfer meets the top at 24 degrees: the top cap is a plane and a cone")


def stepped_pin():
    occ = gmsh.model.occ
    a = occ.addCylinder(0, 0, 0, 0, 0, 2, 1.0)
    b = occ.addCylinder(0, 0, 2, 0, 0, 1.5, 0.6)
    occ.fuse([(3, a)], [(3, b)])
    return dict(description="stepped pin: radius 1 for 2, then radius 0.6 for 1.5",
                sweepable=False, reason_words=["three heights", "many-to-one"])


def headed_bolt():
    occ = gmsh.model.occ
    R = 1.0 / math.cos(math.pi / 6)
    pts = [occ.addPoint(R * math.cos(math.pi / 3 * k), R * math.sin(math.pi / 3 * k), 0) for k in range(6)]
    lines = [occ.addLine(pts[k], pts[(k + 1) % 6]) for k in range(6)]
    face = occ.addPlaneSurface([occ.addCurveLoop(lines)])
    head = [t for d, t in occ.extrude([(2, face)], 0, 0, 0.6) if d == 3][0]
    shaft = occ.addCylinder(0, 0, 0.6, 0, 0, 3, 0.5)
    occ.fuse([(3, head)], [(3, shaft)])
    return dict(description="headed bolt: hexagonal head (2 across flats, 0.6 high), shaft radius 0.5, length 3",
                sweepable=False, reason_words=["three heights", "many-to-one"])


def filleted_knob():
    occ = gmsh.model.occ
    a = occ.addCylinder(0, 0, 0, 0, 0, 0.5, 1.5)
    b = occ.addCylinder(0, 0, 0.5, 0, 0, 1.0, 0.8)
    out, _ = occ.fuse([(3, a)], [(3, b)])
    v = out[0][1]
    occ.synchronize()
    occ.fillet([v], circle_edges_at(v, 0.5, 0.8), [0.15])
    return dict(description="knob: a disc (radius 1.5, 0.5 high) under a stem (radius 0.8, 1 high), filleted where they meet (r 0.15)",
                sweepable=False, reason_words=["three heights", "many-to-one"])


def bent_handle():
    occ = gmsh.model.occ
    # A U-shaped handle: a disc of radius 0.12 swept along two legs of 1.2 joined by a half
    # turn of radius 0.6 (OCC pipe along a wire of lines and an arc).
    P = occ.addPoint
    a, b = P(-0.6, 0, 0), P(-0.6, 0, 1.2)
    c, d = P(0.6, 0, 1.2), P(0.6, 0, 0)
    centre, top = P(0, 0, 1.2), P(0, 0, 1.8)
    wire = occ.addWire([occ.addLine(a, b), occ.addCircleArc(b, centre, top), occ.addCircleArc(top, centre, c),
                        occ.addLine(c, d)])
    disc = occ.addDisk(-0.6, 0, 0, 0.12, 0.12)
    occ.addPipe([(2, disc)], wire)
    return dict(description="U-shaped handle: a disc of radius 0.12 swept along two legs of 1.2 and a half turn of radius 0.6",
                sweepable=True, hides="a thin sweep: the default size must resolve its section")


def chamfered_profile():
    # The CAD family's case 120 in its CAD frame (its parameters drawn by cad_family.py from
    # random.Random(120), triangulated as the family is): an 8-sided star-shaped profile extruded
    # 0.80, four of its vertical edges filleted (r 0.049), the edges of both ends chamfered (0.0084).
    params, _ = cad_family.rounded_profile(random.Random(120))
    return dict(description="8-sided star-shaped profile extruded %.2f, four vertical edges filleted (r %.3f), "
                            "the edges of both ends chamfered (%.4f); the CAD family's case 120 unplaced" %
                            (params["height"], params["vertical_radius"], params["end_size"]),
                sweepable=True, hides="its ends' chamfers and fillets are side faces stacked along the sweep; merged, "
                                      "a pair of walls is the first pair of caps (6 % of the volume), its ends an alternative",
                per_2pi=cad_family.PER_2PI, min_size_over_diagonal=cad_family.MIN_SIZE_OVER_DIAGONAL)


def nut_filleted_top():
    # The CAD family's case 201 in its CAD frame (drawn by cad_family.py from random.Random(201)):
    # a hexagonal nut whose bore edges and outer top edges are rounded.
    params, _ = cad_family.nut(random.Random(201))
    return dict(description="%d-sided nut %.2f high, bore radius %.2f, bore ends %s and %s (%.3f), "
                            "outer top edges %s (%.3f); the CAD family's case 201 unplaced" %
                            (params["sides"], params["height"], params["bore_radius"], params["bore_ends"][0],
                             params["bore_ends"][1], params["edge_size"], params["top"], 0.7 * params["edge_size"]),
                sweepable=True, hides="the top's fillet band is a side face stacked along the sweep; merged, the "
                                      "band is a target cap with the top a linking face (the top's layers thin)",
                per_2pi=cad_family.PER_2PI, min_size_over_diagonal=cad_family.MIN_SIZE_OVER_DIAGONAL)


def curved_cover():
    # A curved cover: a quarter of a thick cylindrical shell (radii 1.5 and 2, 3 long) with a
    # radial bolt hole, the four edges of its outer face filleted. Swept through its thickness
    # (the hole allows no other sweep); its outer cap meets the sides through tangent fillets
    # and is no plane: only cylinder fitting separates it.
    occ = gmsh.model.occ
    shell, _ = occ.cut([(3, occ.addCylinder(0, 0, 0, 0, 0, 3, 2.0, angle=math.pi / 2))],
                       [(3, occ.addCylinder(0, 0, -0.1, 0, 0, 3.2, 1.5))])
    v = shell[0][1]
    occ.synchronize()
    outer = [t for d, t in gmsh.model.getBoundary([(3, v)], oriented=False)
             if gmsh.model.getType(2, t) == "Cylinder" and occ.getBoundingBox(2, t)[3] > 2.0 - 1e-6]
    assert len(outer) == 1, outer
    curves = sorted({abs(t) for d, t in gmsh.model.getBoundary([(2, outer[0])], combined=False, oriented=False)})
    out = occ.fillet([v], curves, [0.15])
    v = [t for d, t in out if d == 3][0]
    c = math.cos(math.pi / 4)
    occ.cut([(3, v)], [(3, occ.addCylinder(0.5 * c, 0.5 * c, 1.5, 2.5 * c, 2.5 * c, 0, 0.3))])
    return dict(description="quarter of a cylindrical shell (radii 1.5 and 2, 3 long) with a radial hole (r 0.3), "
                            "the edges of its outer face filleted (r 0.15)",
                sweepable=True, hides="tangent fillets merge the outer cylindrical cap with the sides, and no plane bounds it")


PARTS = [("slab_filleted_top", slab_filleted_top), ("slab_rounded", slab_rounded),
         ("hex_nut_filleted", lambda: hex_nut("fillet")), ("hex_nut_chamfered", lambda: hex_nut("chamfer")),
         ("bearing_ring", bearing_ring), ("grooved_shaft", grooved_shaft),
         ("bent_sheet_clamp", bent_sheet_clamp), ("chamfered_ring", chamfered_ring), ("bent_handle", bent_handle),
         ("chamfered_profile", chamfered_profile), ("nut_filleted_top", nut_filleted_top), ("curved_cover", curved_cover),
         ("stepped_pin", stepped_pin), ("headed_bolt", headed_bolt), ("filleted_knob", filleted_knob)]


def build(name, builder):
    gmsh.clear()
    gmsh.model.add(name)
    info = builder()

    gmsh.model.occ.synchronize()
    v = single_volume()
    box = gmsh.model.getBoundingBox(3, v)
    diag = math.dist(box[:3], box[3:])
    min_size_over_diagonal = info.pop("min_size_over_diagonal", None)
    V, F, occ_volume = ms.mesh_current_volume(diag / 40, info.pop("per_2pi", PER_2PI),
                                              diag / min_size_over_diagonal if min_size_over_diagonal else 0.0)
    assert ms.is_closed_oriented(F), name
    assert ms.is_vertex_manifold(F, len(V)), name
    assert ms.components(F, len(V)) == 1, name
    vol = ms.signed_volume(V, F)
    assert abs(vol / occ_volume - 1) < 0.01, (name, vol, occ_volume)
    faces = len(gmsh.model.getBoundary([(3, v)], oriented=False))
    info.update(name=name, file=name + ".off", vertices=len(V), triangles=len(F), cad_faces=faces,
                volume=occ_volume, triangulated_volume=vol, diagonal=diag)
    return V, F, info


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=HERE)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    gmsh.initialize(["-noenv"], readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    gmsh.option.setNumber("Mesh.MaxRetries", 1)
    catalogue = []
    for name, builder in PARTS:
        V, F, info = build(name, builder)
        ms.write_off(os.path.join(args.out, name + ".off"), V, F, comment=info["description"])
        catalogue.append(info)
        print("%-18s %6d triangles, %2d CAD faces, volume %.6g (%s)" %
              (name, len(F), info["cad_faces"], info["volume"], "sweepable" if info["sweepable"] else "refused"))
    gmsh.finalize()
    with open(os.path.join(args.out, "parts.json"), "w") as f:
        json.dump(catalogue, f, indent=1)


if __name__ == "__main__":
    main()
