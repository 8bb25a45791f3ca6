#!/usr/bin/python3
"""A reproducible, randomized family of real-looking CAD parts (issue 10): sweepable ones whose
sweep fillets, chamfers, grooves and holes hide from a sharp-edge segmentation, and parts that
are not one-to-one sweepable and must be refused.

    /usr/bin/python3 test/Sweep_mesher_3/checks/cad_family.py --out DIR [--first I] [--count N]

writes DIR/cad_IIII_<kind>.off for the cases I .. I+N-1 and DIR/family.json with their metadata
(the interface of nonaffine_family.py, whose command line and make_cases() it uses, so that
benchmark/Sweep_mesher_3/run_nonaffine_family.py --family cad runs them). Case `index` < 1000 has the kind KINDS[index % 7] and draws every parameter
from random.Random(index). Each part is built with Gmsh's OpenCASCADE kernel as a designer draws
it (boxes, cylinders, extruded polygons, booleans, then fillets and chamfers on chosen edges):

- filleted_block: a box with its vertical edges, its top edges or all its edges filleted or
  chamfered (radius 5-25 % of its thinnest side);
- rounded_profile: a random star-shaped polygon of 4-8 vertices extruded, some of its vertical
  edges filleted, its top (or top and bottom) edges filleted or chamfered;
- holed_plate: a plate with 1-3 round through holes, the holes' edges filleted or chamfered at
  either end or none, the outer vertical edges filleted or not;
- ring: an annulus, each of its four circular edges plain, filleted or chamfered;
- grooved_shaft: a cylinder with 1-2 grooves (round: a torus cut; V: a revolved triangle cut)
  and its ends plain, chamfered or filleted;
- nut: a 4-8-sided prism with a bore, the bore's edges and the prism's top edges plain,
  filleted or chamfered;
- not_sweepable: a stepped pin (2-3 radii, the steps filleted or not), a headed bolt, a plate
  with a boss on top (filleted or not), or a shaft with a cross hole (`sweepable: false`);
- curved_panel (the cases from CURVED_FIRST = 1000 on; the seven kinds above cycle below it): a
  sector of a thick cylindrical shell with 0-2 radial holes, the edges of its outer face, its
  inner face or both filleted or chamfered (its caps are cylinders, not planes).

Each draw is checked as the bundled parts are (make_cad_parts.py): one OCC volume, its Gmsh
triangulation (Frontal-Delaunay, size the bounding-box diagonal / 40, 16 elements per 2 pi of
curvature, but not below the diagonal / 300) merged into one closed, oriented, vertex-manifold
surface of one component, the triangulated volume within 1 % of OCC's (exact on these analytic
faces). A draw that fails (an OCC fillet that does not close, a triangulation off in volume) is
drawn again from the same random stream. The triangulation is then scaled, turned and moved as
the non-affine family's.
"""

import math
import os
import random
import sys
import time

import gmsh

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.normpath(os.path.join(HERE, "..", "data", "solids")))
sys.path.insert(0, HERE)
import make_solids as ms  # noqa: E402
import nonaffine_family  # noqa: E402
from nonaffine_family import draw_placement, ensure_gmsh, is_gmsh_error, place_points  # noqa: E402

# Cases 0, 1, ... cycle through the first seven kinds; from CURVED_FIRST on every case is a
# curved panel (added later: the first seven keep their indices).
KINDS = ("filleted_block", "rounded_profile", "holed_plate", "ring", "grooved_shaft", "nut", "not_sweepable",
         "curved_panel")
CYCLED_KINDS = KINDS[:7]
CURVED_FIRST = 1000
PER_2PI = 16
SIZE_OVER_DIAGONAL = 40.0
# Curvature sizing stops at diagonal / 300: a fillet of 0.5 % of the part (the family draws them)
# got 400,000 triangles without it, and one draw took Gmsh past 12 GB.
MIN_SIZE_OVER_DIAGONAL = 300.0
VOLUME_TOLERANCE = 0.01            # triangulated volume vs OCC's
CHECK_MIN_SCALED_JACOBIAN = 0.2    # run_nonaffine_family.py --family cad --check: issue 10's bounds
CHECK_VOLUME_TOLERANCE = 0.03
MAX_DRAWS = 20
TOL = 1e-6


class Rejected(Exception):
    """A draw that does not give a valid part (the message says why); the case draws again."""


# --------------------------------------------------------------------------
# OCC helpers
# --------------------------------------------------------------------------

def occ():
    return gmsh.model.occ


def the_volume():
    occ().synchronize()
    volumes = gmsh.model.getEntities(3)
    if len(volumes) != 1:
        raise Rejected("%d volumes" % len(volumes))
    return volumes[0][1]


def curves_of(volume, predicate):
    """The curves of the volume whose bounding box (x0, y0, z0, x1, y1, z1) satisfies predicate."""
    occ().synchronize()
    surfaces = gmsh.model.getBoundary([(3, volume)], oriented=False)
    curves = gmsh.model.getBoundary(surfaces, combined=False, oriented=False)
    return sorted({t for d, t in curves if d == 1 and predicate(*occ().getBoundingBox(1, t))})


def faces_of(volume, predicate, surface_type=None):
    occ().synchronize()
    return [t for d, t in gmsh.model.getBoundary([(3, volume)], oriented=False)
            if (surface_type is None or gmsh.model.getType(2, t) == surface_type)
            and predicate(*occ().getBoundingBox(2, t))]


def at_height(z):
    return lambda x0, y0, z0, x1, y1, z1: abs(z0 - z) < TOL and abs(z1 - z) < TOL


def vertical(x0, y0, z0, x1, y1, z1):
    return abs(x1 - x0) < TOL and abs(y1 - y0) < TOL and z1 - z0 > TOL


def circle_at(z, radius, cx=0.0, cy=0.0):
    def ok(x0, y0, z0, x1, y1, z1):
        return (at_height(z)(x0, y0, z0, x1, y1, z1) and abs((x1 - x0) / 2 - radius) < 1e-3
                and abs((x0 + x1) / 2 - cx) < 1e-3 and abs((y0 + y1) / 2 - cy) < 1e-3)
    return ok


def round_edges(volume, curves, how, size, plane_z=None):
    """Fillets (how "fillet") or chamfers (how "chamfer": equal distances, measured on the plane
    at plane_z) the curves; returns the new volume. "plain" leaves it."""
    if how == "plain" or not curves:
        return volume
    if how == "fillet":
        out = occ().fillet([volume], curves, [size])
    else:
        planes = faces_of(volume, at_height(plane_z), "Plane")
        if not planes:
            raise Rejected("no plane at z = %g for the chamfer" % plane_z)
        # each curve with the plane it lies on (a plate's top is one plane, a nut's too)
        out = occ().chamfer([volume], curves, [planes[0]] * len(curves), [size] * len(curves))
    volumes = [t for d, t in out if d == 3]
    if len(volumes) != 1:
        raise Rejected("the %s gave %d volumes" % (how, len(volumes)))
    return volumes[0]


def treatment(rng, plain_share=0.3):
    r = rng.random()
    return "plain" if r < plain_share else ("fillet" if r < plain_share + (1 - plain_share) / 2 else "chamfer")


# --------------------------------------------------------------------------
# the kinds (each returns the part's parameters; the model holds its one volume)
# --------------------------------------------------------------------------

def filleted_block(rng):
    a, b, c = rng.uniform(1, 4), rng.uniform(1, 4), rng.uniform(0.4, 2)
    mode = rng.choice(["vertical", "top", "vertical_and_top", "all"])
    how = rng.choice(["fillet", "chamfer"]) if mode != "all" else "fillet"
    r = rng.uniform(0.05, 0.25) * min(a, b, c)
    v = occ().addBox(0, 0, 0, a, b, c)
    if mode in ("vertical", "vertical_and_top"):
        v = round_edges(v, curves_of(v, vertical), "fillet" if mode == "vertical_and_top" else how, r, c)
    if mode in ("top", "vertical_and_top"):
        v = round_edges(v, curves_of(v, at_height(c)), how, 0.8 * r, c)
    if mode == "all":
        v = round_edges(v, curves_of(v, lambda *box: True), "fillet", r)
    return dict(size=[a, b, c], mode=mode, treatment=how, radius=r), True


def random_polygon(rng, n, radius=1.0):
    """A star-shaped polygon about the origin: n vertices at jittered angles and radii 0.6-1.2."""
    angles = sorted((2 * math.pi * (k + rng.uniform(-0.3, 0.3)) / n) for k in range(n))
    return [(radius * r * math.cos(t), radius * r * math.sin(t))
            for t, r in ((t, rng.uniform(0.6, 1.2)) for t in angles)]


def extruded_polygon(points, height):
    P = [occ().addPoint(x, y, 0) for x, y in points]
    lines = [occ().addLine(P[k], P[(k + 1) % len(P)]) for k in range(len(P))]
    face = occ().addPlaneSurface([occ().addCurveLoop(lines)])
    return [t for d, t in occ().extrude([(2, face)], 0, 0, height) if d == 3][0]


def rounded_profile(rng):
    n = rng.randint(4, 8)
    points = random_polygon(rng, n)
    h = rng.uniform(0.3, 2.0)
    v = extruded_polygon(points, h)
    shortest = min(math.dist(points[k], points[(k + 1) % n]) for k in range(n))
    r_vertical = rng.uniform(0.05, 0.3) * shortest
    chosen = [k for k in range(n) if rng.random() < 0.6]
    verticals = curves_of(v, lambda x0, y0, z0, x1, y1, z1: vertical(x0, y0, z0, x1, y1, z1) and any(
        math.dist((x0, y0), points[k]) < 1e-6 for k in chosen))
    v = round_edges(v, verticals, "fillet", r_vertical)
    ends = rng.choice(["top", "top_and_bottom", "none"])
    how = rng.choice(["fillet", "chamfer"])
    r_end = rng.uniform(0.05, 0.2) * min(h, r_vertical if verticals else shortest)
    if ends != "none":
        v = round_edges(v, curves_of(v, at_height(h)), how, r_end, h)
    if ends == "top_and_bottom":
        v = round_edges(v, curves_of(v, at_height(0)), how, r_end, 0)
    return dict(vertices=[list(p) for p in points], height=h, filleted_vertices=chosen, vertical_radius=r_vertical,
                ends=ends, end_treatment=how, end_size=r_end), True


def holed_plate(rng):
    a, b, t = rng.uniform(2, 4), rng.uniform(2, 4), rng.uniform(0.2, 0.8)
    holes = []
    for _ in range(rng.randint(1, 3)):
        for _ in range(50):
            r = rng.uniform(0.1, 0.22) * min(a, b)
            x, y = rng.uniform(r + 0.15 * a, a - r - 0.15 * a), rng.uniform(r + 0.15 * b, b - r - 0.15 * b)
            if all(math.dist((x, y), (hx, hy)) > 1.6 * (r + hr) for hx, hy, hr in holes):
                holes.append((x, y, r))
                break
    v = occ().addBox(0, 0, 0, a, b, t)
    if rng.random() < 0.5:
        v = round_edges(v, curves_of(v, vertical), "fillet", rng.uniform(0.05, 0.2) * min(a, b))
    out, _ = occ().cut([(3, v)], [(3, occ().addCylinder(x, y, -0.1, 0, 0, t + 0.2, r)) for x, y, r in holes])
    v = out[0][1]
    ends = [treatment(rng, 0.34), treatment(rng, 0.34)]
    size = rng.uniform(0.1, 0.35) * min(t, min(r for _, _, r in holes))
    for z, how in ((t, ends[0]), (0.0, ends[1])):
        v = round_edges(v, sum((curves_of(v, circle_at(z, r, x, y)) for x, y, r in holes), []), how, size, z)
    return dict(size=[a, b, t], holes=holes, hole_ends=ends, hole_edge_size=size), True


def ring(rng):
    ro = rng.uniform(1, 3)
    ri = ro * rng.uniform(0.4, 0.8)
    h = ro * rng.uniform(0.15, 1.0)
    out, _ = occ().cut([(3, occ().addCylinder(0, 0, 0, 0, 0, h, ro))], [(3, occ().addCylinder(0, 0, -0.1, 0, 0, h + 0.2, ri))])
    v = out[0][1]
    edges = {}
    size = rng.uniform(0.05, 0.3) * min(h, ro - ri)
    for z in (h, 0.0):
        for r in (ro, ri):
            how = treatment(rng)
            edges["z=%s r=%s" % ("top" if z else "bottom", "outer" if r == ro else "inner")] = how
            v = round_edges(v, curves_of(v, circle_at(z, r)), how, size, z)
    return dict(outer_radius=ro, inner_radius=ri, height=h, edges=edges, edge_size=size), True


def grooved_shaft(rng):
    R = rng.uniform(0.3, 1.0)
    L = R * rng.uniform(3, 8)
    v = occ().addCylinder(0, 0, 0, 0, 0, L, R)
    grooves = []
    count = rng.randint(1, 2)
    for k in range(count):
        z = L * (k + rng.uniform(0.35, 0.65)) / count
        depth = R * rng.uniform(0.1, 0.25)
        shape = rng.choice(["round", "V"])
        if shape == "round":
            cutter = occ().addTorus(0, 0, z, R + rng.uniform(-0.3, 0.3) * depth, depth)
        else:
            w = depth * rng.uniform(0.6, 1.5)
            P = [occ().addPoint(R + 0.5 * depth, 0, z - w), occ().addPoint(R - depth, 0, z),
                 occ().addPoint(R + 0.5 * depth, 0, z + w)]
            tri = occ().addPlaneSurface([occ().addCurveLoop([occ().addLine(P[0], P[1]), occ().addLine(P[1], P[2]),
                                                              occ().addLine(P[2], P[0])])])
            cutter = [t for d, t in occ().revolve([(2, tri)], 0, 0, 0, 0, 0, 1, 2 * math.pi) if d == 3][0]
        out, _ = occ().cut([(3, v)], [(3, cutter)])
        v = out[0][1]
        grooves.append(dict(z=z, depth=depth, shape=shape))
    ends = [treatment(rng), treatment(rng)]
    size = R * rng.uniform(0.05, 0.15)
    for z, how in ((L, ends[0]), (0.0, ends[1])):
        v = round_edges(v, curves_of(v, circle_at(z, R)), how, size, z)
    return dict(radius=R, length=L, grooves=grooves, ends=ends, end_size=size), True


def nut(rng):
    n = rng.choice([4, 5, 6, 6, 6, 8])
    inradius = 1.0
    R = inradius / math.cos(math.pi / n)
    h = rng.uniform(0.4, 1.2)
    v = extruded_polygon([(R * math.cos(2 * math.pi * k / n), R * math.sin(2 * math.pi * k / n)) for k in range(n)], h)
    rb = inradius * rng.uniform(0.3, 0.6)
    out, _ = occ().cut([(3, v)], [(3, occ().addCylinder(0, 0, -0.1, 0, 0, h + 0.2, rb))])
    v = out[0][1]
    bore = [treatment(rng), treatment(rng)]
    size = rng.uniform(0.05, 0.2) * min(h, inradius - rb)
    for z, how in ((h, bore[0]), (0.0, bore[1])):
        v = round_edges(v, curves_of(v, circle_at(z, rb)), how, size, z)
    top = rng.choice(["plain", "plain", "chamfer", "fillet"])
    if top != "plain":
        outer = curves_of(v, lambda x0, y0, z0, x1, y1, z1: at_height(h)(x0, y0, z0, x1, y1, z1)
                          and max(abs(x0), abs(x1), abs(y0), abs(y1)) > rb + 2 * size)
        v = round_edges(v, outer, top, 0.7 * size, h)
    return dict(sides=n, height=h, bore_radius=rb, bore_ends=bore, top=top, edge_size=size), True


def not_sweepable(rng):
    variant = rng.choice(["stepped_pin", "headed_bolt", "plate_with_boss", "cross_hole"])
    params = dict(variant=variant)
    if variant == "stepped_pin":
        radii = sorted((rng.uniform(0.3, 1.0) for _ in range(rng.randint(2, 3))), reverse=True)
        if any(radii[k] - radii[k + 1] < 0.1 for k in range(len(radii) - 1)):
            raise Rejected("steps too small")
        z, v = 0.0, None
        for r in radii:
            length = rng.uniform(0.5, 2.0)
            c = occ().addCylinder(0, 0, z, 0, 0, length, r)
            v = c if v is None else occ().fuse([(3, v)], [(3, c)])[0][0][1]
            z += length
        params.update(radii=radii)
        if rng.random() < 0.5:
            params["step_fillet"] = fillet = 0.3 * min(radii[k] - radii[k + 1] for k in range(len(radii) - 1))
            steps = [t for t in curves_of(v, lambda x0, y0, z0, x1, y1, z1: abs(z1 - z0) < TOL and TOL < z0 < z - TOL)
                     if abs(occ().getBoundingBox(1, t)[3] - occ().getBoundingBox(1, t)[0]) / 2 < max(radii) - 1e-3]
            v = round_edges(v, steps, "fillet", fillet)
    elif variant == "headed_bolt":
        n = rng.choice([4, 6, 6, 8])
        R = 1.0 / math.cos(math.pi / n)
        hh = rng.uniform(0.3, 0.8)
        head = extruded_polygon([(R * math.cos(2 * math.pi * k / n), R * math.sin(2 * math.pi * k / n)) for k in range(n)], hh)
        r = rng.uniform(0.3, 0.7)
        occ().fuse([(3, head)], [(3, occ().addCylinder(0, 0, hh, 0, 0, rng.uniform(1.5, 4), r))])
        params.update(head_sides=n, head_height=hh, shank_radius=r)
    elif variant == "plate_with_boss":
        a, b, t = rng.uniform(2, 4), rng.uniform(2, 4), rng.uniform(0.2, 0.6)
        r = rng.uniform(0.15, 0.3) * min(a, b)
        hb = rng.uniform(0.3, 1.0)
        out, _ = occ().fuse([(3, occ().addBox(0, 0, 0, a, b, t))], [(3, occ().addCylinder(a / 2, b / 2, t, 0, 0, hb, r))])
        v = out[0][1]
        if rng.random() < 0.5:
            v = round_edges(v, curves_of(v, circle_at(t, r, a / 2, b / 2)), "fillet", 0.3 * min(t, hb, r))
            params["boss_fillet"] = True
        params.update(plate=[a, b, t], boss_radius=r, boss_height=hb)
    else:
        R = rng.uniform(0.5, 1.0)
        L = R * rng.uniform(3, 6)
        rh = R * rng.uniform(0.2, 0.5)
        occ().cut([(3, occ().addCylinder(0, 0, 0, 0, 0, L, R))],
                  [(3, occ().addCylinder(-2 * R, 0, L * rng.uniform(0.3, 0.7), 4 * R, 0, 0, rh))])
        params.update(radius=R, length=L, hole_radius=rh)
    return params, False


def curved_panel(rng):
    """A sector of a thick cylindrical shell (a curved cover) with 0-2 radial holes; the edges of
    its outer face, of its inner face, or of both filleted or chamfered. Its caps are the two
    cylindrical faces: with rounded edges no sharp edge and no plane bounds the rounded one."""
    r_in = rng.uniform(1, 3)
    t = r_in * rng.uniform(0.1, 0.35)
    r_out = r_in + t
    angle = math.radians(rng.uniform(40, 150))
    length = r_in * rng.uniform(0.6, 2.0)
    shell, _ = occ().cut([(3, occ().addCylinder(0, 0, 0, 0, 0, length, r_out, angle=angle))],
                         [(3, occ().addCylinder(0, 0, -0.1, 0, 0, length + 0.2, r_in))])
    v = shell[0][1]
    occ().rotate([(3, v)], 0, 0, 0, 0, 0, 1, -angle / 2)  # symmetric about +x: the outer face reaches x = r_out
    edges = {}
    size = rng.uniform(0.15, 0.45) * t
    hows = [treatment(rng, 0.2), treatment(rng, 0.5)]
    rng.shuffle(hows)
    for radius, how in zip((r_out, r_in), hows):
        edges["outer" if radius == r_out else "inner"] = how
        faces = faces_of(v, lambda x0, y0, z0, x1, y1, z1: abs(x1 - radius) < 1e-6 and z1 - z0 > length - 1e-6, "Cylinder")
        if how == "plain":
            continue
        if len(faces) != 1:
            raise Rejected("%d cylindrical faces at radius %g" % (len(faces), radius))
        curves = sorted({abs(t) for d, t in gmsh.model.getBoundary([(2, faces[0])], combined=False, oriented=False)})
        out = (occ().fillet([v], curves, [size]) if how == "fillet"
               else occ().chamfer([v], curves, [faces[0]] * len(curves), [size] * len(curves)))
        volumes = [tag for d, tag in out if d == 3]
        if len(volumes) != 1:
            raise Rejected("the %s gave %d volumes" % (how, len(volumes)))
        v = volumes[0]
    holes = []
    arc = r_in * angle
    for _ in range(rng.choice((0, 1, 1, 2))):
        for _ in range(50):
            rh = rng.uniform(0.08, 0.2) * min(length, arc)
            phi = rng.uniform(-angle / 2 + (rh + size + 0.1 * arc) / r_in, angle / 2 - (rh + size + 0.1 * arc) / r_in)
            z = rng.uniform(rh + size + 0.1 * length, length - rh - size - 0.1 * length)
            if all(math.dist((phi * r_in, z), (p * r_in, hz)) > 1.6 * (rh + hr) for p, hz, hr in holes):
                holes.append((phi, z, rh))
                break
    if holes:
        drills = [(3, occ().addCylinder(0.5 * r_in * math.cos(p), 0.5 * r_in * math.sin(p), z,
                                        r_out * math.cos(p), r_out * math.sin(p), 0, rh)) for p, z, rh in holes]
        out, _ = occ().cut([(3, v)], drills)
        v = out[0][1]
    return dict(inner_radius=r_in, thickness=t, angle_degrees=math.degrees(angle), length=length, edges=edges,
                edge_size=size, holes=holes), True


BUILDERS = dict(filleted_block=filleted_block, rounded_profile=rounded_profile, holed_plate=holed_plate,
                ring=ring, grooved_shaft=grooved_shaft, nut=nut, not_sweepable=not_sweepable, curved_panel=curved_panel)


# --------------------------------------------------------------------------
# cases
# --------------------------------------------------------------------------

def kind_of(index):
    return "curved_panel" if index >= CURVED_FIRST else CYCLED_KINDS[index % len(CYCLED_KINDS)]


def case_name(index):
    return "cad_%04d_%s" % (index, kind_of(index))


def draw_valid_part(index, rng):
    """Draws the case's part until it passes the checks; returns its record and (V, F)."""
    kind = kind_of(index)
    retries = []
    for _ in range(MAX_DRAWS):
        gmsh.clear()
        gmsh.model.add(case_name(index))
        try:
            params, sweepable = BUILDERS[kind](rng)
            volume = the_volume()
            box = gmsh.model.getBoundingBox(3, volume)
            diagonal = math.dist(box[:3], box[3:])
            V, F, occ_volume = ms.mesh_current_volume(diagonal / SIZE_OVER_DIAGONAL, PER_2PI, diagonal / MIN_SIZE_OVER_DIAGONAL)
            if not (ms.is_closed_oriented(F) and ms.is_vertex_manifold(F, len(V)) and ms.components(F, len(V)) == 1):
                raise Rejected("the triangulation is not one closed manifold surface")
            triangulated = ms.signed_volume(V, F)
            if abs(triangulated / occ_volume - 1) > VOLUME_TOLERANCE:
                raise Rejected("triangulated volume %+.2f %% off" % (100 * (triangulated / occ_volume - 1)))
        except (Rejected, Exception) as error:
            if not isinstance(error, Rejected) and not is_gmsh_error(error):
                raise
            retries.append(str(error)[:120])
            continue
        cad_faces = len(gmsh.model.getBoundary([(3, volume)], oriented=False))
        placement = draw_placement(rng)
        V = place_points(V, placement)
        scale3 = placement["scale"] ** 3
        record = dict(index=index, kind=kind, seed=index, sweepable=sweepable, parameters=params, placement=placement,
                      cad_volume=occ_volume * scale3, triangulated_volume=triangulated * scale3,
                      triangles=len(F), vertices=len(V), cad_faces=cad_faces,
                      retries=len(retries), retry_reasons=retries)
        return record, (V, F)
    raise RuntimeError("case %d: no valid draw in %d (%s)" % (index, MAX_DRAWS, "; ".join(retries[-3:])))


def make_case(index, out_path):
    """Writes case `index` to out_path (.off; .stl for binary STL) and returns its metadata."""
    ensure_gmsh()
    start = time.time()
    record, (V, F) = draw_valid_part(index, random.Random(index))
    if out_path.endswith(".stl"):
        ms.write_stl_binary(out_path, V, F)
    else:
        ms.write_off(out_path, V, F, comment="%s, seed %d (test/Sweep_mesher_3/checks/cad_family.py)" % (case_name(index), index))
    record["file"] = os.path.basename(out_path)
    record["seconds"] = time.time() - start
    return record


def describe_case(r):
    """One line on a written case, for nonaffine_family.make_cases()' log."""
    return "%s: %s, %d triangles, %d CAD faces, %d retr%s, %.2f s" % (
        r["file"], "sweepable" if r["sweepable"] else "not sweepable", r["triangles"], r["cad_faces"],
        r["retries"], "y" if r["retries"] == 1 else "ies", r["seconds"])

if __name__ == "__main__":
    sys.exit(nonaffine_family.main(sys.modules[__name__]))
