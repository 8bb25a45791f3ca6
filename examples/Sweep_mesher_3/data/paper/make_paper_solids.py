#!/usr/bin/python3
"""Regenerate the solids of the paper's examples (Roca, Sarrate, Huerta, IMR 2004, section 3).

    /usr/bin/python3 make_paper_solids.py

Writes, in this folder, the triangulated boundary (ASCII OFF) of each solid that
examples.json sweeps, and README.md with the properties the script checked.  Example 6 (curved
caps with non-planar loops) uses the test solid test/Sweep_mesher_3/data/solids/
curved_cap_cylinder.off, written by that folder's make_solids.py, whose checks and helpers
(OFF writer, node merging, orientation, closedness, patch counts) this script reuses.

Solids built by rotation + translation (the spring, the bore bit) use Gmsh's built-in kernel,
which has the screw extrusion ("twist"); their reference volume is exact: Pappus for the spring
(the section lies in a plane through the axis, so the translation sweeps no volume), Cavalieri
for the bore bit (section area times height).  The others are OpenCASCADE models checked
against OCC's volume.  Deterministic: single-threaded Gmsh, fixed options.
"""

import math
import os
import sys

import numpy as np
import gmsh

HERE = os.path.dirname(os.path.abspath(__file__))
SOLIDS = os.path.normpath(os.path.join(HERE, "..", "..", "..", "..", "test", "Sweep_mesher_3", "data", "solids"))
sys.path.insert(0, SOLIDS)
import make_solids as ms  # noqa: E402

MAX_BYTES = 1200 * 1024


def mesh_geo_boundary(h, reference_volume):
    """Meshes the built-in kernel's volumes in 2D; returns (V, F, reference volume) of their outer
    boundary: sections shared by two chained extrusions are inside and dropped."""
    geo = gmsh.model.geo
    geo.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMax", h)
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.0)
    gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    gmsh.model.mesh.generate(2)
    tags, coords, _ = gmsh.model.mesh.getNodes()
    coords = np.asarray(coords, float).reshape(-1, 3)
    index_of_tag = {int(t): i for i, t in enumerate(tags)}
    tris = []
    for _, surface in gmsh.model.getEntities(2):
        if len(gmsh.model.getAdjacencies(2, surface)[0]) != 1:
            continue
        for et, en in zip(*gmsh.model.mesh.getElements(2, surface)[::2]):
            assert et == 2, "unexpected element type %d" % et
            tris.extend(np.asarray(en, int).reshape(-1, 3).tolist())
    V, F = ms.merged_outward_surface(coords, [[index_of_tag[int(n)] for n in t] for t in tris])
    return V, F, reference_volume


# --------------------------------------------------------------------------
# the solids
# --------------------------------------------------------------------------

SPRING = dict(coil_radius=1.0, wire_radius=0.25, pitch=1.2, turns=2)


def build_spring():
    """Example 1: a disc of radius 0.25 in the xz plane at x = 1, screwed about z: 2 turns
    rising 1.2 per turn, as 8 chained quarter-turn twists."""
    geo = gmsh.model.geo
    s = SPRING
    h = 0.055
    centre = geo.addPoint(s["coil_radius"], 0, 0, h)
    pts = [geo.addPoint(s["coil_radius"] + s["wire_radius"] * math.cos(k * math.pi / 2), 0,
                        s["wire_radius"] * math.sin(k * math.pi / 2), h) for k in range(4)]
    arcs = [geo.addCircleArc(pts[k], centre, pts[(k + 1) % 4]) for k in range(4)]
    current = [(2, geo.addPlaneSurface([geo.addCurveLoop(arcs)]))]
    for _ in range(4 * s["turns"]):
        out = geo.twist(current, 0, 0, 0, 0, 0, s["pitch"] / 4, 0, 0, 1, math.pi / 2)
        current = [out[0]]
    area = math.pi * s["wire_radius"] ** 2
    volume = area * 2 * math.pi * s["coil_radius"] * s["turns"]  # Pappus
    return dict(h=h, volume=volume, volume_text="Pappus: pi*0.25^2 * 2*pi*1 * 2 turns",
                caps=[("disc at z=0 (plane y=0)", (1, 0, 0)), ("disc at z=2.4 after 2 turns", (1, 0, 2.4))],
                description="spring: disc r 0.25 centred at x=1 in the xz plane, screwed about the z axis, "
                            "2 turns, pitch 1.2 (Gmsh built-in twist, 8 quarter turns)")


BIT = dict(radius=1.0, flute_distance=1.05, flute_radius=0.55, flute_angle=math.radians(60), height=3.0,
           twist=math.pi)


def bore_bit_profile_area():
    """The unit disc minus the two lenses cut by the flute circles (exact)."""
    d, r, R = BIT["flute_distance"], BIT["flute_radius"], BIT["radius"]
    lens = (r * r * math.acos((d * d + r * r - R * R) / (2 * d * r)) + R * R * math.acos((d * d + R * R - r * r) / (2 * d * R))
            - 0.5 * math.sqrt((-d + r + R) * (d + r - R) * (d - r + R) * (d + r + R)))
    return math.pi * R * R - 2 * lens


def build_bore_bit():
    """Example 2: a two-flute bit profile (unit disc minus two circular flutes) screwed along z:
    height 3, half a turn, as two chained quarter-turn twists."""
    geo = gmsh.model.geo
    b = BIT
    h = 0.08
    d, r, R = b["flute_distance"], b["flute_radius"], b["radius"]
    beta = math.acos((R * R + d * d - r * r) / (2 * d * R))   # half-width of a flute on the rim
    gamma = math.acos((r * r + d * d - R * R) / (2 * r * d))  # half-width of the flute arc
    # The outline counterclockwise: each flute runs clockwise about its own centre, through the
    # side facing the axis, from the rim point at alpha - beta to the one at alpha + beta.
    pieces = []
    for k in range(2):
        alpha = b["flute_angle"] + k * math.pi
        c = (d * math.cos(alpha), d * math.sin(alpha))
        start = math.atan2(math.sin(alpha - beta) - c[1], math.cos(alpha - beta) - c[0])
        pieces.append((c, start, start - 2 * gamma, r))
        pieces.append(((0.0, 0.0), alpha + beta, alpha + math.pi - beta, R))
    points, curves = {}, []

    def point(x, y):
        key = (round(x, 12), round(y, 12))
        if key not in points:
            points[key] = geo.addPoint(x, y, 0, h)
        return points[key]

    for (cx, cy), a0, a1, rr in pieces:
        n = max(1, int(math.ceil(abs(a1 - a0) / math.radians(60))))  # Gmsh's arcs must stay below 180 deg
        centre = geo.addPoint(cx, cy, 0, h)
        for k in range(n):
            a, z = a0 + (a1 - a0) * k / n, a0 + (a1 - a0) * (k + 1) / n
            curves.append(geo.addCircleArc(point(cx + rr * math.cos(a), cy + rr * math.sin(a)), centre,
                                           point(cx + rr * math.cos(z), cy + rr * math.sin(z))))
    current = [(2, geo.addPlaneSurface([geo.addCurveLoop(curves)]))]
    for _ in range(2):
        out = geo.twist(current, 0, 0, 0, 0, 0, b["height"] / 2, 0, 0, 1, b["twist"] / 2)
        current = [out[0]]
    area = bore_bit_profile_area()
    return dict(h=h, volume=area * b["height"], volume_text="Cavalieri: profile area %.6f * height 3" % area,
                caps=[("z=0 bit profile", (0, 0, 0)), ("z=3 bit profile, turned 180 deg", (0, 0, 3))],
                description="bore bit: unit disc minus two flutes (circles r 0.55 at distance 1.05, at 60 and 240 deg) "
                            "screwed along z, height 3, half a turn (Gmsh built-in twist, 2 quarter turns)")


def build_caps_of_different_curvature():
    """Example 3: a cylinder of radius 1 cut by two spheres of different radius: the bottom cap
    bulges down on a sphere of radius 2.5, the top cap up on one of radius 1.5."""
    occ = gmsh.model.occ
    cyl = occ.addCylinder(0, 0, -1, 0, 0, 4, 1.0)
    low = occ.addSphere(0, 0, 2.4, 2.5)
    high = occ.addSphere(0, 0, 0.8, 1.5)
    out, _ = occ.intersect([(3, cyl)], [(3, low)], removeObject=True, removeTool=True)
    occ.intersect(out, [(3, high)], removeObject=True, removeTool=True)
    return dict(h=0.09, per_2pi=40, caps=[("bottom: sphere r 2.5 (convex, lowest z=-0.1)", (0, 0, -0.1)),
                                          ("top: sphere r 1.5 (convex, highest z=2.3)", (0, 0, 2.3))],
                description="cylinder r 1 between a bottom cap on a sphere r 2.5 centred (0,0,2.4) and a top cap "
                            "on a sphere r 1.5 centred (0,0,0.8)")


def build_rotating_ellipses():
    """Example 4: a smooth loft through ellipses that turn by 90 degrees and change size; the
    middle section is a circle."""
    occ = gmsh.model.occ
    sections = [(0.0, 1.5, 1.0, 0.0), (0.75, 1.3, 1.05, 22.5), (1.5, 1.15, 1.15, 45.0),
                (2.25, 1.2, 0.9, 67.5), (3.0, 1.35, 0.9, 90.0)]
    wires = []
    for z, a, b, turn in sections:
        c = occ.addCircle(0, 0, z, a) if a == b else occ.addEllipse(0, 0, z, a, b)
        if turn:
            occ.rotate([(1, c)], 0, 0, 0, 0, 0, 1, math.radians(turn))
        wires.append(occ.addWire([c]))
    occ.addThruSections(wires, makeSolid=True, makeRuled=False)
    return dict(h=0.12, per_2pi=40, caps=[("z=0 ellipse 1.5 x 1.0 along x", (0, 0, 0)),
                                          ("z=3 ellipse 1.35 x 0.9 along y", (0, 0, 3))],
                description="loft (OCC ThruSections) through ellipses (semi-axes, turn) z=0 (1.5,1.0,0), "
                            "z=0.75 (1.3,1.05,22.5), z=1.5 circle r 1.15, z=2.25 (1.2,0.9,67.5), z=3 (1.35,0.9,90 deg)")


def build_convex_to_concave():
    """Example 5: a loft from a circle (convex source) to a four-lobed curve with concavities."""
    occ = gmsh.model.occ
    source = occ.addWire([occ.addCircle(0, 0, 0, 1.0)])
    n = 64
    pts = []
    for k in range(n):
        t = 2 * math.pi * k / n
        r = 1.0 + 0.22 * math.cos(4 * t)
        pts.append(occ.addPoint(r * math.cos(t), r * math.sin(t), 3.0))
    pts.append(pts[0])
    target = occ.addWire([occ.addSpline(pts)])
    occ.addThruSections([source, target], makeSolid=True, makeRuled=False)
    # OCC's getMass gives 9.02 for this spline loft, below the triangulated 9.55: the reference is
    # the ruled surface joining equal angles, 3*pi*(1 + 0.22^2/6) (within 1% of the triangulation).
    return dict(h=0.1, per_2pi=40, volume=3 * math.pi * (1 + 0.22 ** 2 / 6), occ_volume_unreliable=True,
                volume_text="ruled by angle: 3*pi*(1 + 0.22^2/6)",
                caps=[("z=0 disc r 1 (convex)", (0, 0, 0)),
                                         ("z=3 four-lobed r = 1 + 0.22 cos 4t (concave between lobes)", (0, 0, 3))],
                description="loft (OCC ThruSections) from the circle r 1 at z=0 to the closed spline through "
                            "r = 1 + 0.22 cos(4t) at z=3")


def build_cube():
    """Example 7: the unit cube (the element concentration is a sweep_mesh option)."""
    gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
    return dict(h=0.1, per_2pi=32, volume=1.0, volume_text="1",
                caps=[("z=0 square", (0.5, 0.5, 0)), ("z=1 square", (0.5, 0.5, 1))],
                description="unit cube [0,1]^3")


SOLIDS_TO_BUILD = [
    ("spring", build_spring, "geo", 3),
    ("bore_bit", build_bore_bit, "geo", 6),
    ("caps_of_different_curvature", build_caps_of_different_curvature, "occ", 3),
    ("rotating_ellipses", build_rotating_ellipses, "occ", 3),
    ("convex_to_concave", build_convex_to_concave, "occ", 3),
    ("cube", build_cube, "occ", 6),
]


def describe(name, V, F, info, reference, expect_patches):
    assert ms.is_closed_oriented(F), name + ": not closed / not consistently oriented"
    assert ms.is_vertex_manifold(F, len(V)), name + ": not vertex manifold"
    assert ms.components(F, len(V)) == 1, name + ": not one connected component"
    vol = ms.signed_volume(V, F)
    assert vol > 0, name + ": not outward oriented"
    lo, hi = ms.bbox(V)
    assert ms.triangle_areas(V, F).min() > 1e-12 * float(np.sum((hi - lo) ** 2)), name + ": degenerate triangle"
    assert abs(vol - reference) <= 0.01 * reference, "%s: volume %g vs reference %g" % (name, vol, reference)
    counts = {th: ms.patches(V, F, th)[1] for th in ms.CHECK_THRESHOLDS}
    assert len(set(counts.values())) == 1, "%s: patch count depends on the threshold: %s" % (name, counts)
    label, npatch = ms.patches(V, F, ms.THRESHOLD)
    assert npatch == expect_patches, "%s: %d patches, expected %d" % (name, npatch, expect_patches)
    caps = [(text, ms.nearest_patch(V, F, label, p)) for text, p in info["caps"]]
    assert caps[0][1] != caps[1][1], name + ": both caps in one patch"
    cap_text = " and ".join("%s (%d triangles, %d loop%s)" % (t, int(np.sum(label == p)),
                                                             ms.patch_boundary_loops(F, label, p),
                                                             "" if ms.patch_boundary_loops(F, label, p) == 1 else "s")
                            for t, p in caps)
    return ("%s; %d triangles, %d vertices; closed, 1 component, genus %d; %d patches; caps: %s; volume: "
            "triangulated %.6f, reference %.6f (%s); bbox [%s]x[%s]x[%s]"
            % (info["description"], len(F), len(V), ms.euler_genus(F, len(V)), npatch, cap_text, vol, reference,
               info.get("volume_text", "OCC volume"),
               *("%s,%s" % (ms.g6(lo[i]), ms.g6(hi[i])) for i in range(3))))


def main():
    os.chdir(HERE)
    gmsh.initialize(["make_paper_solids"], readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    lines = []
    try:
        for name, build, kernel, expect_patches in SOLIDS_TO_BUILD:
            gmsh.clear()
            gmsh.model.add(name)
            info = build()
            if kernel == "geo":
                V, F, reference = mesh_geo_boundary(info["h"], info["volume"])
            else:
                V, F, occ_volume = ms.mesh_current_volume(info["h"], info["per_2pi"])
                reference = info.get("volume", occ_volume)
                if not info.get("occ_volume_unreliable"):
                    assert abs(occ_volume - reference) <= 1e-3 * reference, name + ": OCC volume vs exact"
            text = describe(name, V, F, info, reference, expect_patches)
            ms.write_off(name + ".off", V, F)
            size = os.path.getsize(name + ".off")
            assert size < MAX_BYTES, "%s.off is %d bytes" % (name, size)
            lines.append("- `%s.off`: %s; %d bytes." % (name, text, size))
            print(lines[-1])
    finally:
        gmsh.finalize()
    with open("README.md", "w", newline="\n") as f:
        f.write("# Solids of the paper's examples\n\n"
                "Generated by `make_paper_solids.py` (`/usr/bin/python3 make_paper_solids.py` in this folder; "
                "needs python3-gmsh and numpy; deterministic; rewrites the OFF files and this README). "
                "`examples.json` lists the `sweep_mesh` call of each example 1-7 of Roca, Sarrate and Huerta "
                "(IMR 2004); `examples/Sweep_mesher_3/run_paper_examples.py` runs them and writes the table of "
                "the manual. Example 6 uses `test/Sweep_mesher_3/data/solids/curved_cap_cylinder.off`.\n\n"
                "Checked for each solid: closed and consistently oriented, vertex manifold, one component, "
                "outward, no degenerate triangle, triangulated volume within 1% of the reference, the same "
                "patch count (split at dihedral angles above 30, 35 and 40 deg).\n\n")
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
