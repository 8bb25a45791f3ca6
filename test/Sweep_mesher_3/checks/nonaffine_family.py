#!/usr/bin/python3
"""A reproducible, randomized family of one-to-one sweepable solids that are not affine families.

    /usr/bin/python3 test/Sweep_mesher_3/checks/nonaffine_family.py --out DIR [--first I] [--count N]

writes DIR/case_IIII_<kind>.off (ASCII OFF, full double precision, outward) for the cases
I .. I+N-1 and DIR/family.json with their metadata. As a module, `make_case(index, out_path)`
writes one case and returns its metadata.

Case `index` has the kind KINDS[index % 6] and draws every parameter from random.Random(index),
so the family is the same on every machine. The kinds (R = 1 is the nominal radius; the solid
is then scaled by 0.5-2, turned to a uniformly random orientation and moved, see draw_placement):

- star_loft: OCC ThruSections through 3-5 closed splines on a straight axis, each star-shaped
  r(t) = R (1 + sum a_k cos(k t + phi_k)) (main lobe count 3-7, an optional second harmonic,
  |a| summing to at most 0.25), twisted by a total of 0-160 degrees over the length 1-3 R;
- ellipse_loft: 3-5 ellipses whose aspect goes from 1-2.5 : 1 to 1 : 1-2.5 (log-linear, with
  jitter) and which turn by up to 90 degrees, sometimes a circle in the middle;
- convex_to_concave: a circle or an ellipse (aspect up to 1.5) lofted to a star target with 4-7
  lobes of amplitude 20-35 %;
- moving_hole: an outer loft (circle or ellipse, its size changing by up to 10 %) minus an inner
  loft through 3 circles of radius 0.2-0.4 R whose centre crosses the axis (up to 0.3 R to each
  side) and whose radius changes by up to 25 % from cap to cap (OCC cut of two ThruSections);
- helical_pipe: a circle or an ellipse (aspect up to 1.5) swept by OCC's pipe (Frenet
  trihedron) along a spline through points of a helix, a quarter to one turn, the tube diameter
  1/8 to 1/14 of the bounding-box diagonal; planar caps;
- square_to_round: a duct lofted from a square (sharp corners, or a superellipse with rounded
  ones) to a circle split into 4 arcs at the corners' directions (4 side faces whose creases
  fade towards the circle), twisted by 0-45 degrees in half the cases.

Each draw is checked: one OCC volume; its Gmsh triangulation (Frontal-Delaunay, size the
bounding-box diagonal / 50, adjusted to give 3,000 to 30,000 triangles, and made finer where
that leaves the volume more than 0.5 % off, as on the thin pipes; Gmsh 4.8's curvature-based
sizing, Mesh.MeshSizeFromCurvature, takes 5-10 s per loft and is not used) merged into one
closed, consistently oriented, vertex-manifold, outward surface of one component without
degenerate triangles (the helpers of test/Sweep_mesher_3/data/solids/make_solids.py); the
triangulated volume within 1 % of the CAD volume; for the straight kinds, 12 slices across the
axis are simple closed curves (one loop, two for moving_hole), so that the loft does not cut
itself. A draw that fails is drawn again from the same random stream (the retries and their
reasons are recorded), which keeps the family deterministic. Gmsh runs on one thread, without
configuration files, and retries a face it meshes badly only once (Mesh.MaxRetries 1: its
default of 10 splits the face's boundary each time: one draw ran for over 10 minutes and 2 GB).

The CAD volume is the divergence theorem on the OCC faces: (1/3) the integral of x.n over each
face, by composite Gauss quadrature in the parameters of the curved faces (gmsh getValue /
getDerivative; they are untrimmed in these solids, which is checked by their area against the
triangulated one) and on the planar ones as the plane's offset times the area, the area from the
boundary curves (Green's formula, again by Gauss quadrature on the OCC curves). OCC's own
volume (gmsh.model.occ.getMass(3, tag)) is recorded too, but it is not the reference: on lofts
through splines the OCC of Debian 12 is off by up to tens of per cent, either way, and so is its
area (getMass(2, tag)) of a planar face bounded by a closed spline with many points (see also
the convex-to-concave example in examples/Sweep_mesher_3/data/paper/make_paper_solids.py).
"""

import argparse
import json
import math
import os
import random
import sys
import time

import numpy as np
import gmsh

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.normpath(os.path.join(HERE, "..", "data", "solids")))
import make_solids as ms  # noqa: E402

KINDS = ("star_loft", "ellipse_loft", "convex_to_concave", "moving_hole", "helical_pipe", "square_to_round")
MIN_TRIANGLES, MAX_TRIANGLES = 3000, 30000
SIZE_OVER_DIAGONAL = 50.0      # first triangulation size: bounding-box diagonal / 50
VOLUME_TOLERANCE = 0.01        # triangulated volume vs CAD volume
MAX_DRAWS = 20
SLICES = 12


class Rejected(Exception):
    """A draw that does not give a valid solid (the message says why); the case draws again."""


# --------------------------------------------------------------------------
# geometry helpers (OCC kernel of the current Gmsh model)
# --------------------------------------------------------------------------

def polar_points(radius, z, turn, n):
    """n points (x, y, z) of the closed curve r = radius(t), t = 2 pi j / n, turned by `turn`
    about the z axis: point j of every section sits at the same t, so lofts do not twist at
    their seam."""
    out = []
    for j in range(n):
        t = 2 * math.pi * j / n
        r = radius(t)
        out.append((r * math.cos(t + turn), r * math.sin(t + turn), z))
    return out


def ellipse_radius(a, b, turn=0.0):
    """The polar radius of the ellipse with semi-axes a and b, its a axis at angle `turn`
    (the shape turns, its polar_points() do not: no twist against a section at turn 0)."""
    return lambda t: a * b / math.hypot(b * math.cos(t - turn), a * math.sin(t - turn))


def star_radius(harmonics, scale=1.0):
    """r(t) = scale (1 + sum a cos(k t + phi)) for harmonics [(k, a, phi), ...]."""
    return lambda t: scale * (1.0 + sum(a * math.cos(k * t + phi) for k, a, phi in harmonics))


def spline_wire(points):
    """A wire of one closed (periodic) OCC spline through the points."""
    occ = gmsh.model.occ
    tags = [occ.addPoint(*p) for p in points]
    return occ.addWire([occ.addSpline(tags + [tags[0]])])


def circle_wire(cx, cy, z, r):
    """A wire of one OCC circle in the plane z, starting at angle 0 like polar_points()."""
    occ = gmsh.model.occ
    return occ.addWire([occ.addCircle(cx, cy, z, r)])


def loft(wires):
    """OCC ThruSections (smooth, solid) through the wires; returns the volume's tag."""
    out = gmsh.model.occ.addThruSections(wires, makeSolid=True, makeRuled=False)
    volumes = [t for d, t in out if d == 3]
    if len(volumes) != 1:
        raise Rejected("loft gave %d volumes" % len(volumes))
    return volumes[0]


def points_per_section(lobes):
    """Spline points per closed section: 12 per lobe of the largest harmonic, at least 48."""
    return max(48, 12 * max(lobes))


def uniform_angle(rng, low_deg, high_deg):
    """A random angle in radians with a random sign, its magnitude uniform in [low, high] deg."""
    return math.radians(rng.uniform(low_deg, high_deg)) * rng.choice((-1, 1))


def section_heights(rng, count, length):
    """`count` section heights from 0 to `length`, the inner ones jittered by up to 1/4 of the
    spacing."""
    step = length / (count - 1)
    return [0.0] + [step * (i + rng.uniform(-0.25, 0.25)) for i in range(1, count - 1)] + [length]


# --------------------------------------------------------------------------
# the kinds: each draws its parameters from rng, builds the solid in the current model at the
# nominal radius 1 along the z axis (before the placement) and returns (volume tag, parameters,
# shape) where shape says how to check it and where its caps are
# --------------------------------------------------------------------------

def star_loft(rng):
    """ThruSections through 3-5 star-shaped closed splines along z, length 1-3, each section
    r(t) = 1 + a1 cos(n t + phi1) [+ a2 cos(k2 t + phi2)] with n in 3-7, |a1| + |a2| <= 0.25, the
    sections turned in proportion to their height by a total twist of 0-160 degrees."""
    count = rng.randint(3, 5)
    length = rng.uniform(1.0, 3.0)
    lobes = rng.randint(3, 7)
    twist = uniform_angle(rng, 0.0, 160.0)
    second = rng.randint(2, 7) if rng.random() < 0.5 else None
    heights = section_heights(rng, count, length)
    sections = []
    for z in heights:
        total = rng.uniform(0.0, 0.25)
        share = rng.uniform(0.5, 1.0) if second else 1.0
        harmonics = [(lobes, total * share * rng.choice((-1, 1)), rng.uniform(0, 2 * math.pi))]
        if second:
            harmonics.append((second, total * (1 - share) * rng.choice((-1, 1)), rng.uniform(0, 2 * math.pi)))
        sections.append(dict(z=z, turn=twist * z / length, harmonics=harmonics))
    n = points_per_section([lobes, second or 0])
    wires = [spline_wire(polar_points(star_radius(s["harmonics"]), s["z"], s["turn"], n)) for s in sections]
    params = dict(sections=count, length=length, lobes=lobes, second_harmonic=second,
                  twist_deg=math.degrees(twist), section_data=sections, spline_points=n)
    return loft(wires), params, dict(axis_length=length, loops=1)


def ellipse_loft(rng):
    """ThruSections through 3-5 ellipses (closed splines through 64 points) along z, length
    1-3: the aspect a/b goes log-linearly (each inner section jittered by up to 15 %) from
    1-2.5 to 1/2.5-1, the area stays within 15 % of pi, the sections turn in proportion to
    their height by up to 90 degrees; with an odd count, half of the cases have a circle in
    the middle."""
    count = rng.randint(3, 5)
    length = rng.uniform(1.0, 3.0)
    start, end = rng.uniform(1.0, 2.5), 1.0 / rng.uniform(1.0, 2.5)
    turn = uniform_angle(rng, 0.0, 90.0)
    middle_circle = count % 2 == 1 and rng.random() < 0.5
    heights = section_heights(rng, count, length)
    sections = []
    for i, z in enumerate(heights):
        t = z / length
        aspect = start ** (1 - t) * end ** t
        if 0 < i < count - 1:
            aspect *= math.exp(rng.uniform(-0.15, 0.15))
        if middle_circle and i == count // 2:
            aspect = 1.0
        area = rng.uniform(0.85, 1.15)
        a, b = math.sqrt(area * aspect), math.sqrt(area / aspect)
        sections.append(dict(z=z, a=a, b=b, turn=turn * t))
    wires = [spline_wire(polar_points(ellipse_radius(s["a"], s["b"]), s["z"], s["turn"], 64)) for s in sections]
    params = dict(sections=count, length=length, aspect_start=start, aspect_end=end, turn_deg=math.degrees(turn),
                  middle_circle=middle_circle, section_data=sections)
    return loft(wires), params, dict(axis_length=length, loops=1)


def convex_to_concave(rng):
    """ThruSections from a circle, or an ellipse of aspect up to 1.5 turned at random, at z = 0
    to a star r(t) = s (1 + a cos(n t + phi)) at z = length (1-3), n in 4-7, |a| in 0.20-0.35,
    s in 0.8-1.25."""
    length = rng.uniform(1.0, 3.0)
    aspect = 1.0 if rng.random() < 0.5 else rng.uniform(1.0, 1.5)
    source_turn = rng.uniform(0, math.pi)
    lobes = rng.randint(4, 7)
    amplitude = rng.uniform(0.20, 0.35) * rng.choice((-1, 1))
    phase = rng.uniform(0, 2 * math.pi)
    scale = rng.uniform(0.8, 1.25)
    n = points_per_section([lobes])
    if aspect == 1.0:
        source = circle_wire(0, 0, 0, 1.0)
    else:
        a, b = math.sqrt(aspect), 1 / math.sqrt(aspect)
        source = spline_wire(polar_points(ellipse_radius(a, b, source_turn), 0.0, 0.0, n))
    target = spline_wire(polar_points(star_radius([(lobes, amplitude, phase)], scale), length, 0.0, n))
    params = dict(length=length, source_aspect=aspect, source_turn_deg=math.degrees(source_turn), lobes=lobes,
                  amplitude=amplitude, phase=phase, target_scale=scale, spline_points=n)
    return loft([source, target]), params, dict(axis_length=length, loops=1)


def moving_hole(rng):
    """An outer loft (circle, or ellipse of aspect up to 1.3, through 3 sections whose size
    changes by up to 10 %) minus an inner loft through 3 circles: radius 0.2-0.4 at z = 0, changed
    by up to 25 % at the top, the centre going from up to 0.3 on one side of the axis to up to
    0.3 on the other along a random direction, the middle section off that line by up to 0.1.
    The hole keeps at least 0.1 of wall at each section (otherwise the draw is rejected)."""
    length = rng.uniform(1.0, 3.0)
    aspect = 1.0 if rng.random() < 0.5 else rng.uniform(1.0, 1.3)
    outer_turn = rng.uniform(0, math.pi)
    r0 = rng.uniform(0.2, 0.4)
    r1 = r0 * (1 + rng.uniform(-0.25, 0.25))
    direction = rng.uniform(0, 2 * math.pi)
    e0, e1 = rng.uniform(0.0, 0.3), rng.uniform(0.0, 0.3)
    wiggle = rng.uniform(-0.1, 0.1)
    u = (math.cos(direction), math.sin(direction))
    w = (-u[1], u[0])
    outer, inner, sections = [], [], []
    for i, t in enumerate((0.0, 0.5, 1.0)):
        z = t * length
        size = rng.uniform(0.9, 1.1)
        a, b = size * math.sqrt(aspect), size / math.sqrt(aspect)
        offset = -e0 + (e0 + e1) * t
        cx = offset * u[0] + (wiggle * w[0] if i == 1 else 0.0)
        cy = offset * u[1] + (wiggle * w[1] if i == 1 else 0.0)
        r = r0 + (r1 - r0) * t
        if math.hypot(cx, cy) + r > min(a, b) - 0.1:
            raise Rejected("hole closer than 0.1 to the outer wall at z = %.3g" % z)
        sections.append(dict(z=z, a=a, b=b, hole_centre=(cx, cy), hole_radius=r))
        outer.append(circle_wire(0, 0, z, a) if aspect == 1.0 else
                     spline_wire(polar_points(ellipse_radius(a, b, outer_turn), z, 0.0, 64)))
        inner.append(circle_wire(cx, cy, z, r))
    outer_volume, inner_volume = loft(outer), loft(inner)
    out, _ = gmsh.model.occ.cut([(3, outer_volume)], [(3, inner_volume)])
    volumes = [t for d, t in out if d == 3]
    if len(volumes) != 1:
        raise Rejected("cut gave %d volumes" % len(volumes))
    params = dict(length=length, outer_aspect=aspect, outer_turn_deg=math.degrees(outer_turn), hole_radius_start=r0,
                  hole_radius_end=r1, hole_direction_deg=math.degrees(direction), hole_offset_start=-e0,
                  hole_offset_end=e1, hole_middle_wiggle=wiggle, section_data=sections)
    return volumes[0], params, dict(axis_length=length, loops=2)


def helix_point(radius, pitch, t):
    """The point at angle t of the helix of that radius about z rising `pitch` per turn."""
    return (radius * math.cos(t), radius * math.sin(t), pitch * t / (2 * math.pi))


def helical_pipe(rng):
    """A disc (a circle or an ellipse of aspect up to 1.5 turned at random in its plane, as a
    closed spline through 64 points), normal at its start to the helix of radius 1 and pitch
    0.8-2.5, swept by OCC's pipe (Frenet trihedron) along a spline through 6 points per quarter
    turn of 0.25-1 turn; the tube diameter (the ellipse's geometric mean) is the bounding-box
    diagonal / (8-14)."""
    occ = gmsh.model.occ
    pitch = rng.uniform(0.8, 2.5)
    turns = rng.uniform(0.25, 1.0)
    divisor = rng.uniform(8.0, 14.0)
    aspect = 1.0 if rng.random() < 0.5 else rng.uniform(1.0, 1.5)
    section_turn = rng.uniform(0, math.pi)
    span = 2 * math.pi * turns
    samples = max(4, int(math.ceil(24 * turns)))
    path = [helix_point(1.0, pitch, span * i / samples) for i in range(samples + 1)]
    pts = np.array([helix_point(1.0, pitch, span * i / 400) for i in range(401)])
    diameter = 0.0
    for _ in range(20):  # the diagonal of the tube's box depends on the diameter: fixed point
        diagonal = float(np.linalg.norm(pts.max(0) - pts.min(0) + diameter))
        diameter = diagonal / divisor
    curvature_radius = 1.0 + (pitch / (2 * math.pi)) ** 2
    a, b = 0.5 * diameter * math.sqrt(aspect), 0.5 * diameter / math.sqrt(aspect)
    if max(a, b) > 0.5 * curvature_radius or (turns > 0.9 and 2 * max(a, b) > 0.8 * pitch):
        raise Rejected("tube too thick for the helix")
    # the section: in the plane normal to the tangent at the start, axes along the principal
    # normal (towards the axis) and the binormal, turned by section_turn
    tangent = np.array([0.0, 1.0, pitch / (2 * math.pi)])
    tangent /= np.linalg.norm(tangent)
    normal = np.array([-1.0, 0.0, 0.0])
    binormal = np.cross(tangent, normal)
    c, s = math.cos(section_turn), math.sin(section_turn)
    e1, e2 = c * normal + s * binormal, -s * normal + c * binormal
    start, radius = np.array(path[0]), ellipse_radius(a, b)
    ring = []
    for j in range(64):
        t = 2 * math.pi * j / 64
        ring.append(tuple(start + radius(t) * (math.cos(t) * e1 + math.sin(t) * e2)))
    tags = [occ.addPoint(*p) for p in ring]
    disc_wire = occ.addCurveLoop([occ.addSpline(tags + [tags[0]])])
    disc = occ.addPlaneSurface([disc_wire])
    path_tags = [occ.addPoint(*p) for p in path]
    wire = occ.addWire([occ.addSpline(path_tags)])
    out = occ.addPipe([(2, disc)], wire, "Frenet")
    volumes = [t for d, t in out if d == 3]
    if len(volumes) != 1:
        raise Rejected("pipe gave %d volumes" % len(volumes))
    params = dict(helix_radius=1.0, pitch=pitch, turns=turns, diagonal_over_diameter=divisor, tube_diameter=diameter,
                  section_aspect=aspect, section_turn_deg=math.degrees(section_turn), path_points=samples + 1)
    return volumes[0], params, dict(axis_length=None, loops=None, caps=(path[0], path[-1]))


def squircle_radius(exponent):
    """The polar radius of |x|^p + |y|^p = 1 (p = inf: the square of half-side 1)."""
    if exponent is None:
        return lambda t: 1.0 / max(abs(math.cos(t)), abs(math.sin(t)))
    return lambda t: (abs(math.cos(t)) ** exponent + abs(math.sin(t)) ** exponent) ** (-1.0 / exponent)


def square_to_round(rng):
    """ThruSections, length 1-3, from a square of half-side 1 (4 line edges; or, in half the
    cases, a superellipse |x|^p + |y|^p = 1 with p in 5-12, rounded corners, as 4 splines from
    corner to corner) to a circle of radius 0.8-1.3 split into 4 arcs at the corners'
    directions (45 + 90 k degrees), turned by 10-45 degrees in half the cases."""
    occ = gmsh.model.occ
    length = rng.uniform(1.0, 3.0)
    exponent = None if rng.random() < 0.5 else rng.uniform(5.0, 12.0)
    radius = rng.uniform(0.8, 1.3)
    twist = uniform_angle(rng, 10.0, 45.0) if rng.random() < 0.5 else 0.0
    corner_angles = [math.pi / 4 + k * math.pi / 2 for k in range(4)]
    shape = squircle_radius(exponent)
    corners = [occ.addPoint(shape(t) * math.cos(t), shape(t) * math.sin(t), 0.0) for t in corner_angles]
    edges = []
    for k in range(4):
        a, b = corners[k], corners[(k + 1) % 4]
        if exponent is None:
            edges.append(occ.addLine(a, b))
        else:
            inner = [occ.addPoint(*p) for p in (
                (shape(t) * math.cos(t), shape(t) * math.sin(t), 0.0)
                for t in (corner_angles[k] + (math.pi / 2) * j / 16 for j in range(1, 16)))]
            edges.append(occ.addSpline([a] + inner + [b]))
    square = occ.addWire(edges)
    centre = occ.addPoint(0, 0, length)
    rim = [occ.addPoint(radius * math.cos(t + twist), radius * math.sin(t + twist), length) for t in corner_angles]
    circle = occ.addWire([occ.addCircleArc(rim[k], centre, rim[(k + 1) % 4]) for k in range(4)])
    params = dict(length=length, corners="sharp" if exponent is None else "rounded", superellipse_exponent=exponent,
                  circle_radius=radius, twist_deg=math.degrees(twist))
    return loft([square, circle]), params, dict(axis_length=length, loops=1)


BUILDERS = dict(star_loft=star_loft, ellipse_loft=ellipse_loft, convex_to_concave=convex_to_concave,
                moving_hole=moving_hole, helical_pipe=helical_pipe, square_to_round=square_to_round)


# --------------------------------------------------------------------------
# placement: scale, orientation and position of the whole solid (applied to its triangulation)
# --------------------------------------------------------------------------

def draw_placement(rng):
    """A scale log-uniform in 0.5-2, a uniformly random rotation (a random unit quaternion, as
    axis and angle) and a shift of up to the scale along each axis."""
    scale = math.exp(rng.uniform(math.log(0.5), math.log(2.0)))
    q = np.array([rng.gauss(0, 1) for _ in range(4)])
    q *= np.sign(q[0]) / np.linalg.norm(q)
    angle = 2 * math.acos(min(1.0, q[0]))
    axis = q[1:] / np.linalg.norm(q[1:])
    shift = [scale * rng.uniform(-1, 1) for _ in range(3)]
    return dict(scale=scale, axis=axis.tolist(), angle_deg=math.degrees(angle), shift=shift)


def rotation_matrix(axis, angle):
    """Rodrigues' rotation matrix about the unit axis."""
    k = np.asarray(axis, float)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def place_points(points, placement):
    """The images of points (rows) of the nominal solid under the placement. It is applied to
    the triangulation rather than to the OCC shape: OCC's scaling (a general transformation)
    turns planes into trimmed BSpline surfaces."""
    R = rotation_matrix(placement["axis"], math.radians(placement["angle_deg"]))
    return placement["scale"] * np.asarray(points, float) @ R.T + np.asarray(placement["shift"])


# --------------------------------------------------------------------------
# triangulation and checks
# --------------------------------------------------------------------------

def mesh_faces(volume, h):
    """Meshes the model's volume in 2D at size h (make_solids.mesh_current_volume:
    Frontal-Delaunay, nodes merged, outward; no curvature sizing, which takes Gmsh 4.8 5-10 s on
    these lofts). Returns (V, F, the face of each triangle, the boundary faces, OCC volume)."""
    gmsh.model.mesh.clear()
    V, F, occ_volume = ms.mesh_current_volume(h, 0)
    # mesh_current_volume lists the triangles face by face in getBoundary's order
    faces = [abs(t) for _, t in gmsh.model.getBoundary([(3, volume)], oriented=False, recursive=False)]
    labels = np.concatenate([np.full(sum(len(n) // 3 for n in gmsh.model.mesh.getElements(2, f)[2]), f)
                             for f in faces])
    assert len(labels) == len(F)
    return V, F, labels, faces, occ_volume


def triangulate(volume):
    """Triangulates the volume at the bounding-box diagonal / 50, coarser or finer until it has
    3,000-30,000 triangles, then finer (within 30,000 triangles) while its volume is more than
    0.5 % off the CAD volume (thin tubes, small holes). Returns (V, F, the face of each
    triangle, mesh size, CAD volume, its quadrature error, OCC volume)."""
    box = gmsh.model.getBoundingBox(3, volume)
    h = math.dist(box[:3], box[3:]) / SIZE_OVER_DIAGONAL
    reference = None
    for _ in range(10):
        V, F, labels, faces, occ_volume = mesh_faces(volume, h)
        if len(F) > MAX_TRIANGLES and reference is None:
            h *= math.sqrt(len(F) / (0.8 * MAX_TRIANGLES))
        elif len(F) > MAX_TRIANGLES:
            raise Rejected("more than %d triangles for the volume within %g %%" % (MAX_TRIANGLES, 50 * VOLUME_TOLERANCE))
        elif len(F) < MIN_TRIANGLES:
            h *= math.sqrt(len(F) / (1.25 * MIN_TRIANGLES))
        else:
            if reference is None:
                reference = cad_volume(V, F, labels, faces)
            error = abs(ms.signed_volume(V, F) / reference[0] - 1)
            if error <= 0.5 * VOLUME_TOLERANCE:
                check_face_areas(V, F, labels, reference[2])
                return V, F, labels, h, reference[0], reference[1], occ_volume
            h *= min(0.9, max(0.4, math.sqrt(0.3 * VOLUME_TOLERANCE / error)))  # the error goes as h^2
    raise Rejected("no mesh size gives %d-%d triangles and the volume" % (MIN_TRIANGLES, MAX_TRIANGLES))


def gauss_rule(low, high, segments, order=4):
    """Composite Gauss-Legendre nodes and weights on [low, high]."""
    g, w = np.polynomial.legendre.leggauss(order)
    edges = np.linspace(low, high, segments + 1)
    half = 0.5 * (edges[1:] - edges[:-1])
    nodes = ((edges[:-1] + half)[:, None] + half[:, None] * g).ravel()
    return nodes, (half[:, None] * w).ravel()


def parametric_flux(face, origin, segments):
    """(integral of (x - origin).(S_u x S_v), integral of |S_u x S_v|) over the face's whole
    parameter rectangle (composite Gauss, 4 points per segment and direction)."""
    low, high = gmsh.model.getParametrizationBounds(2, face)
    u, wu = gauss_rule(low[0], high[0], segments[0])
    v, wv = gauss_rule(low[1], high[1], segments[1])
    U, W = np.meshgrid(u, v, indexing="ij")
    uv = np.stack([U.ravel(), W.ravel()], axis=1).ravel()
    weights = np.outer(wu, wv).ravel()
    X = np.asarray(gmsh.model.getValue(2, face, uv)).reshape(-1, 3) - origin
    D = np.asarray(gmsh.model.getDerivative(2, face, uv)).reshape(-1, 6)
    n = np.cross(D[:, :3], D[:, 3:])
    return float(np.sum(np.einsum("ij,ij->i", X, n) * weights)), float(np.sum(np.linalg.norm(n, axis=1) * weights))


def boundary_loops(face):
    """The face's boundary curves chained into closed loops: lists of (curve, +1 or -1), the
    sign saying whether the loop runs along the curve's parameter or against it. (Gmsh's
    oriented boundary does not say which loops are holes.)"""
    ends = {}
    for _, curve in gmsh.model.getBoundary([(2, face)], oriented=False, recursive=False):
        low, high = gmsh.model.getParametrizationBounds(1, abs(curve))
        ends[abs(curve)] = np.asarray(gmsh.model.getValue(1, abs(curve), [low[0], high[0]])).reshape(2, 3)
    box = gmsh.model.getBoundingBox(2, face)
    scale = math.dist(box[:3], box[3:])
    loops, unused = [], dict(ends)
    while unused:
        curve, (start, end) = unused.popitem()
        loop = [(curve, 1)]
        while np.linalg.norm(end - start) > 1e-6 * scale:
            for other, (a, b) in unused.items():
                if np.linalg.norm(a - end) <= 1e-6 * scale:
                    loop.append((other, 1))
                    end = b
                    break
                if np.linalg.norm(b - end) <= 1e-6 * scale:
                    loop.append((other, -1))
                    end = a
                    break
            else:
                raise Rejected("face %d: its boundary curves do not close" % face)
            del unused[other]
        loops.append(loop)
    return loops


def planar_face_area(face, normal, origin, segments=256):
    """The area of a planar face with holes from its boundary loops (Green: half the integral
    of ((x - origin) x x').n along each loop, composite Gauss in each curve's parameter); the
    largest loop is the outer one, the others are holes."""
    loop_areas = []
    for loop in boundary_loops(face):
        signed = 0.0
        for curve, direction in loop:
            low, high = gmsh.model.getParametrizationBounds(1, curve)
            t, w = gauss_rule(low[0], high[0], segments)
            X = np.asarray(gmsh.model.getValue(1, curve, t)).reshape(-1, 3) - origin
            D = np.asarray(gmsh.model.getDerivative(1, curve, t)).reshape(-1, 3)
            signed += direction * 0.5 * float(np.sum((np.cross(X, D) @ normal) * w))
        loop_areas.append(abs(signed))
    return 2 * max(loop_areas) - sum(loop_areas)


def cad_volume(V, F, labels, faces):
    """The solid's volume by the divergence theorem on its OCC faces (see the module's
    docstring); the outward side of each face is taken from its oriented triangles. Returns
    (volume, estimated quadrature error, area of each face), for check_face_areas()."""
    origin = 0.5 * (V.min(axis=0) + V.max(axis=0))
    area_vectors = 0.5 * np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    centroids = (V[F[:, 0]] + V[F[:, 1]] + V[F[:, 2]]) / 3.0
    total, error, areas = 0.0, 0.0, {}
    for face in faces:
        mine = labels == face
        if gmsh.model.getType(2, face) == "Plane":
            normal = area_vectors[mine].sum(axis=0)
            normal /= np.linalg.norm(normal)
            area = planar_face_area(face, normal, origin)
            total += float((V[F[mine][0, 0]] - origin) @ normal) * area / 3.0
            error += abs(area - planar_face_area(face, normal, origin, 128)) * abs(float((V[F[mine][0, 0]] - origin) @ normal)) / 3.0
        else:
            flux, area = parametric_flux(face, origin, (64, 16))
            coarse, _ = parametric_flux(face, origin, (32, 8))
            # the parameterization's side: that of the flux of the outward triangles (where
            # that is near 0, so is the face's share; a wrong side fails check_surface)
            triangulated = float(np.sum(np.einsum("ij,ij->i", centroids[mine] - origin, area_vectors[mine])))
            total += math.copysign(flux, flux * triangulated) / 3.0
            error += abs(flux - coarse) / 3.0
        areas[face] = area
    return total, error, areas


def check_face_areas(V, F, labels, areas):
    """Raises Rejected when a face's area (cad_volume's) is more than 10 % off its triangulated
    area: for a curved face, a trimmed one, whose parameter rectangle is not the face (the
    triangulation of a wrinkled star loft can miss 2-3 % of its area with the volume right)."""
    for face, area in areas.items():
        mine = F[labels == face]
        triangulated = float(np.sum(ms.triangle_areas(V, mine)))
        if abs(area - triangulated) > 0.1 * area:
            raise Rejected("face %d (%s): area %.6g, triangulated %.6g" % (face, gmsh.model.getType(2, face), area,
                                                                          triangulated))


def simple_closed_loops(loops):
    """True when the closed polygons (arrays of 2D points, last point not repeated) neither cut
    themselves nor each other."""
    segments = np.concatenate([np.stack([P, np.roll(P, -1, axis=0)], axis=1) for P in loops])
    owner = np.concatenate([np.full(len(P), i) for i, P in enumerate(loops)])
    index = np.concatenate([np.arange(len(P)) for P in loops])
    size = np.concatenate([np.full(len(P), len(P)) for P in loops])
    a, b = segments[:, 0], segments[:, 1]

    def orient(p, q, r):
        return np.sign((q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0]))

    A, B = a[:, None], b[:, None]
    C, D = a[None, :], b[None, :]
    cross = (orient(A, B, C) * orient(A, B, D) < 0) & (orient(C, D, A) * orient(C, D, B) < 0)
    same = owner[:, None] == owner[None, :]
    gap = np.abs(index[:, None] - index[None, :])
    adjacent = same & ((gap <= 1) | (gap == size[:, None] - 1))
    return not np.any(cross & ~adjacent)


def check_slices(V, F, axis_length, loops):
    """Cuts the nominal triangulation (axis z, caps at 0 and axis_length) by SLICES planes
    z = const strictly between the caps with VTK and raises Rejected unless every cut is `loops`
    simple closed curves that do not cross each other."""
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    poly = vtk.vtkPolyData()
    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(V), deep=True))
    poly.SetPoints(points)
    cells = vtk.vtkCellArray()
    cells.SetCells(len(F), numpy_to_vtkIdTypeArray(np.hstack([np.full((len(F), 1), 3), F]).astype(np.int64).ravel(), deep=True))
    poly.SetPolys(cells)
    for k in range(SLICES):
        z = axis_length * (k + 0.5) / SLICES
        plane = vtk.vtkPlane()
        plane.SetOrigin(0, 0, z)
        plane.SetNormal(0, 0, 1)
        cutter = vtk.vtkCutter()
        cutter.SetCutFunction(plane)
        cutter.SetInputData(poly)
        stripper = vtk.vtkStripper()
        stripper.SetInputConnection(cutter.GetOutputPort())
        stripper.JoinContiguousSegmentsOn()
        stripper.Update()
        out = stripper.GetOutput()
        P = np.array([out.GetPoint(i) for i in range(out.GetNumberOfPoints())])
        ids, polygons = vtk.vtkIdList(), []
        lines = out.GetLines()
        lines.InitTraversal()
        while lines.GetNextCell(ids):
            chain = [ids.GetId(i) for i in range(ids.GetNumberOfIds())]
            if len(chain) < 4 or chain[0] != chain[-1]:
                raise Rejected("slice at z = %.3g: an open curve" % z)
            polygons.append(P[chain[:-1], :2])
        if len(polygons) != loops:
            raise Rejected("slice at z = %.3g: %d curves, expected %d" % (z, len(polygons), loops))
        if not simple_closed_loops(polygons):
            raise Rejected("slice at z = %.3g: the section cuts itself" % z)


def cap_rim_angles(V, F, labels):
    """The angles (degrees) between the normals of the two triangles at each edge of the caps'
    rims (the caps: the planar faces). sweep_mesh splits faces at edges above 40 degrees by
    default: a rim with smaller angles does not separate the cap from the side."""
    caps = {f for _, f in gmsh.model.getEntities(2) if gmsh.model.getType(2, f) == "Plane"}
    N = ms.unit_normals(V, F)
    angles = [math.degrees(math.acos(max(-1.0, min(1.0, float(N[a] @ N[b])))))
              for a, b in (ts for ts in ms.undirected_edges(F).values() if len(ts) == 2)
              if labels[a] != labels[b] and (labels[a] in caps or labels[b] in caps)]
    return np.array(angles)


def check_surface(V, F, volume):
    """Raises Rejected unless the triangulation is one closed, consistently oriented,
    vertex-manifold, outward surface without degenerate triangles, its volume within 1 % of the
    CAD volume."""
    if not ms.is_closed_oriented(F):
        raise Rejected("triangulation not closed or not consistently oriented")
    if not ms.is_vertex_manifold(F, len(V)):
        raise Rejected("triangulation not vertex manifold")
    if ms.components(F, len(V)) != 1:
        raise Rejected("triangulation has several components")
    triangulated = ms.signed_volume(V, F)
    if triangulated <= 0:
        raise Rejected("triangulation not outward")
    lo, hi = ms.bbox(V)
    if ms.triangle_areas(V, F).min() <= 1e-12 * float(np.sum((hi - lo) ** 2)):
        raise Rejected("degenerate triangle")
    if abs(triangulated - volume) > VOLUME_TOLERANCE * volume:
        raise Rejected("triangulated volume %.6g vs CAD volume %.6g" % (triangulated, volume))
    return triangulated


# --------------------------------------------------------------------------
# cases
# --------------------------------------------------------------------------

_gmsh_ready = False


def ensure_gmsh():
    """Initializes Gmsh once (quiet, one thread, no configuration files: deterministic)."""
    global _gmsh_ready
    if not _gmsh_ready:
        gmsh.initialize(["sweep_mesher_3_family"], readConfigFiles=False)
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.NumThreads", 1)
        # a face Gmsh 4.8 meshes with invalid elements is otherwise remeshed 10 times, each time
        # with its boundary edges split: the mesh and the time explode (10 minutes, 2 GB)
        gmsh.option.setNumber("Mesh.MaxRetries", 1)
        _gmsh_ready = True


def kind_of(index):
    return KINDS[index % len(KINDS)]


def case_name(index):
    return "case_%04d_%s" % (index, kind_of(index))


def is_gmsh_error(error):
    """Gmsh's API raises plain Exception (OCC failures); other exception types are bugs here."""
    return type(error) is Exception


def draw_valid_solid(index, rng):
    """Draws the case's solid until it passes the checks; returns its record (without the file)
    and (V, F)."""
    kind = kind_of(index)
    retries = []
    for _ in range(MAX_DRAWS):
        gmsh.clear()
        gmsh.model.add(case_name(index))
        try:
            volume, params, shape = BUILDERS[kind](rng)
            gmsh.model.occ.synchronize()
            if len(gmsh.model.getEntities(3)) != 1:
                raise Rejected("%d volumes" % len(gmsh.model.getEntities(3)))
            V, F, labels, h, volume_cad, quadrature_error, occ_volume = triangulate(volume)
            triangulated = check_surface(V, F, volume_cad)
            if shape["axis_length"] is not None:
                check_slices(V, F, shape["axis_length"], shape["loops"])
        except Exception as error:  # noqa: BLE001 (Rejected draws and Gmsh's OCC failures)
            if not isinstance(error, Rejected) and not is_gmsh_error(error):
                raise
            retries.append(("gmsh: " if is_gmsh_error(error) else "") + str(error))
            continue
        placement = draw_placement(rng)
        cube = placement["scale"] ** 3
        rim = cap_rim_angles(V, F, labels)
        caps = shape.get("caps") or ((0.0, 0.0, 0.0), (0.0, 0.0, shape["axis_length"]))
        record = dict(index=index, kind=kind, seed=index, parameters=params, placement=placement,
                      cad_volume=cube * volume_cad, cad_volume_quadrature_error=cube * quadrature_error,
                      occ_getmass_volume=cube * occ_volume, triangulated_volume=cube * triangulated,
                      triangles=len(F), vertices=len(V), mesh_size=placement["scale"] * h, faces=len(gmsh.model.getEntities(2)),
                      cap_centres=place_points(caps, placement).tolist(),
                      cap_rim_min_angle_deg=float(rim.min()), cap_rim_share_below_40_deg=float(np.mean(rim < 40.0)),
                      retries=len(retries), retry_reasons=retries)
        return record, (place_points(V, placement), F)
    raise RuntimeError("%s: no valid solid in %d draws: %s" % (case_name(index), MAX_DRAWS, retries))


def make_case(index, out_path):
    """Writes case `index` to out_path (.off; .stl for binary STL) and returns its metadata:
    index, kind, seed, parameters, placement, cad_volume (the reference), occ_getmass_volume,
    triangulated_volume, triangles, vertices, cap_centres (the nominal cap centres placed),
    cap_rim_min_angle_deg and cap_rim_share_below_40_deg (see cap_rim_angles), retries and their
    reasons, seconds (wall) and cpu_seconds (this process, Gmsh included)."""
    ensure_gmsh()
    start, cpu_start = time.time(), time.process_time()
    record, (V, F) = draw_valid_solid(index, random.Random(index))
    if out_path.endswith(".stl"):
        ms.write_stl_binary(out_path, V, F)
    else:
        ms.write_off(out_path, V, F, comment="%s, seed %d (test/Sweep_mesher_3/checks/nonaffine_family.py)"
                     % (case_name(index), index))
    record["file"] = os.path.basename(out_path)
    record["seconds"] = time.time() - start
    record["cpu_seconds"] = time.process_time() - cpu_start
    return record


def describe_case(r):
    """One line on a written case, for make_cases()' log."""
    return "%s: %d triangles, volume %.6g (OCC getMass %+.1f %%), %d retr%s, %.2f s" % (
        r["file"], r["triangles"], r["cad_volume"], 100 * (r["occ_getmass_volume"] / r["cad_volume"] - 1),
        r["retries"], "y" if r["retries"] == 1 else "ies", r["seconds"])


def make_cases(out_dir, indices, extension=".off", log=None, family=None):
    """Writes the cases of `family` (a module with make_case, case_name and describe_case; this
    one by default) into out_dir and family.json there; returns the records."""
    family = family or sys.modules[__name__]
    os.makedirs(out_dir, exist_ok=True)
    records = []
    for index in indices:
        records.append(family.make_case(index, os.path.join(out_dir, family.case_name(index) + extension)))
        if log:
            log(family.describe_case(records[-1]))
    with open(os.path.join(out_dir, "family.json"), "w") as f:
        json.dump(records, f, indent=1)
    return records

def main(family=None):
    """The command line of a family module (this one by default)."""
    family = family or sys.modules[__name__]
    parser = argparse.ArgumentParser(description=family.__doc__.split("\n")[0])
    parser.add_argument("--out", required=True, help="output directory")
    parser.add_argument("--first", type=int, default=0, help="first case index")
    parser.add_argument("--count", type=int, default=len(family.KINDS), help="number of cases")
    parser.add_argument("--stl", action="store_true", help="write binary STL instead of OFF")
    args = parser.parse_args()
    make_cases(args.out, range(args.first, args.first + args.count), ".stl" if args.stl else ".off",
               log=lambda line: print(line, flush=True), family=family)
    return 0

if __name__ == "__main__":
    sys.exit(main())
