#!/usr/bin/python3
"""Assemblies for sweep_mesh's assembly mode (issue 13): several solids that touch.

    /usr/bin/python3 make_assemblies.py [--out DIR] [--family N [--not-imprinted]]

writes DIR/<assembly>/part<k>.off (k = 1, 2, ...) and DIR/assemblies.json. Each assembly is
drawn with Gmsh's OpenCASCADE kernel as a designer would (cylinders and boxes placed to touch),
imprinted with OCC's boolean fragment, and triangulated once by Gmsh (Frontal-Delaunay,
curvature sizing 24 elements per 2 pi): a surface that two parts share is meshed once, so both
parts' files have the same triangles there, as a CAD export of an imprinted and merged assembly
has. Each part is checked (closed, oriented outward, vertex manifold, one component, volume
within 1 % of OCC's) by the helpers of test/Sweep_mesher_3/data/solids/make_solids.py.

`"imprinted": false` assemblies are the same parts triangulated one by one (no fragment): the
touching faces then have different triangles and the larger face is not split where the smaller
one sits; sweep_mesh imprints them where they touch over planes (`"tilt"`: the whole assembly
turned first, so that the planes are not axis-aligned) and refuses curved contacts.
`"supported": false` ones need what sweep_mesh does not do yet (a part that meets meshed
neighbours on a cap and a linking side; a curved contact not imprinted);
`reason_words` are words the refusal must contain.
"""

import argparse
import json
import math
import os
import sys

import numpy as np
import gmsh

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "test", "Sweep_mesher_3", "data", "solids"))
import make_solids as ms  # noqa: E402

PER_2PI = 24


def add_coaxial_cylinders(sections):
    """Cylinders on the z axis, one on top of the other: (height, radius) from z = 0 up."""
    z = 0.0
    for height, radius in sections:
        gmsh.model.occ.addCylinder(0, 0, z, 0, 0, height, radius)
        z += height


def stacked_cylinders():
    add_coaxial_cylinders([(0.6, 1.0), (0.5, 0.7), (0.8, 0.4)])
    return dict(description="three coaxial cylinders stacked along z, radii 1, 0.7 and 0.4: "
                            "each end disc imprinted on the larger cylinder's top")


def segmented_tube():
    occ = gmsh.model.occ
    z = 0.0
    for length in (1.0, 0.5, 1.5):
        outer = occ.addCylinder(0, 0, z, 0, 0, length, 1.0)
        inner = occ.addCylinder(0, 0, z, 0, 0, length, 0.45)
        occ.cut([(3, outer)], [(3, inner)])
        z += length
    return dict(description="a tube (radii 1 and 0.45) cut across into three segments of lengths 1, 0.5 "
                            "and 1.5: annular caps shared whole")


def pins_on_plate():
    occ = gmsh.model.occ
    occ.addBox(0, 0, 0, 4, 2.5, 0.5)
    occ.addCylinder(1, 1.25, 0.5, 0, 0, 1.2, 0.45)
    occ.addCylinder(3, 1.25, 0.5, 0, 0, 0.8, 0.3)
    return dict(description="a 4 x 2.5 x 0.5 plate with two pins standing on it (radii 0.45 and 0.3): "
                            "two discs imprinted on the plate's top")


def box_tower():
    occ = gmsh.model.occ
    z = 0.0
    for height in (0.8, 0.4, 1.2):
        occ.addBox(0, 0, z, 2, 1, height)
        z += height
    return dict(description="three 2 x 1 boxes stacked (heights 0.8, 0.4, 1.2): rectangular caps shared whole")


def boxes_in_a_row():
    occ = gmsh.model.occ
    for x, width in ((0, 1.0), (1.0, 0.6), (1.6, 1.4)):
        occ.addBox(x, 0, 0, width, 1.2, 0.7)
    return dict(description="three boxes side by side along x (widths 1, 0.6, 1.4): each shared face "
                            "is a cap of both, swept across the row")


def boxes_around_a_corner():
    occ = gmsh.model.occ
    occ.addBox(0, 0, 0, 1, 1, 1)
    occ.addBox(1, 0, 0, 1, 1, 1)
    occ.addBox(0, 1, 0, 1, 1, 1)
    return dict(description="a box with neighbours on two adjacent faces (an L): the corner box goes first, "
                            "each neighbour starts from the face it shares with it")


def bridged_boxes():
    occ = gmsh.model.occ
    occ.addBox(0, 0, 0, 1, 1, 1)
    occ.addBox(1, 0, 0, 1, 1, 1)
    occ.addBox(0, 0, 1, 2, 1, 0.5)
    return dict(description="two boxes side by side bridged by a third across both tops: the bridge's source cap "
                            "is the two tops' quadrilaterals, one given mesh")


def pillars_and_beam():
    occ = gmsh.model.occ
    occ.addBox(0, 0, 0, 1, 1, 1)
    occ.addBox(2, 0, 0, 1, 1, 1)
    occ.addBox(0, 0, 1, 3, 1, 0.5)
    return dict(description="two pillars apart under a beam: each pillar's top reaches part of the beam's border, "
                            "the rest of the beam's source cap is meshed between them")


def pillar_under_the_middle():
    occ = gmsh.model.occ
    occ.addBox(1, 0, 0, 1, 1, 1)
    occ.addBox(0, 0, 1, 3, 1, 0.5)
    return dict(description="a pillar under the middle of a beam, as deep as the beam: the rest of the beam's cap is "
                            "two pieces, each meshed on its own")


def rib_on_plate_edge():
    occ = gmsh.model.occ
    occ.addBox(0, 0, 0, 3, 2, 0.4)
    occ.addBox(0, 0, 0.4, 3, 0.3, 0.8)
    occ.addCylinder(2.0, 1.2, 0.4, 0, 0, 0.6, 0.35)
    return dict(description="a plate with a rib along one edge (flush with it) and a pin: the rib's foot reaches the "
                            "plate's border along three sides, the pin's disc lies inside")


def boxes_2x2():
    occ = gmsh.model.occ
    for x in (0, 1):
        for y in (0, 1):
            occ.addBox(x, y, 0, 1, 1, 1)
    return dict(description="four boxes in a square: the last one meets two meshed neighbours on adjacent faces, "
                            "one its source cap, the other a linking side given")


def add_block_array(xs, ys, zs):
    """Boxes between consecutive grid lines xs, ys, zs, all touching their neighbours."""
    occ = gmsh.model.occ
    for z0, z1 in zip(zs, zs[1:]):
        for y0, y1 in zip(ys, ys[1:]):
            for x0, x1 in zip(xs, xs[1:]):
                occ.addBox(x0, y0, z0, x1 - x0, y1 - y0, z1 - z0)


def block_array():
    add_block_array([0, 0.6, 1.0, 1.8], [0, 0.5, 1.3], [0, 0.7, 1.2])
    return dict(description="an array of 3 x 2 x 2 boxes of unequal widths: a box meets meshed boxes on up to three "
                            "faces round a corner, one its source cap and the others linking sides given")


def mitred_frame():
    occ = gmsh.model.occ
    # The bar along y = 0, a trapezoid with 45-degree ends, turned about the frame's centre.
    outer, width, height = 3.0, 0.5, 0.4
    corners = [(0, 0), (outer, 0), (outer - width, width), (width, width)]
    points = [occ.addPoint(x, y, 0) for x, y in corners]
    lines = [occ.addLine(points[i], points[(i + 1) % 4]) for i in range(4)]
    face = occ.addPlaneSurface([occ.addCurveLoop(lines)])
    bar = [e for e in occ.extrude([(2, face)], 0, 0, height) if e[0] == 3]
    for k in range(1, 4):
        occ.rotate(occ.copy(bar), outer / 2, outer / 2, 0, 0, 0, 1, k * math.pi / 2)
    return dict(description="a picture frame (3 x 3, bars 0.5 wide and 0.4 high) of four bars mitred at 45 degrees: "
                            "each mitre is a cap of both bars, and the last bar meets meshed bars on both caps")


def sectored_ring():
    occ = gmsh.model.occ
    for k in range(6):
        outer = occ.addCylinder(0, 0, 0, 0, 0, 0.5, 1.5, angle=math.pi / 3)
        inner = occ.addCylinder(0, 0, 0, 0, 0, 0.5, 1.0, angle=math.pi / 3)
        sector, _ = occ.cut([(3, outer)], [(3, inner)])
        occ.rotate(sector, 0, 0, 0, 0, 0, 1, k * math.pi / 3)
    return dict(description="a ring (radii 1 and 1.5, height 0.5) cut into six 60-degree sectors: the radial faces are "
                            "shared whole, and the last sector meets meshed sectors on both of them")


def torus_in_sectors():
    occ = gmsh.model.occ
    angles = (100, 80, 110, 70)
    for k, angle in enumerate(angles):
        sector = occ.addTorus(0, 0, 0, 1.5, 0.4, angle=math.radians(angle))
        occ.rotate([(3, sector)], 0, 0, 0, 0, 0, 1, math.radians(sum(angles[:k])))
    # Finer than the others' 24 elements per 2 pi: a torus' chords alone lose 0.8 % of its volume there.
    return dict(description="a torus (radii 1.5 and 0.4) cut into four sectors of 100, 80, 110 and 70 degrees: round "
                            "caps shared whole, and the last sector meets meshed sectors on both", per_2pi=48)


def overlapping_boxes():
    occ = gmsh.model.occ
    occ.addBox(0, 0, 0, 1, 1, 1)
    occ.addBox(0.5, 0.3, 0.2, 1, 1, 1)
    return dict(description="two boxes that overlap (no face in common), each triangulated on its own",
                supported=False, reason_words=["overlap", "are inside"])


def gear():
    occ = gmsh.model.occ
    hub = occ.addCylinder(0, 0, 0, 0, 0, 0.6, 1.5)
    bore = occ.addCylinder(0, 0, 0, 0, 0, 0.6, 0.5)
    occ.cut([(3, hub)], [(3, bore)])
    for k in range(12):
        ring = occ.addCylinder(0, 0, 0, 0, 0, 0.6, 1.9)
        inner = occ.addCylinder(0, 0, 0, 0, 0, 0.6, 1.5)
        occ.cut([(3, ring)], [(3, inner)])
        box = occ.addBox(0, -0.2, 0, 2.0, 0.4, 0.6)
        tooth, _ = occ.intersect([(3, ring)], [(3, box)])
        occ.rotate(tooth, 0, 0, 0, 0, 0, 1, 2 * math.pi * k / 12)
    return dict(description="a spur gear in the manner of the paper's example 8: a holed hub (radii 0.5 and 1.5, "
                            "height 0.6) with twelve teeth around it (0.4 wide, to radius 1.9); each tooth's inner "
                            "face splits the hub's wall and is swept from there",
                paper=dict(example=8, hexahedra=13712, arguments=["--size", "0.07"]))


def crank():
    occ = gmsh.model.occ
    occ.addCylinder(0, 0, 0, 0, 0, 1.0, 0.5)
    occ.addBox(-0.7, -0.7, 1.0, 2.9, 1.4, 0.4)
    occ.addCylinder(1.5, 0, 1.4, 0, 0, 0.8, 0.4)
    occ.addBox(-0.7, -0.7, 2.2, 2.9, 1.4, 0.4)
    occ.addCylinder(0, 0, 2.6, 0, 0, 1.0, 0.5)
    return dict(description="a crank in the manner of the paper's example 9: journal, arm, offset pin, arm, journal; "
                            "each arm carries the journal's disc on one cap and the pin's on the other",
                paper=dict(example=9, hexahedra=15800, arguments=["--size", "0.07"]))


def crank_with_overlapping_discs():
    occ = gmsh.model.occ
    occ.addCylinder(0, 0, 0, 0, 0, 1.0, 0.5)
    occ.addBox(-0.7, -0.7, 1.0, 2.0, 1.4, 0.4)
    occ.addCylinder(0.7, 0, 1.4, 0, 0, 0.8, 0.4)
    return dict(description="a journal, an arm and a pin whose discs overlap across the arm (offset 0.7 < 0.5 + 0.4)",
                supported=False, reason_words=["overlap", "across the sweep", "not supported yet"])


def shaft_with_a_collar():
    add_coaxial_cylinders([(1.0, 0.4), (0.3, 1.0), (1.0, 0.6)])
    return dict(description="a shaft with a collar (radii 0.4, 1 and 0.6): the collar carries both shafts' discs, "
                            "one inside the other across it", supported=False,
                reason_words=["overlap across the sweep", "not supported yet"])


def tilted(builder):
    """The assembly turned by 0.7 rad about (1, 2, 3) and moved: no plane of it is axis-aligned."""
    info = builder()
    occ = gmsh.model.occ
    volumes = occ.getEntities(3)
    occ.rotate(volumes, 0, 0, 0, 1, 2, 3, 0.7)
    occ.translate(volumes, 0.3, -1.1, 2.4)
    info["description"] += "; turned by 0.7 rad about (1, 2, 3)"
    info["tilt"] = dict(axis=[1, 2, 3], angle=0.7, translation=[0.3, -1.1, 2.4])
    return info


def not_imprinted_curved(builder):
    """Parts that touch along curved faces, each triangulated on its own: their chords differ."""
    info = builder()
    info.pop("paper", None)
    info.update(supported=False, reason_words=["curved surface", "share no triangle"])
    return info


ASSEMBLIES = [
    ("stacked_cylinders", stacked_cylinders, True),
    ("segmented_tube", segmented_tube, True),
    ("pins_on_plate", pins_on_plate, True),
    ("box_tower", box_tower, True),
    ("boxes_in_a_row", boxes_in_a_row, True),
    ("boxes_around_a_corner", boxes_around_a_corner, True),
    ("boxes_2x2", boxes_2x2, True),
    ("block_array", block_array, True),
    ("mitred_frame", mitred_frame, True),
    ("sectored_ring", sectored_ring, True),
    ("torus_in_sectors", torus_in_sectors, True),
    ("bridged_boxes", bridged_boxes, True),
    ("pillars_and_beam", pillars_and_beam, True),
    ("pillar_under_the_middle", pillar_under_the_middle, True),
    ("rib_on_plate_edge", rib_on_plate_edge, True),
    ("gear", gear, True),
    ("crank", crank, True),
    ("crank_with_overlapping_discs", crank_with_overlapping_discs, True),
    ("shaft_with_a_collar", shaft_with_a_collar, True),
    ("stacked_cylinders_not_imprinted", stacked_cylinders, False),
    ("crank_not_imprinted", crank, False),
    ("segmented_tube_not_imprinted", segmented_tube, False),
    ("pins_on_plate_not_imprinted", pins_on_plate, False),
    ("pins_on_plate_tilted_not_imprinted", lambda: tilted(pins_on_plate), False),
    ("box_tower_not_imprinted", box_tower, False),
    ("boxes_in_a_row_not_imprinted", boxes_in_a_row, False),
    ("boxes_around_a_corner_not_imprinted", boxes_around_a_corner, False),
    ("boxes_2x2_not_imprinted", boxes_2x2, False),
    ("block_array_not_imprinted", block_array, False),
    ("bridged_boxes_not_imprinted", bridged_boxes, False),
    ("pillars_and_beam_not_imprinted", pillars_and_beam, False),
    ("rib_on_plate_edge_not_imprinted", rib_on_plate_edge, False),
    ("gear_not_imprinted", lambda: not_imprinted_curved(gear), False),
    ("mitred_frame_not_imprinted", mitred_frame, False),
    ("overlapping_boxes", overlapping_boxes, False),
]


# --------------------------------------------------------------------------
# a randomized family (--family N): the same kinds with random dimensions
# --------------------------------------------------------------------------

def random_stack(rng):
    occ = gmsh.model.occ
    n = rng.randint(2, 4)
    radii = sorted((rng.uniform(0.3, 1.0) for _ in range(n)), reverse=rng.random() < 0.5)
    z = 0.0
    for r in radii:
        h = rng.uniform(0.2, 1.0)
        occ.addCylinder(0, 0, z, 0, 0, h, r)
        z += h
    return dict(description="%d coaxial cylinders stacked, radii %s (monotone)" % (n, ", ".join("%.3f" % r for r in radii)))


def random_pins(rng):
    occ = gmsh.model.occ
    a, b, t = rng.uniform(2, 4), rng.uniform(1.5, 3), rng.uniform(0.2, 0.6)
    occ.addBox(0, 0, 0, a, b, t)
    pins = []
    for _ in range(50):
        if len(pins) == 4:
            break
        r = rng.uniform(0.15, 0.5)
        x, y = rng.uniform(r + 0.1, a - r - 0.1), rng.uniform(r + 0.1, b - r - 0.1)
        if all(math.hypot(x - px, y - py) > r + pr + 0.1 for px, py, pr in pins):
            pins.append((x, y, r))
    for x, y, r in pins:
        occ.addCylinder(x, y, t, 0, 0, rng.uniform(0.3, 1.2), r)
    return dict(description="a %.2f x %.2f x %.2f plate with %d pins" % (a, b, t, len(pins)))


def random_tube(rng):
    occ = gmsh.model.occ
    outer = rng.uniform(0.8, 1.2)
    inner = rng.uniform(0.3, 0.7) * outer
    z = 0.0
    n = rng.randint(2, 4)
    for _ in range(n):
        length = rng.uniform(0.3, 1.5)
        o = occ.addCylinder(0, 0, z, 0, 0, length, outer)
        i = occ.addCylinder(0, 0, z, 0, 0, length, inner)
        occ.cut([(3, o)], [(3, i)])
        z += length
    return dict(description="a tube (radii %.3f, %.3f) in %d segments" % (outer, inner, n))


def random_gear(rng):
    occ = gmsh.model.occ
    teeth = rng.randint(6, 16)
    bore, hub, tip, height = rng.uniform(0.3, 0.6), rng.uniform(1.2, 1.6), 0.0, rng.uniform(0.3, 0.8)
    tip = hub + rng.uniform(0.2, 0.5)
    width = rng.uniform(0.3, 0.7) * 2 * math.pi * hub / teeth
    h = occ.addCylinder(0, 0, 0, 0, 0, height, hub)
    b = occ.addCylinder(0, 0, 0, 0, 0, height, bore)
    occ.cut([(3, h)], [(3, b)])
    for k in range(teeth):
        ring = occ.addCylinder(0, 0, 0, 0, 0, height, tip)
        inner = occ.addCylinder(0, 0, 0, 0, 0, height, hub)
        occ.cut([(3, ring)], [(3, inner)])
        box = occ.addBox(0, -width / 2, 0, tip + 0.1, width, height)
        tooth, _ = occ.intersect([(3, ring)], [(3, box)])
        occ.rotate(tooth, 0, 0, 0, 0, 0, 1, 2 * math.pi * k / teeth)
    return dict(description="a gear: hub %.3f-%.3f, %d teeth %.3f wide to %.3f, height %.3f" % (bore, hub, teeth, width, tip, height))


def random_row(rng):
    occ = gmsh.model.occ
    n = rng.randint(2, 5)
    depth, height = rng.uniform(0.5, 1.5), rng.uniform(0.3, 1.0)
    x = 0.0
    for _ in range(n):
        w = rng.uniform(0.3, 1.2)
        occ.addBox(x, 0, 0, w, depth, height)
        x += w
    return dict(description="%d boxes in a row" % n)


def random_array(rng):
    """nx x ny x nz boxes (at least four, round a corner in two directions at least) between grid
    lines of random spacing."""
    while True:
        n = [rng.randint(1, 4) for _ in range(3)]
        if sorted(n)[1] >= 2 and n[0] * n[1] * n[2] <= 27:
            break
    lines = []
    for k in range(3):
        x = [0.0]
        for _ in range(n[k]):
            x.append(x[-1] + rng.uniform(0.3, 1.2))
        lines.append(x)
    add_block_array(*lines)
    return dict(description="%d x %d x %d boxes" % tuple(n))


def random_crank(rng):
    """Journals, arms and pins along z: one or two throws, each pin at its own angle; the arms are
    boxes or stadiums (a box between two half discs), and each carries a journal's (or the
    previous pin's) disc on one cap and a pin's (or the next journal's) on the other, apart
    across the sweep."""
    occ = gmsh.model.occ
    throws = rng.randint(1, 2)
    rj = rng.uniform(0.3, 0.6)
    z = 0.0

    def cylinder(x, y, length, r):
        nonlocal z
        occ.addCylinder(x, y, z, 0, 0, length, r)
        z += length

    def arm(a, b, ra, rb, thickness, stadium):
        """An arm from the disc (a, ra) to the disc (b, rb), both inside it with a margin."""
        nonlocal z
        margin = 0.12 + 0.2 * rng.random()
        w = max(ra, rb) + margin
        dx, dy = b[0] - a[0], b[1] - a[1]
        length = math.hypot(dx, dy)
        angle = math.atan2(dy, dx)
        if stadium:
            c1 = occ.addCylinder(0, 0, z, 0, 0, thickness, w)
            c2 = occ.addCylinder(length, 0, z, 0, 0, thickness, w)
            bx = occ.addBox(0, -w, z, length, 2 * w, thickness)
            body, _ = occ.fuse([(3, bx)], [(3, c1), (3, c2)])
        else:
            body = [(3, occ.addBox(-w, -w, z, length + 2 * w, 2 * w, thickness))]
        occ.rotate(body, 0, 0, 0, 0, 0, 1, angle)
        occ.translate(body, a[0], a[1], 0)
        z += thickness

    cylinder(0, 0, rng.uniform(0.4, 1.0), rj)
    for t in range(throws):
        rp = rng.uniform(0.2, 0.5)
        offset = rj + rp + rng.uniform(0.15, 0.8)
        theta = rng.uniform(0, 2 * math.pi)
        pin = (offset * math.cos(theta), offset * math.sin(theta))
        stadium = rng.random() < 0.5
        thickness = rng.uniform(0.2, 0.5)
        arm((0, 0), pin, rj, rp, thickness, stadium)
        cylinder(pin[0], pin[1], rng.uniform(0.3, 0.9), rp)
        arm((0, 0), pin, rj, rp, thickness, stadium)
        cylinder(0, 0, rng.uniform(0.3, 1.0), rj)
    return dict(description="a crank of %d throw%s, journals of radius %.3f" % (throws, "s" if throws > 1 else "", rj))


def random_beam(rng):
    """A beam on 2 to 4 pillars at random places along it (0.2 apart at least, the first and last
    flush with the beam's ends or not): each pillar as deep as the beam (its top reaches the
    beam's border on two or three sides), flush with one face of it, or inset (0.15 from its
    faces at least: narrower gaps than an element are a limit of the cap mesher, not the test)."""
    occ = gmsh.model.occ
    n = rng.randint(2, 4)
    length, depth = rng.uniform(2.5, 5), rng.uniform(0.6, 1.4)
    pillar_height, thickness = rng.uniform(0.5, 1.5), rng.uniform(0.2, 0.6)
    widths = [rng.uniform(0.3, 0.8) for _ in range(n)]
    ends = [0.0 if rng.random() < 0.5 else rng.uniform(0.15, 0.4) for _ in range(2)]
    room = length - ends[0] - ends[1] - 0.2 * (n - 1) - 0.1  # the pillars and their gaps fit in the beam
    if sum(widths) > room:
        widths = [w * room / sum(widths) for w in widths]
    free = length - sum(widths) - ends[0] - ends[1] - 0.2 * (n - 1)
    # The free length goes to the gaps, and to the far end when the last pillar is not flush with it.
    pieces = n if ends[1] > 0 else n - 1
    cuts = sorted(rng.uniform(0, free) for _ in range(pieces - 1))
    gaps = [0.2 + b - a for a, b in zip([0.0] + cuts, cuts + [free])][:n - 1]
    x = ends[0]
    styles = []
    for k in range(n):
        style = rng.choice(["deep", "flush", "inset"])
        if style == "deep":
            y0, d = 0.0, depth
        elif style == "flush":
            d = min(rng.uniform(0.3, 0.8) * depth, depth - 0.15)
            y0 = 0.0 if rng.random() < 0.5 else depth - d
        else:
            d = min(rng.uniform(0.3, 0.7) * depth, depth - 0.3)
            y0 = rng.uniform(0.15, depth - d - 0.15)
        occ.addBox(x, y0, 0, widths[k], d, pillar_height)
        styles.append(style)
        x += widths[k] + (gaps[k] if k < n - 1 else 0)
    occ.addBox(0, 0, pillar_height, length, depth, thickness)
    return dict(description="a beam %.2f x %.2f x %.2f on %d pillars (%s)" % (length, depth, thickness, n, ", ".join(styles)))


def random_frame(rng):
    """A mitred frame round a convex polygon (3 to 8 sides, its corners jittered on an ellipse):
    bar i joins outer corners i and i+1, its inner corners where the edges' offsets by the bar
    width meet."""
    occ = gmsh.model.occ
    n = rng.randint(3, 8)
    a, b = rng.uniform(1.5, 3.0), rng.uniform(1.5, 3.0)
    width, height = rng.uniform(0.2, 0.5), rng.uniform(0.2, 0.8)
    angles = [2 * math.pi * (i + rng.uniform(-0.2, 0.2)) / n for i in range(n)]
    outer = [np.array([a * math.cos(t), b * math.sin(t)]) for t in angles]
    inward = []
    for i in range(n):
        d = outer[(i + 1) % n] - outer[i]
        inward.append(np.array([-d[1], d[0]]) / np.linalg.norm(d))  # the polygon turns counterclockwise
    inner = []
    for i in range(n):
        # Offset lines of edges i-1 and i: p + s d; solved for their crossing.
        p0, d0 = outer[i - 1] + width * inward[i - 1], outer[i] - outer[i - 1]
        p1, d1 = outer[i] + width * inward[i], outer[(i + 1) % n] - outer[i]
        s_t = np.linalg.solve(np.column_stack([d0, -d1]), p1 - p0)
        inner.append(p0 + s_t[0] * d0)
    for i in range(n):
        j = (i + 1) % n
        corners = [outer[i], outer[j], inner[j], inner[i]]
        points = [occ.addPoint(float(c[0]), float(c[1]), 0) for c in corners]
        lines = [occ.addLine(points[k], points[(k + 1) % 4]) for k in range(4)]
        face = occ.addPlaneSurface([occ.addCurveLoop(lines)])
        occ.extrude([(2, face)], 0, 0, height)
    return dict(description="a mitred frame of %d bars round an ellipse %.3f x %.3f, bars %.3f wide and %.3f high"
                            % (n, a, b, width, height))


def random_ring(rng):
    """A ring cut into 3 to 10 sectors of random angles (each at least half the mean)."""
    occ = gmsh.model.occ
    n = rng.randint(3, 10)
    weights = [rng.uniform(0.5, 1.5) for _ in range(n)]
    inner_r = rng.uniform(0.4, 1.2)
    outer_r = inner_r + rng.uniform(0.2, 0.8)
    height = rng.uniform(0.2, 1.0)
    start = 0.0
    for w in weights:
        angle = 2 * math.pi * w / sum(weights)
        o = occ.addCylinder(0, 0, 0, 0, 0, height, outer_r, angle=angle)
        i = occ.addCylinder(0, 0, 0, 0, 0, height, inner_r, angle=angle)
        sector, _ = occ.cut([(3, o)], [(3, i)])
        occ.rotate(sector, 0, 0, 0, 0, 0, 1, start)
        start += angle
    return dict(description="a ring (radii %.3f, %.3f, height %.3f) cut into %d sectors" % (inner_r, outer_r, height, n))


def random_torus(rng):
    """A torus cut into 3 to 8 sectors of random angles (each at least half the mean)."""
    occ = gmsh.model.occ
    n = rng.randint(3, 8)
    weights = [rng.uniform(0.5, 1.5) for _ in range(n)]
    major = rng.uniform(1.0, 2.0)
    minor = rng.uniform(0.15, 0.6) * major
    start = 0.0
    for w in weights:
        angle = 2 * math.pi * w / sum(weights)
        sector = occ.addTorus(0, 0, 0, major, minor, angle=angle)
        occ.rotate([(3, sector)], 0, 0, 0, 0, 0, 1, start)
        start += angle
    return dict(description="a torus (radii %.3f, %.3f) cut into %d sectors" % (major, minor, n), per_2pi=48)


FAMILY_KINDS = [("stack", random_stack), ("pins", random_pins), ("tube", random_tube), ("gear", random_gear),
                ("row", random_row), ("crank", random_crank),
                ("beam", random_beam), ("frame", random_frame), ("ring", random_ring),
                ("torus", random_torus), ("array", random_array)]
DEFAULT_FAMILY_KINDS = ["stack", "pins", "tube", "gear", "row"]


def triangles_of_volume(volume, index_of_tag):
    tris = []
    for dim, s in gmsh.model.getBoundary([(3, volume)], oriented=False, recursive=False):
        etypes, _, enodes = gmsh.model.mesh.getElements(2, abs(s))
        for et, en in zip(etypes, enodes):
            assert et == 2, "unexpected element type %d" % et
            tris.extend(np.asarray(en, int).reshape(-1, 3).tolist())
    return np.array([[index_of_tag[int(n)] for n in t] for t in tris], int)


def build(name, builder, imprinted):
    gmsh.clear()
    gmsh.model.add(name)
    info = builder()
    occ = gmsh.model.occ
    occ.synchronize()
    volumes = [tag for _, tag in gmsh.model.getEntities(3)]
    if imprinted:
        out, _ = occ.fragment([(3, v) for v in volumes[:1]], [(3, v) for v in volumes[1:]])
        occ.synchronize()
        volumes = [tag for dim, tag in out if dim == 3]
    box = [min(gmsh.model.getBoundingBox(3, v)[k] for v in volumes) for k in range(3)] + \
          [max(gmsh.model.getBoundingBox(3, v)[k] for v in volumes) for k in range(3, 6)]
    diag = math.dist(box[:3], box[3:])
    gmsh.option.setNumber("Mesh.MeshSizeMax", diag / 40)
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.0)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", info.pop("per_2pi", PER_2PI))
    gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
    gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 1)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    parts = []
    if imprinted:
        gmsh.model.mesh.generate(2)
        tags, coords, _ = gmsh.model.mesh.getNodes()
        coords = np.asarray(coords, float).reshape(-1, 3)
        index_of_tag = {int(t): i for i, t in enumerate(tags)}
        for v in volumes:
            parts.append((v, ms.merged_outward_surface(coords, triangles_of_volume(v, index_of_tag))))
    else:
        # Each part on its own, meshed alone at a size of its own (0.8, 1.0, 1.2, ... of the
        # imprinted size), as parts exported one by one are: coincident faces get different
        # triangles, and their borders different points.
        specs = [(v, gmsh.model.getBoundingBox(3, v)) for v in volumes]
        for k, (v, _) in enumerate(specs):
            gmsh.option.setNumber("Mesh.MeshSizeMax", diag / 40 * (0.8 + 0.2 * (k % 3)))
            gmsh.model.mesh.clear()
            for other in volumes:
                gmsh.model.setVisibility([(3, other)], 1 if other == v else 0, recursive=True)
            gmsh.model.mesh.generate(2)
            tags, coords, _ = gmsh.model.mesh.getNodes()
            coords = np.asarray(coords, float).reshape(-1, 3)
            index_of_tag = {int(t): i for i, t in enumerate(tags)}
            parts.append((v, ms.merged_outward_surface(coords, triangles_of_volume(v, index_of_tag))))
    # Parts in a fixed order: by the lowest corner of their box (z, then y, then x).
    parts.sort(key=lambda p: tuple(round(c, 9) for c in reversed(gmsh.model.getBoundingBox(3, p[0])[:3])))
    out = []
    for k, (v, (V, F)) in enumerate(parts):
        occ_volume = occ.getMass(3, v)
        assert ms.is_closed_oriented(F), (name, k)
        assert ms.is_vertex_manifold(F, len(V)), (name, k)
        assert ms.components(F, len(V)) == 1, (name, k)
        vol = ms.signed_volume(V, F)
        assert abs(vol / occ_volume - 1) < 0.01, (name, k, vol, occ_volume)
        out.append(dict(file="part%d.off" % (k + 1), vertices=len(V), triangles=len(F), volume=occ_volume,
                        triangulated_volume=vol, V=V, F=F))
    info.update(name=name, imprinted=imprinted, diagonal=diag, supported=info.get("supported", True))
    return out, info


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=HERE)
    ap.add_argument("--family", type=int, default=0, metavar="N",
                    help="write N random assemblies instead (case k: kind k modulo the number of kinds, random.Random(k))")
    ap.add_argument("--kinds", default=",".join(DEFAULT_FAMILY_KINDS),
                    help="with --family: the kinds, in turn (default %(default)s; also: crank, beam, frame, ring, torus, array)")
    ap.add_argument("--not-imprinted", action="store_true",
                    help="with --family: each part triangulated on its own (the gears, whose teeth touch the hub "
                         "along its curved wall, are then to be refused)")
    args = ap.parse_args()
    assemblies = ASSEMBLIES
    if args.family:
        import random
        assemblies = []
        kinds = [(kind, dict(FAMILY_KINDS)[kind]) for kind in args.kinds.split(",")]
        for k in range(args.family):
            kind, maker = kinds[k % len(kinds)]
            rng = random.Random(k)
            build_case = (lambda m, r: (lambda: m(r)))(maker, rng)
            if args.not_imprinted and kind == "gear":
                build_case = (lambda b: (lambda: not_imprinted_curved(b)))(build_case)
            assemblies.append(("case_%03d_%s" % (k, kind), build_case, not args.not_imprinted))
    gmsh.initialize(["-noenv"], readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    gmsh.option.setNumber("Mesh.MaxRetries", 1)
    catalogue = []
    for name, builder, imprinted in assemblies:
        parts, info = build(name, builder, imprinted)
        folder = os.path.join(args.out, name)
        os.makedirs(folder, exist_ok=True)
        for p in parts:
            ms.write_off(os.path.join(folder, p["file"]), p.pop("V"), p.pop("F"), comment=info["description"])
        info["parts"] = parts
        info["total_volume"] = sum(p["volume"] for p in parts)
        catalogue.append(info)
        print("%-34s %d parts, %s triangles" % (name, len(parts), "+".join(str(p["triangles"]) for p in parts)))
    gmsh.finalize()
    with open(os.path.join(args.out, "assemblies.json"), "w") as f:
        json.dump(catalogue, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
