#!/usr/bin/python3
"""Regenerate the small test solids of Sweep_mesher_3.

Run from this folder with the system Python that has python3-gmsh:

    /usr/bin/python3 make_solids.py

Every file of this folder except this script is (re)written: the valid
solids (OFF), the same extruded disc in the other formats (STL binary and
ASCII, OBJ, PLY), the refusal inputs of the validation tests and README.md,
which records the properties the tests may rely on.  The output is
deterministic (single-threaded gmsh, fixed options, no randomness here).

Each valid solid is built with gmsh's OpenCASCADE kernel, meshed in 2D,
turned into one indexed triangle surface (nodes merged, triangles oriented
consistently outward) and checked: closed (every edge used by exactly two
triangles with opposite orientations), vertex manifold, one connected
component, positive signed volume, no degenerate triangle, and triangulated
volume within 1% of both the OCC volume and the analytic/reference volume.
"""

import collections
import math
import os
import struct
import sys

import numpy as np
import gmsh

HERE = os.path.dirname(os.path.abspath(__file__))

# Dihedral threshold (degrees between the normals of two adjacent triangles)
# used to split the surfaces into patches at sharp edges.  The patch counts
# are asserted to be the same for every threshold in CHECK_THRESHOLDS.
THRESHOLD = 35.0
CHECK_THRESHOLDS = (30.0, 35.0, 40.0)


# --------------------------------------------------------------------------
# writers
# --------------------------------------------------------------------------

def fmt(x):
    """Shortest text that reads back as exactly the same double."""
    x = float(x)
    if x == 0.0:
        return "0"          # also turns -0.0 into 0
    return repr(x)


def write_off(path, V, F, comment=None):
    with open(path, "w", newline="\n") as f:
        f.write("OFF\n")
        if comment:
            f.write("# %s\n" % comment)
        f.write("%d %d 0\n" % (len(V), len(F)))
        for p in V:
            f.write("%s %s %s\n" % (fmt(p[0]), fmt(p[1]), fmt(p[2])))
        for t in F:
            f.write("3 %d %d %d\n" % (t[0], t[1], t[2]))


def write_obj(path, V, F):
    with open(path, "w", newline="\n") as f:
        f.write("# extruded disc, radius 1, height 2 (same triangles as extruded_disc.off)\n")
        for p in V:
            f.write("v %s %s %s\n" % (fmt(p[0]), fmt(p[1]), fmt(p[2])))
        for t in F:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))


def write_ply(path, V, F):
    with open(path, "w", newline="\n") as f:
        f.write("ply\nformat ascii 1.0\n")
        f.write("comment extruded disc, radius 1, height 2 (same triangles as extruded_disc.off)\n")
        f.write("element vertex %d\n" % len(V))
        f.write("property double x\nproperty double y\nproperty double z\n")
        f.write("element face %d\n" % len(F))
        f.write("property list uchar int vertex_indices\nend_header\n")
        for p in V:
            f.write("%s %s %s\n" % (fmt(p[0]), fmt(p[1]), fmt(p[2])))
        for t in F:
            f.write("3 %d %d %d\n" % (t[0], t[1], t[2]))


def unit_normals(V, F):
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    return n / np.linalg.norm(n, axis=1)[:, None]


def write_stl_ascii(path, V, F, name="extruded_disc"):
    N = unit_normals(V, F)
    with open(path, "w", newline="\n") as f:
        f.write("solid %s\n" % name)
        for t, n in zip(F, N):
            # normals with float32 precision (they are redundant); vertices full precision
            f.write("facet normal %s %s %s\nouter loop\n" % tuple(fmt(float("%.9g" % c)) for c in n))
            for i in t:
                p = V[i]
                f.write("vertex %s %s %s\n" % (fmt(p[0]), fmt(p[1]), fmt(p[2])))
            f.write("endloop\nendfacet\n")
        f.write("endsolid %s\n" % name)


def write_stl_binary(path, V, F):
    N = unit_normals(V, F)
    header = b"Sweep_mesher_3 test solid: extruded disc r=1 h=2 (binary STL)"
    header = header + b" " * (80 - len(header))
    assert len(header) == 80 and not header.startswith(b"solid")
    with open(path, "wb") as f:
        f.write(header)
        f.write(struct.pack("<I", len(F)))
        for t, n in zip(F, N):
            vals = list(n) + list(V[t[0]]) + list(V[t[1]]) + list(V[t[2]])
            f.write(struct.pack("<12fH", *[float(v) for v in vals], 0))


# --------------------------------------------------------------------------
# mesh analysis
# --------------------------------------------------------------------------

def half_edges(F):
    """Dictionary directed edge -> list of triangle indices."""
    he = {}
    for ti, t in enumerate(F):
        for k in range(3):
            a, b = int(t[k]), int(t[(k + 1) % 3])
            he.setdefault((a, b), []).append(ti)
    return he


def undirected_edges(F):
    ue = {}
    for ti, t in enumerate(F):
        for k in range(3):
            a, b = int(t[k]), int(t[(k + 1) % 3])
            ue.setdefault((min(a, b), max(a, b)), []).append(ti)
    return ue


def is_closed_oriented(F):
    """Every undirected edge used by exactly two triangles, once in each direction."""
    he = half_edges(F)
    for (a, b), ts in he.items():
        if len(ts) != 1 or len(he.get((b, a), [])) != 1:
            return False
    return True


def is_vertex_manifold(F, nv):
    """The triangles around each vertex form a single fan (closed surface)."""
    link = [dict() for _ in range(nv)]   # v -> {next: prev-less map a->b around v}
    for t in F:
        for k in range(3):
            v, a, b = int(t[k]), int(t[(k + 1) % 3]), int(t[(k + 2) % 3])
            if a in link[v]:
                return False
            link[v][a] = b
    for v in range(nv):
        m = link[v]
        if not m:
            continue
        start = next(iter(m))
        cur, steps = start, 0
        while True:
            cur = m.get(cur)
            steps += 1
            if cur is None or steps > len(m):
                return False
            if cur == start:
                break
        if steps != len(m):
            return False
    return True


def components(F, nv):
    parent = list(range(nv))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for t in F:
        a, b, c = find(int(t[0])), find(int(t[1])), find(int(t[2]))
        parent[b] = a
        parent[find(c)] = a
    used = set(int(i) for i in F.ravel())
    return len(set(find(v) for v in used))


def signed_volume(V, F):
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    return float(np.sum(np.einsum("ij,ij->i", a, np.cross(b, c))) / 6.0)


def triangle_areas(V, F):
    return 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)


def orient_consistently(F):
    """Flip triangles so that neighbours traverse shared edges in opposite directions."""
    F = F.copy()
    ue = undirected_edges(F)
    nt = len(F)
    seen = np.zeros(nt, bool)
    for seed in range(nt):
        if seen[seed]:
            continue
        seen[seed] = True
        stack = [seed]
        while stack:
            ti = stack.pop()
            t = F[ti]
            for k in range(3):
                a, b = int(t[k]), int(t[(k + 1) % 3])
                for tj in ue[(min(a, b), max(a, b))]:
                    if tj == ti or seen[tj]:
                        continue
                    u = F[tj]
                    same = any(int(u[m]) == a and int(u[(m + 1) % 3]) == b for m in range(3))
                    if same:
                        F[tj] = u[[0, 2, 1]]
                    seen[tj] = True
                    stack.append(tj)
    return F


def patches(V, F, threshold_deg):
    """Split at edges whose dihedral (angle between normals) exceeds threshold.

    Returns (label per triangle, number of patches)."""
    N = unit_normals(V, F)
    ue = undirected_edges(F)
    cos_t = math.cos(math.radians(threshold_deg))
    adj = [[] for _ in range(len(F))]
    for ts in ue.values():
        if len(ts) == 2:
            i, j = ts
            if float(np.dot(N[i], N[j])) >= cos_t:
                adj[i].append(j)
                adj[j].append(i)
    label = -np.ones(len(F), int)
    n = 0
    for s in range(len(F)):
        if label[s] >= 0:
            continue
        label[s] = n
        stack = [s]
        while stack:
            i = stack.pop()
            for j in adj[i]:
                if label[j] < 0:
                    label[j] = n
                    stack.append(j)
        n += 1
    return label, n


def patch_boundary_loops(F, label, p):
    """Number of closed loops of edges separating patch p from other patches."""
    ue = undirected_edges(F)
    edges = []
    for (a, b), ts in ue.items():
        inside = [t for t in ts if label[t] == p]
        if len(inside) == 1:
            edges.append((a, b))
    parent = {}

    def find(x):
        parent.setdefault(x, x)
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for a, b in edges:
        parent[find(b)] = find(a)
    return len(set(find(v) for e in edges for v in e))


def planarity(V, F, label, p, diag):
    """'planar, normal (...)' or 'non-planar, ...' for the vertices of patch p
    and for the vertices of its boundary loops."""
    def fit(idx):
        P = V[sorted(idx)]
        c = P.mean(axis=0)
        _, _, vt = np.linalg.svd(P - c)
        n = vt[2]
        return n, float(np.max(np.abs((P - c) @ n)))
    tri = F[label == p]
    n, dev = fit(set(tri.ravel().tolist()))
    if dev < 1e-9 * diag:
        n = n * np.sign(n[np.argmax(np.abs(n))])
        return "planar, normal +-(%s)" % ",".join("%.6g" % (0.0 if abs(c) < 1e-12 else c) for c in n)
    ue = undirected_edges(F)
    border = set()
    for (a, b), ts in ue.items():
        if sum(1 for t in ts if label[t] == p) == 1:
            border.update((a, b))
    _, bdev = fit(border)
    return "non-planar: max distance to best-fit plane %.3g (patch) / %.3g (boundary loop)" % (dev, bdev)


def bbox(V):
    return V.min(axis=0), V.max(axis=0)


def euler_genus(F, nv):
    ne = len(undirected_edges(F))
    chi = nv - ne + len(F)
    return (2 - chi) // 2


# --------------------------------------------------------------------------
# gmsh -> indexed triangle mesh
# --------------------------------------------------------------------------

def merged_outward_surface(coords, T):
    """Indexed triangles of gmsh's nodes (rows of `coords`) as one surface: coincident nodes
    merged (within 1e-9 of the diagonal; gmsh already shares the nodes of common curves, this
    also catches duplicates along seams), unused ones dropped, round-off zeros snapped to 0,
    triangles oriented consistently and outward.  Returns (V, F)."""
    T = np.asarray(T, int)
    diag = float(np.linalg.norm(coords.max(0) - coords.min(0)))
    q = 1e-9 * diag
    key_to_new, remap, newV = {}, {}, []
    used = sorted(set(T.ravel().tolist()))
    for i in used:
        key = tuple(int(round(c / q)) for c in coords[i])
        if key not in key_to_new:
            key_to_new[key] = len(newV)
            newV.append(coords[i])
        remap[i] = key_to_new[key]
    V = np.array(newV, float)
    # OCC transformations leave round-off such as -7.8e-17 on exact zeros
    # (e.g. on the x=0 cap of the bent block): snap those to 0.
    V[np.abs(V) < 1e-12 * diag] = 0.0
    F = np.array([[remap[int(i)] for i in t] for t in T], int)
    F = orient_consistently(F)
    if signed_volume(V, F) < 0:
        F = F[:, [0, 2, 1]]
    return V, F


def mesh_current_volume(h, per_2pi, min_size=0.0):
    """Mesh the single OCC volume of the current model at size h (at least min_size where the
    curvature asks for less), return (V, F, occ_volume)."""
    gmsh.model.occ.synchronize()
    vols = gmsh.model.getEntities(3)
    assert len(vols) == 1, "expected exactly one OCC solid, got %s" % (vols,)
    occ_volume = gmsh.model.occ.getMass(3, vols[0][1])
    gmsh.option.setNumber("Mesh.MeshSizeMax", h)
    gmsh.option.setNumber("Mesh.MeshSizeMin", min_size)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", per_2pi)
    gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
    gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 1)
    gmsh.option.setNumber("Mesh.Algorithm", 6)          # Frontal-Delaunay
    gmsh.model.mesh.generate(2)

    tags, coords, _ = gmsh.model.mesh.getNodes()
    coords = np.asarray(coords, float).reshape(-1, 3)
    index_of_tag = {int(t): i for i, t in enumerate(tags)}

    surfaces = gmsh.model.getBoundary(vols, oriented=False, recursive=False)
    tris = []
    for dim, s in surfaces:
        etypes, _, enodes = gmsh.model.mesh.getElements(2, abs(s))
        for et, en in zip(etypes, enodes):
            assert et == 2, "unexpected element type %d" % et
            tris.extend(np.asarray(en, int).reshape(-1, 3).tolist())
    T = np.array([[index_of_tag[int(n)] for n in t] for t in tris], int)

    V, F = merged_outward_surface(coords, T)
    return V, F, occ_volume


# --------------------------------------------------------------------------
# the solids
# --------------------------------------------------------------------------

def build_extruded_disc():
    occ = gmsh.model.occ
    occ.addCylinder(0, 0, 0, 0, 0, 2, 1)
    return dict(h=0.2, per_2pi=32, analytic=2 * math.pi,
                analytic_text="pi*1^2*2",
                caps=[("z=0 disc", (0, 0, 0)), ("z=2 disc", (0, 0, 2))],
                expect_patches=3,
                description="straight extruded disc, radius 1, height 2, axis z")


def build_twisted_elliptic_loft():
    occ = gmsh.model.occ
    wires = []
    nsec = 4
    for k in range(nsec):
        z = 3.0 * k / (nsec - 1)
        ang = 0.5 * math.pi * k / (nsec - 1)
        c = occ.addEllipse(0, 0, z, 1.2, 0.8)
        occ.rotate([(1, c)], 0, 0, 0, 0, 0, 1, ang)
        wires.append(occ.addWire([c]))
    occ.addThruSections(wires, makeSolid=True, makeRuled=False)
    # reference: OCC volume (the intermediate sections of the BSpline loft are
    # only approximately ellipses); pi*1.2*0.8*3 is the ideal twisted prism.
    return dict(h=0.2, per_2pi=32, analytic=None,
                ideal=math.pi * 1.2 * 0.8 * 3, ideal_text="pi*1.2*0.8*3",
                caps=[("z=0 ellipse (semi-axes 1.2 along x, 0.8 along y)", (0, 0, 0)),
                      ("z=3 ellipse (same, rotated 90 deg: 1.2 along y)", (0, 0, 3))],
                expect_patches=3,
                description="smooth loft (OCC ThruSections) through 4 ellipses 1.2x0.8 at z=0,1,2,3 "
                            "rotated by 0,30,60,90 deg about z")


def build_tilted_tube():
    occ = gmsh.model.occ
    outer = occ.addCylinder(0, 0, 0, 0, 0, 4, 1.0)
    inner = occ.addCylinder(0, 0, -1, 0, 0, 6, 0.5)
    tube, _ = occ.cut([(3, outer)], [(3, inner)])
    # half space below the plane through (0,0,2.5) tilted 20 deg about x
    box = occ.addBox(-5, -5, 2.5 - 10, 10, 10, 10)
    occ.rotate([(3, box)], 0, 0, 2.5, 1, 0, 0, math.radians(20))
    occ.intersect(tube, [(3, box)])
    a = math.radians(20)
    return dict(h=0.15, per_2pi=24, analytic=math.pi * (1 - 0.25) * 2.5,
                analytic_text="pi*(1^2-0.5^2)*2.5",
                caps=[("z=0 annulus", (0, 0.75, 0)),
                      ("tilted annulus (plane through (0,0,2.5), normal (0,-sin20,cos20))",
                       (0, 0.75 * math.cos(a), 2.5 + 0.75 * math.sin(a)))],
                expect_patches=4,
                description="tube, outer R 1, coaxial hole r 0.5, z from 0 to the plane "
                            "z = 2.5 + y*tan(20 deg) (target cap tilted 20 deg about x)")


def build_thin_tube():
    occ = gmsh.model.occ
    outer = occ.addCylinder(0, 0, 0, 0, 0, 2, 1.0)
    inner = occ.addCylinder(0, 0, -1, 0, 0, 4, 0.95)
    occ.cut([(3, outer)], [(3, inner)])
    return dict(h=0.15, per_2pi=24, analytic=math.pi * (1 - 0.95 ** 2) * 2,
                analytic_text="pi*(1^2-0.95^2)*2",
                caps=[("z=0 annulus", (0, 0.975, 0)), ("z=2 annulus", (0, 0.975, 2))],
                expect_patches=4,
                description="thin-walled tube, outer R 1, coaxial hole r 0.95 (wall 0.05), z from 0 to 2")


# curved caps.  Bottom: the solid lies above a horizontal cylinder (axis
# through (0,0.25,-1.55), direction (cos20,sin20,0), radius 2) that is cut
# away: a concave trough.  Top: the solid lies inside an ellipsoid (centre
# (0.6,0,1), semi-axes 3,1.6,1.5 along x,y,z): a convex, doubly curved dome.
# Both are off the z axis and the caps' boundary loops are strongly
# non-planar; caps meet the side at more than 50 degrees everywhere.
TROUGH = dict(p=(0.0, 0.25, -1.55), phi=math.radians(20.0), rho=2.0)
DOME = dict(c=(0.6, 0.0, 1.0), abc=(3.0, 1.6, 1.5))


def curved_cap_heights(X, Y):
    t, d = TROUGH, DOME
    n1 = (-math.sin(t["phi"]), math.cos(t["phi"]))
    s = (X - t["p"][0]) * n1[0] + (Y - t["p"][1]) * n1[1]
    z_bottom = t["p"][2] + np.sqrt(t["rho"] ** 2 - s ** 2)
    (cx, cy, cz), (A, B, C) = d["c"], d["abc"]
    q = ((X - cx) / A) ** 2 + ((Y - cy) / B) ** 2
    z_top = cz + C * np.sqrt(1.0 - q)
    z_dome_low = cz - C * np.sqrt(1.0 - q)
    return z_bottom, z_top, z_dome_low


def curved_cap_reference_volume(n_r=400, n_t=720):
    """Integral over the unit disc of z_top - z_bottom (midpoint rule in polar)."""
    dr = 1.0 / n_r
    dt = 2 * math.pi / n_t
    r = (np.arange(n_r) + 0.5) * dr
    t = (np.arange(n_t) + 0.5) * dt
    R, Tt = np.meshgrid(r, t, indexing="ij")
    zb, zt, zl = curved_cap_heights(R * np.cos(Tt), R * np.sin(Tt))
    # the dome's lower half must lie inside the cut-away trough cylinder
    assert np.all(zl < zb - 0.05) and np.all(zt > zb + 1.0)
    return float(np.sum((zt - zb) * R) * dr * dt)


def build_curved_cap_cylinder():
    occ = gmsh.model.occ
    t, d = TROUGH, DOME
    cyl = occ.addCylinder(0, 0, -3, 0, 0, 9, 1.0)
    sph = occ.addSphere(*d["c"], 1.0)
    occ.dilate([(3, sph)], *d["c"], *d["abc"])
    body, _ = occ.intersect([(3, cyl)], [(3, sph)])
    u = (math.cos(t["phi"]), math.sin(t["phi"]), 0.0)
    L = 6.0
    trough = occ.addCylinder(t["p"][0] - L * u[0], t["p"][1] - L * u[1], t["p"][2],
                             2 * L * u[0], 2 * L * u[1], 0.0, t["rho"])
    occ.cut(body, [(3, trough)])
    th = np.linspace(0, 2 * math.pi, 3600, endpoint=False)
    zb, zt, _ = curved_cap_heights(np.cos(th), np.sin(th))
    return dict(h=0.15, per_2pi=32, analytic=curved_cap_reference_volume(),
                analytic_text="integral over the unit disc of z_top-z_bottom (fine quadrature)",
                caps=[("bottom: concave trough (cylinder surface), boundary loop z in [%.3f,%.3f]"
                       % (zb.min(), zb.max()), (0, 0.25 * math.cos(t["phi"]), t["p"][2] + t["rho"])),
                      ("top: convex ellipsoid dome, boundary loop z in [%.3f,%.3f]"
                       % (zt.min(), zt.max()), (0, 0, float(curved_cap_heights(0.0, 0.0)[1])))],
                expect_patches=3,
                description="cylinder R 1 (axis z) between two curved caps with non-planar "
                            "boundary loops: bottom = above the cut-away cylinder r 2, axis through "
                            "(0,0.25,-1.55) along (cos20,sin20,0) (concave trough); top = inside the "
                            "ellipsoid centre (0.6,0,1), semi-axes 3,1.6,1.5 (convex dome)")


BENT = dict(x0=0.5, width=2.0, height=1.2, holes=(1.0, 2.0), r_hole=0.3)


def build_bent_block_two_holes(h=0.3, per_2pi=20):
    occ = gmsh.model.occ
    b = BENT
    zc = 0.5 * b["height"]
    rect = occ.addRectangle(b["x0"], 0, 0, b["width"], b["height"])
    disks = [(2, occ.addDisk(x, zc, 0, b["r_hole"], b["r_hole"])) for x in b["holes"]]
    prof, _ = occ.cut([(2, rect)], disks)
    assert len(prof) == 1
    occ.rotate(prof, 0, 0, 0, 1, 0, 0, math.pi / 2)     # profile into the xz plane
    occ.revolve(prof, 0, 0, 0, 0, 0, 1, math.pi / 2)
    area = b["width"] * b["height"] - len(b["holes"]) * math.pi * b["r_hole"] ** 2
    # centroid of the profile (rectangle minus the disks), for Pappus
    xr = b["x0"] + 0.5 * b["width"]
    xbar = (b["width"] * b["height"] * xr
            - sum(math.pi * b["r_hole"] ** 2 * x for x in b["holes"])) / area
    x1 = b["x0"] + b["width"]
    zcap = zc + 0.5 * (b["r_hole"] + zc)     # between the holes' tops and the top face
    return dict(h=h, per_2pi=per_2pi, analytic=area * xbar * math.pi / 2,
                analytic_text="Pappus: area %.6g * centroid radius %.6g * pi/2" % (area, xbar),
                caps=[("y=0 profile (x in [%g,%g], z in [0,%g])" % (b["x0"], x1, b["height"]),
                       (xr, 0, zcap)),
                      ("x=0 profile (same rotated 90 deg about z: y in [%g,%g])" % (b["x0"], x1),
                       (0, xr, zcap))],
                expect_patches=8,
                description="rectangular block profile x in [%g,%g], z in [0,%g] with two through "
                            "holes r %g at (x,z)=%s, revolved 90 deg about the z axis from the y=0 "
                            "half plane to the x=0 half plane"
                            % (b["x0"], x1, b["height"], b["r_hole"],
                               ",".join("(%g,%g)" % (x, zc) for x in b["holes"])))


GEAR = dict(n=12, r_root=1.0, r_tip=1.25, a_root=math.radians(9.0), a_tip=math.radians(5.0),
            r_hole=0.4, height=1.5)


def gear_profile_area():
    g = GEAR
    pitch = 2 * math.pi / g["n"]
    area = 0.0

    def seg(p, q):
        return 0.5 * (p[0] * q[1] - q[0] * p[1])

    def pol(r, a):
        return (r * math.cos(a), r * math.sin(a))

    for k in range(g["n"]):
        c = k * pitch
        p0, p1 = pol(g["r_root"], c - g["a_root"]), pol(g["r_tip"], c - g["a_tip"])
        p2, p3 = pol(g["r_tip"], c + g["a_tip"]), pol(g["r_root"], c + g["a_root"])
        area += seg(p0, p1) + 0.5 * g["r_tip"] ** 2 * (2 * g["a_tip"]) + seg(p2, p3)
        area += 0.5 * g["r_root"] ** 2 * (pitch - 2 * g["a_root"])
    return area - math.pi * g["r_hole"] ** 2


def build_toothed_prism():
    occ = gmsh.model.occ
    g = GEAR
    pitch = 2 * math.pi / g["n"]
    centre = occ.addPoint(0, 0, 0)

    def pt(r, a):
        return occ.addPoint(r * math.cos(a), r * math.sin(a), 0)

    pts = []
    for k in range(g["n"]):
        c = k * pitch
        pts.append((pt(g["r_root"], c - g["a_root"]), pt(g["r_tip"], c - g["a_tip"]),
                    pt(g["r_tip"], c + g["a_tip"]), pt(g["r_root"], c + g["a_root"])))
    curves = []
    for k in range(g["n"]):
        p0, p1, p2, p3 = pts[k]
        q0 = pts[(k + 1) % g["n"]][0]
        curves.append(occ.addLine(p0, p1))
        curves.append(occ.addCircleArc(p1, centre, p2))
        curves.append(occ.addLine(p2, p3))
        curves.append(occ.addCircleArc(p3, centre, q0))
    outer = occ.addCurveLoop(curves)
    hole = occ.addCircle(0, 0, 0, g["r_hole"])
    hole_loop = occ.addCurveLoop([hole])
    surf = occ.addPlaneSurface([outer, hole_loop])
    occ.extrude([(2, surf)], 0, 0, g["height"])
    occ.remove([(0, centre)])
    return dict(h=0.22, per_2pi=20, analytic=gear_profile_area() * g["height"],
                analytic_text="profile area (exact arcs+segments) * 1.5",
                caps=[("z=0 toothed profile with hole", (1.1, 0, 0)),
                      ("z=1.5 toothed profile with hole", (1.1, 0, 1.5))],
                expect_patches=51,
                description="prism, 12-tooth gear profile (root arcs r 1, tip arcs r 1.25, "
                            "straight flanks; tooth from +-9 deg at the root to +-5 deg at the tip) "
                            "with central hole r 0.4, extruded straight to z=1.5")


def build_l_shaped_prism():
    occ = gmsh.model.occ
    xy = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
    p = [occ.addPoint(x, y, 0) for x, y in xy]
    lines = [occ.addLine(p[i], p[(i + 1) % len(p)]) for i in range(len(p))]
    s = occ.addPlaneSurface([occ.addCurveLoop(lines)])
    occ.extrude([(2, s)], 0, 0, 1.0)
    return dict(h=0.2, per_2pi=0, analytic=3.0, analytic_text="3 unit squares * 1",
                caps=[("z=0 L hexagon", (0.5, 0.5, 0)), ("z=1 L hexagon", (0.5, 0.5, 1))],
                expect_patches=8,
                description="L-shaped prism: L hexagon (0,0),(2,0),(2,1),(1,1),(1,2),(0,2) "
                            "extruded to z=1 (one reflex edge; only the L faces can be caps)")


def build_sphere():
    gmsh.model.occ.addSphere(0, 0, 0, 1.0)
    return dict(h=0.12, per_2pi=48, analytic=4.0 / 3.0 * math.pi, analytic_text="4/3*pi",
                caps=None, expect_patches=1,
                description="unit sphere: closed and valid but NOT sweepable (no sharp edge, no caps)")


VALID = [
    ("extruded_disc", build_extruded_disc),
    ("twisted_elliptic_loft", build_twisted_elliptic_loft),
    ("tilted_tube", build_tilted_tube),
    ("thin_tube", build_thin_tube),
    ("curved_cap_cylinder", build_curved_cap_cylinder),
    ("bent_block_two_holes", build_bent_block_two_holes),
    ("toothed_prism", build_toothed_prism),
    ("l_shaped_prism", build_l_shaped_prism),
    ("sphere", build_sphere),
]


def nearest_patch(V, F, label, point):
    c = (V[F[:, 0]] + V[F[:, 1]] + V[F[:, 2]]) / 3.0
    i = int(np.argmin(np.linalg.norm(c - np.asarray(point, float), axis=1)))
    return int(label[i])


def check_and_describe(name, V, F, info, occ_volume):
    nv, nt = len(V), len(F)
    assert is_closed_oriented(F), name + ": not closed / not consistently oriented"
    assert is_vertex_manifold(F, nv), name + ": not vertex manifold"
    assert components(F, nv) == 1, name + ": not one connected component"
    assert len(set(F.ravel().tolist())) == nv, name + ": unused vertices"
    vol = signed_volume(V, F)
    assert vol > 0, name + ": not outward oriented"
    lo, hi = bbox(V)
    d2 = float(np.sum((hi - lo) ** 2))
    areas = triangle_areas(V, F)
    assert areas.min() > 1e-12 * d2, name + ": degenerate triangle"
    assert abs(vol - occ_volume) <= 0.01 * occ_volume, \
        "%s: triangulated volume %g vs OCC %g" % (name, vol, occ_volume)
    ref = info["analytic"] if info["analytic"] is not None else occ_volume
    assert abs(vol - ref) <= 0.01 * ref, "%s: volume %g vs reference %g" % (name, vol, ref)
    if info["analytic"] is not None:
        assert abs(occ_volume - info["analytic"]) <= 1e-3 * info["analytic"], \
            "%s: OCC volume %g vs analytic %g" % (name, occ_volume, info["analytic"])
    counts = {}
    for th in CHECK_THRESHOLDS:
        _, counts[th] = patches(V, F, th)
    assert len(set(counts.values())) == 1, "%s: patch count depends on threshold: %s" % (name, counts)
    label, npatch = patches(V, F, THRESHOLD)
    assert npatch == info["expect_patches"], \
        "%s: %d patches, expected %d" % (name, npatch, info["expect_patches"])
    caps = []
    if info["caps"]:
        for text, point in info["caps"]:
            p = nearest_patch(V, F, label, point)
            caps.append((text, p, int(np.sum(label == p)), patch_boundary_loops(F, label, p),
                         planarity(V, F, label, p, diag=math.sqrt(d2))))
        assert caps[0][1] != caps[1][1], name + ": both caps in one patch"
    side_loops = sorted(patch_boundary_loops(F, label, p) for p in range(npatch)
                        if not any(p == c[1] for c in caps))
    return dict(nv=nv, nt=nt, vol=vol, occ=occ_volume, lo=lo, hi=hi, npatch=npatch,
                caps=caps, genus=euler_genus(F, nv), side_loops=side_loops,
                min_area=float(areas.min()), max_edge_dihedral=None)


# --------------------------------------------------------------------------
# refusal inputs (hand-made)
# --------------------------------------------------------------------------

def cube(x0=0.0, y0=0.0, z0=0.0, s=1.0):
    """Outward-oriented 12-triangle cube."""
    V = np.array([[x0 + s * i, y0 + s * j, z0 + s * k]
                  for k in (0, 1) for j in (0, 1) for i in (0, 1)], float)
    # vertex index = i + 2j + 4k
    quads = [(0, 2, 3, 1),   # z=0 (normal -z)
             (4, 5, 7, 6),   # z=1
             (0, 1, 5, 4),   # y=0
             (2, 6, 7, 3),   # y=1
             (0, 4, 6, 2),   # x=0
             (1, 3, 7, 5)]   # x=1
    F = []
    for a, b, c, d in quads:
        F += [(a, b, c), (a, c, d)]
    return V, np.array(F, int)


def merge_meshes(parts):
    Vs, Fs, off = [], [], 0
    for V, F in parts:
        Vs.append(V)
        Fs.append(F + off)
        off += len(V)
    return np.vstack(Vs), np.vstack(Fs)


def weld(V, F):
    key_to_new, remap, newV = {}, {}, []
    for i, p in enumerate(V):
        key = tuple(round(float(c), 12) for c in p)
        if key not in key_to_new:
            key_to_new[key] = len(newV)
            newV.append(p)
        remap[i] = key_to_new[key]
    return np.array(newV, float), np.array([[remap[int(i)] for i in t] for t in F], int)


def make_refusals():
    out = {}
    V, F = cube()
    assert is_closed_oriented(F) and signed_volume(V, F) > 0

    # open box: the two triangles of the z=1 face removed -> 4 border edges
    Fo = F[[0, 1] + list(range(4, 12))]
    assert not is_closed_oriented(Fo)
    out["open_box"] = (V, Fo, "unit cube without its z=1 face: 10 triangles, 4 border edges "
                              "(one boundary loop); must be refused as not closed")

    # non-manifold edge: unit cubes [0,1]^3 and [1,2]x[1,2]x[0,1] sharing the
    # edge x=1,y=1 (both endpoints welded)
    Vn, Fn = weld(*merge_meshes([cube(), cube(1, 1, 0)]))
    ue = undirected_edges(Fn)
    assert len(Vn) == 14 and max(len(t) for t in ue.values()) == 4
    out["nonmanifold_edge"] = (Vn, Fn, "cubes [0,1]^3 and [1,2]x[1,2]x[0,1] welded along the edge "
                                       "x=1,y=1: that edge is used by 4 triangles")

    # two components
    Vt, Ft = merge_meshes([cube(), cube(3, 0, 0)])
    assert is_closed_oriented(Ft) and components(Ft, len(Vt)) == 2
    out["two_components"] = (Vt, Ft, "disjoint closed unit cubes at x=0 and x=3: two components")

    # self-intersecting: vertex (1,1,1) pushed to (0.5,0.5,-0.5), through the
    # z=0 face; still closed, oriented, connected and manifold
    Vs = V.copy()
    Vs[7] = (0.5, 0.5, -0.5)
    assert is_closed_oriented(F) and components(F, 8) == 1
    out["self_intersecting"] = (Vs, F.copy(), "unit cube with vertex (1,1,1) moved to (0.5,0.5,-0.5): "
                                              "closed, connected, manifold, but its triangles at "
                                              "that vertex pierce the z=0 face")

    # degenerate face: split edge (a,b) of the cube at its midpoint m on one
    # side only and close the slit with the zero-area triangle (a,b,m)
    Vd = np.vstack([V, [[0.5, 0.0, 0.0]]])       # midpoint of edge 0-1
    m = 8
    Fd = [tuple(t) for t in F.tolist()]
    he = half_edges(F)
    t1 = he[(0, 1)][0]            # triangle using 0->1
    a, b = 0, 1
    tri = Fd[t1]
    k = tri.index(a)
    c = tri[(k + 2) % 3]
    assert tri[(k + 1) % 3] == b
    Fd[t1] = (a, m, c)
    Fd.append((m, b, c))
    Fd.append((a, b, m))          # zero area, matches b->a of the other triangle
    Fd = np.array(Fd, int)
    assert is_closed_oriented(Fd) and is_vertex_manifold(Fd, len(Vd))
    assert abs(signed_volume(Vd, Fd) - 1.0) < 1e-15
    assert triangle_areas(Vd, Fd).min() == 0.0
    out["degenerate_face"] = (Vd, Fd, "closed oriented unit cube in which the edge (0,0,0)-(1,0,0) is "
                                      "split at (0.5,0,0) on one side; the zero-area triangle "
                                      "(0,0,0),(1,0,0),(0.5,0,0) closes the slit")

    # inward box
    Fi = F[:, [0, 2, 1]]
    assert signed_volume(V, Fi) < 0
    out["inward_box"] = (V, Fi, "unit cube with every triangle reversed: signed volume -1")
    return out


def write_nan(path):
    V, F = cube()
    with open(path, "w", newline="\n") as f:
        f.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        for i, p in enumerate(V):
            xs = [fmt(c) for c in p]
            if i == 7:
                xs[2] = "nan"
            f.write(" ".join(xs) + "\n")
        for t in F:
            f.write("3 %d %d %d\n" % tuple(t))


def write_empty(path):
    with open(path, "w", newline="\n") as f:
        f.write("OFF\n0 0 0\n")


def write_garbage(path):
    with open(path, "w", newline="\n") as f:
        f.write("This is not a mesh.\n"
                "It is plain text that was given an .off extension:\n"
                "lorem ipsum 1 2 3 ; { } <> #\n"
                "OFFSET 12 apples, 3 pears\n")


# --------------------------------------------------------------------------
# main
# --------------------------------------------------------------------------

def g6(x):
    return "%.6g" % x


def bbox_text(lo, hi):
    return "[%s,%s]x[%s,%s]x[%s,%s]" % tuple(g6(v) for pair in zip(lo, hi) for v in pair)


def main():
    os.chdir(HERE)
    gmsh.initialize(["make_solids"], readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    lines = []
    disc = None
    try:
        for name, build in VALID:
            gmsh.clear()
            gmsh.model.add(name)
            info = build()
            V, F, occ_volume = mesh_current_volume(info["h"], info["per_2pi"])
            d = check_and_describe(name, V, F, info, occ_volume)
            fn = name + ".off"
            write_off(fn, V, F)
            size = os.path.getsize(fn)
            assert size < 300 * 1024, "%s is %d bytes" % (fn, size)
            if name == "extruded_disc":
                disc = (V, F)
            d["size"] = size
            lines.append((fn, name, info, d))
            print("%-26s %5d triangles %5d vertices  vol %.6f (OCC %.6f, ref %s)  patches %d  genus %d  %d bytes"
                  % (fn, d["nt"], d["nv"], d["vol"], d["occ"],
                     g6(info["analytic"]) if info["analytic"] is not None else "OCC",
                     d["npatch"], d["genus"], size))
    finally:
        gmsh.finalize()

    # other formats of the extruded disc
    V, F = disc
    write_stl_binary("extruded_disc_binary.stl", V, F)
    write_stl_ascii("extruded_disc_ascii.stl", V, F)
    write_obj("extruded_disc.obj", V, F)
    write_ply("extruded_disc.ply", V, F)
    for fn in ("extruded_disc_binary.stl", "extruded_disc_ascii.stl", "extruded_disc.obj",
               "extruded_disc.ply"):
        assert os.path.getsize(fn) < 300 * 1024, fn
    assert os.path.getsize("extruded_disc_binary.stl") == 84 + 50 * len(F)

    refusals = make_refusals()
    for name, (Vr, Fr, _) in refusals.items():
        write_off(name + ".off", Vr, Fr)
    write_nan("nan_coordinate.off")
    write_empty("empty.off")
    write_garbage("garbage.off")

    write_readme(lines, disc, refusals)
    print("wrote README.md")


def write_readme(lines, disc, refusals):
    V, F = disc
    out = []
    out.append("# Test solids of Sweep_mesher_3\n\n")
    out.append("Generated by `make_solids.py` (run `/usr/bin/python3 make_solids.py` in this folder; "
               "needs python3-gmsh and numpy; deterministic; rewrites every file here, this README "
               "included).  Valid solids are gmsh OpenCASCADE models meshed with gmsh 2D "
               "(Frontal-Delaunay), nodes merged, triangles oriented outward, written as ASCII OFF "
               "with shortest round-trip (full double precision) coordinates.  The script asserts for "
               "each valid solid: closed (every edge in exactly two triangles, opposite orientations), "
               "vertex manifold, one component, signed volume > 0, every triangle area > "
               "1e-12*bbox_diagonal^2, triangulated volume within 1% of the OCC volume "
               "(`gmsh.model.occ.getMass`) and of the analytic/reference volume.\n\n")
    out.append("Patches = connected sets of triangles after splitting at edges whose dihedral "
               "(angle between the two triangle normals) exceeds %g deg; the count is asserted "
               "to be identical at %s deg.  'Loops' = number of closed boundary loops of a patch.  "
               "Linking faces = patches other than the two caps.  Genus from Euler's formula.\n\n"
               % (THRESHOLD, ", ".join(g6(t) for t in CHECK_THRESHOLDS)))
    out.append("## Valid solids\n\n")
    for fn, name, info, d in lines:
        ref = ("analytic %s = %.9g" % (info["analytic_text"], info["analytic"])
               if info["analytic"] is not None else
               "reference = OCC volume (ideal %s = %.6g)" % (info["ideal_text"], info["ideal"]))
        if d["caps"]:
            caps = "caps: " + " and ".join("%s (%d triangles, %d loop%s, %s)"
                                           % (t, n, l, "" if l == 1 else "s", pl)
                                           for t, _, n, l, pl in d["caps"])
            nl = d["npatch"] - 2
            hist = sorted(collections.Counter(d["side_loops"]).items())
            link = "%d linking face%s (%s)" % (nl, "" if nl == 1 else "s",
                                                ", ".join("%d with %d loop%s" % (n, l, "" if l == 1 else "s")
                                                          for l, n in hist))
        else:
            caps = "caps: none (not sweepable)"
            link = "0 sharp edges"
        out.append("- `%s`: %s. %d triangles, %d vertices; closed, 1 component, genus %d; "
                   "%d patch%s; %s; %s; volume: triangulated %.9g, OCC %.9g, %s; bbox %s; %d bytes.\n"
                   % (fn, info["description"], d["nt"], d["nv"], d["genus"], d["npatch"], "" if d["npatch"] == 1 else "es", caps, link,
                      d["vol"], d["occ"], ref, bbox_text(d["lo"], d["hi"]), d["size"]))
    out.append("\n## The extruded disc in the other formats\n\n")
    out.append("Same %d triangles / %d vertices, same outward orientation and vertex order as "
               "`extruded_disc.off`.\n\n" % (len(F), len(V)))
    out.append("- `extruded_disc_binary.stl`: binary STL (80-byte header not starting with `solid`, "
               "%d facets, float32 coordinates, unit normals; %d bytes); vertices are not indexed, a "
               "reader must merge equal points (gives %d vertices).\n"
               % (len(F), 84 + 50 * len(F), len(V)))
    out.append("- `extruded_disc_ascii.stl`: ASCII STL (`solid extruded_disc`), %d facets, full "
               "double precision coordinates, unit normals; merge equal points to get %d vertices.\n"
               % (len(F), len(V)))
    out.append("- `extruded_disc.obj`: Wavefront OBJ, `v`/`f` lines only (1-based), %d vertices, "
               "%d triangles.\n" % (len(V), len(F)))
    out.append("- `extruded_disc.ply`: ASCII PLY 1.0, vertex x,y,z as double, face "
               "`list uchar int vertex_indices`; %d vertices, %d triangles.\n" % (len(V), len(F)))
    out.append("\n## Refusal inputs (must be rejected by the validation)\n\n")
    for name, (Vr, Fr, text) in refusals.items():
        out.append("- `%s.off`: %s. %d vertices, %d triangles.\n" % (name, text, len(Vr), len(Fr)))
    out.append("- `nan_coordinate.off`: the outward unit cube (8 vertices, 12 triangles) with the z "
               "coordinate of vertex 7 written as `nan`.\n")
    out.append("- `empty.off`: valid header `OFF` / `0 0 0`, no vertex, no face.\n")
    out.append("- `garbage.off`: plain text, not an OFF file (first line is not `OFF`).\n")
    out.append("\n`sphere.off` (above) is a valid closed solid that must be refused as not "
               "sweepable: one smooth patch, no cap candidates.\n")
    with open("README.md", "w", newline="\n") as f:
        f.write("".join(out))


if __name__ == "__main__":
    sys.exit(main())
