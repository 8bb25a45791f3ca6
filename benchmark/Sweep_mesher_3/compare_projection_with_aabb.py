#!/usr/bin/python3
# Copyright (c) 2026 Sweep_mesher_3 contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The target cap step: the paper's parametric projection against the orthogonal projection.

    /usr/bin/python3 benchmark/Sweep_mesher_3/compare_projection_with_aabb.py [--build-dir DIR] [--no-build]
                     [--min-time S] [--samples K]

For each case (the paper's examples of examples/Sweep_mesher_3/data/paper/examples.json with
their sweep_mesh arguments when that file exists, else the solids of that folder with the
default options, then the bundled test solids with the default options), `projection_tool`
sweeps the solid and places the target cap's interior nodes twice:

(a) paper, section 2.2: psi_0 fitted on the boundary parameters (eq. 4-14), phi_T(psi_0(u)) for
    every interior node (eq. 15), phi_T being the target cap's triangle patch parameterization;
(b) classical: the least-squares affine map of the source cap loop to the target cap loop in 3D
    (eq. 24-26, Knupp's coordinates, the similarity fallback of the inner layers when singular),
    applied to the source interior nodes, then the closest point of the triangulated target cap
    (CGAL::AABB_tree of its triangles, closest_point()).

Boundary nodes are the sweep's target boundary nodes in both. A third column times (a) with the uv
triangle found by an AABB closest-point query in uv, as Triangle_patch_surface_3::point() did
before its bucket grid. The table replaces the section
"target cap projection vs AABB" of benchmark/Sweep_mesher_3/RESULTS.md and is printed.
"""

import argparse
import glob
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_common import build_release_target, machine_line, replace_results_section  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
MARKER = "<!-- section: target cap projection vs AABB -->"
PAPER = os.path.join(ROOT, "examples", "Sweep_mesher_3", "data", "paper")
SOLIDS = os.path.join(ROOT, "test", "Sweep_mesher_3", "data", "solids")
BUNDLED = ["extruded_disc", "twisted_elliptic_loft", "tilted_tube", "curved_cap_cylinder", "bent_block_two_holes",
           "toothed_prism", "l_shaped_prism"]
AIM_SPEED = 5.0


def cases():
    """(name, input relative to the root, extra arguments) of every case."""
    out = []
    listing = os.path.join(PAPER, "examples.json")
    if os.path.exists(listing):
        for e in json.load(open(listing)):
            name = "ex. %s %s" % (e.get("paper_example", "?"), e["name"])
            out.append((name, e["input"], [str(a) for a in e.get("args", [])]))
    else:
        for path in sorted(glob.glob(os.path.join(PAPER, "*.off"))):
            out.append(("paper solid " + os.path.basename(path)[:-4], os.path.relpath(path, ROOT), []))
    for name in BUNDLED:
        out.append((name, os.path.relpath(os.path.join(SOLIDS, name + ".off"), ROOT), []))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build-dir", default=os.path.join(ROOT, "build-bench"))
    parser.add_argument("--no-build", action="store_true", help="use the projection_tool already built in --build-dir")
    parser.add_argument("--min-time", default="0.2", help="seconds per timed batch (default 0.2)")
    parser.add_argument("--samples", default="5", help="batches per method, the best is kept (default 5)")
    args = parser.parse_args()
    build = os.path.abspath(args.build_dir)
    if not args.no_build:
        build_release_target(ROOT, build, "projection_tool")
    tool = os.path.join(build, "benchmark", "Sweep_mesher_3", "projection_tool")
    load_before = open("/proc/loadavg").read().split()[:3]

    rows = []
    for name, path, extra in cases():
        cmd = [tool, path] + extra + ["--min-time", args.min_time, "--samples", args.samples]
        r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        if r.returncode != 0:
            message = (r.stderr.strip().splitlines() or ["exit %d" % r.returncode])[-1]
            print("%-36s FAILED: %s" % (name, message))
            rows.append((name, path, extra, None, message))
            continue
        d = json.loads(r.stdout.strip().splitlines()[-1])
        p, c = d["paper"], d["classical"]
        print("%-36s %4d interior nodes | paper %6.0f ns/node (uv AABB %5.0f) %s | classical %6.0f ns/node "
              "min %.3f mean %.3f folded %d | speed-up %.1f (uv AABB %.2f)" %
              (name, d["interior_nodes"], p["ns_per_node"], p["uv_tree_ns_per_node"],
               "%d nodes outside" % p["outside_nodes"] if p["outside_nodes"] else
               "min %.3f mean %.3f folded %d" % (p["min_sj"], p["mean_sj"], p["folded"]),
               c["ns_per_node"], c["min_sj"], c["mean_sj"], c["folded"], c["ns_per_node"] / p["ns_per_node"],
               c["ns_per_node"] / p["uv_tree_ns_per_node"]))
        rows.append((name, path, extra, d, None))
    load_after = open("/proc/loadavg").read().split()[:3]

    def aim_met(d, key="ns_per_node"):
        p, c = d["paper"], d["classical"]
        faster = c["ns_per_node"] >= AIM_SPEED * p[key]
        # Equal within rounding counts as equal: where the caps are affine images both give the same quads.
        better = p["min_sj"] >= c["min_sj"] - 1e-9 and p["mean_sj"] >= c["mean_sj"] - 1e-9 and p["folded"] <= c["folded"]
        return faster, better

    def yes(b):
        return "yes" if b else "**no**"

    command = "/usr/bin/python3 benchmark/Sweep_mesher_3/compare_projection_with_aabb.py" + \
        "".join(" " + a for a in sys.argv[1:])
    measured = [r[3] for r in rows if r[3]]
    head = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short=12", "HEAD"], capture_output=True, text=True).stdout.strip()
    dirty = subprocess.run(["git", "-C", ROOT, "status", "--porcelain", "--", "include"], capture_output=True,
                           text=True).stdout.strip().splitlines()
    source = "Source: HEAD %s%s." % (head, " with uncommitted changes to %d file(s) under include/" % len(dirty) if dirty else "")
    t = [MARKER, "",
         "## Target cap: the paper's parametric projection vs orthogonal projection with an AABB tree", "",
         "Generated by `%s` (from the repository root); do not edit by hand. %s "
         "Load average (1, 5, 15 min) before / after: %s / %s. %s" %
         (command, machine_line(), " ".join(load_before), " ".join(load_after), source), "",
         "`projection_tool` (`benchmark/Sweep_mesher_3/projection_tool.cpp`, -O3 -DNDEBUG) sweeps each solid with "
         "`make_sweep_mesh_3()` and takes its source cap nodes and quads and its target boundary nodes; the target cap "
         "is parameterized as `make_sweep_mesh_3()` does it, and the source and boundary parameters are recovered by "
         "inverting the piecewise-linear parameterizations. Both methods then place the interior nodes of the "
         "target cap (boundary nodes are the same in both):", "",
         "- **paper** (section 2.2): psi_0 fitted on the boundary parameters (eq. 4-14), then phi_T(psi_0(u)) for "
         "each interior node (eq. 15), phi_T being `Triangle_patch_surface_3::point()`, which finds the uv "
         "triangle in a bucket grid of the uv triangles (one cell per triangle);",
         "- **paper, uv AABB**: the same with the uv triangle found as `point()` did before its bucket grid "
         "(commit 75d3846): a closest-point query in an AABB tree of the uv triangles, the same kind of query as "
         "the classical method's (re-implemented in the tool; its nodes agree with `point()`'s to rounding, "
         "column \"uv AABB vs grid\");",
         "- **classical**: the least-squares affine map of the cap loops in 3D (eq. 24-26, as for the inner "
         "layers; their similarity fallback when it is singular, \"placement\"), applied to the interior nodes, then "
         "`AABB_tree::closest_point()` on the target cap's triangles (`AABB_face_graph_triangle_primitive`).", "",
         "Times: best of %s batches of at least %s s each (the methods' batches interleaved), divided by the "
         "interior nodes (ns/node); \"+ setup\" "
         "adds the one-off costs once: for the paper the target cap's parameterization with its bucket grid and "
         "one `point()` query (the sweep needs that parameterization anyway, for the target boundary "
         "parameters), for the uv AABB variant that and its tree, "
         "for the classical method the AABB tree "
         "with `accelerate_distance_queries()`. Speed-up: classical time / paper time. Check: max distance "
         "between the paper's nodes recomputed here and the sweep's own target layer (a non-zero check means the "
         "package did more than eq. 15, e.g. smoothed nodes that fell outside the target's domain)." %
         (args.samples, args.min_time), "",
         "Quality: `quadrilateral_scaled_jacobian()` of the target cap quads, min / mean / folded (<= 0). When nodes "
         "fall outside the target's domain (\"outside\") eq. 15 alone gives no mesh; the paper column then shows "
         "the sweep's own target cap (after the package's smoothing, which is not timed). Distances: max over "
         "nodes to the triangulated target cap, and max between the two methods' nodes, relative to the target "
         "cap's bounding-box diagonal. Aim (issue): the paper's method at least %gx faster per node at equal or "
         "better quality." % AIM_SPEED, "",
         "| case | args | interior / all nodes | target triangles | paper ns/node (+ setup) | paper, uv AABB "
         "(+ setup) | classical (+ setup) | speed-up paper / uv AABB | paper min / mean / folded | classical min / "
         "mean / folded | outside | placement | to cap: paper / classical | between methods | uv AABB vs grid | "
         "check | aim: speed / quality | aim with the uv AABB: speed |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    speed_met = grid_met = quality_met = total = 0
    for name, path, extra, d, error in rows:
        if d is None:
            t.append("| %s | `%s` | sweep failed: %s | | | | | | | | | | | | | | | |" %
                     (name, " ".join(extra), error.replace("|", "/")))
            continue
        p, c = d["paper"], d["classical"]
        outside = p["outside_nodes"]
        faster, better = aim_met(d)
        grid_faster, _ = aim_met(d, "uv_tree_ns_per_node")
        if outside:
            quality = (d["sweep_min_sj"], d["sweep_mean_sj"], d["sweep_folded"])
            better = None
        else:
            quality = (p["min_sj"], p["mean_sj"], p["folded"])
        total += 1
        speed_met += faster
        grid_met += grid_faster
        quality_met += bool(better)
        t.append("| %s | `%s` | %d / %d | %d | %.0f (%.0f) | %.0f (%.0f) | %.0f (%.0f) | %.2f / %.1f | "
                 "%.3f / %.3f / %d%s | %.3f / %.3f / %d | %d | %s | %.0e / %.0e | %.1e | %.0e | %.0e | %s / %s | %s |" %
                 (name, " ".join(extra), d["interior_nodes"], d["nodes"], d["target_triangles"],
                  p["ns_per_node"], p["ns_per_node_with_setup"], p["uv_tree_ns_per_node"], p["uv_tree_ns_per_node_with_setup"],
                  c["ns_per_node"], c["ns_per_node_with_setup"],
                  c["ns_per_node"] / p["ns_per_node"], c["ns_per_node"] / p["uv_tree_ns_per_node"],
                  quality[0], quality[1], quality[2], " (sweep, smoothed)" if outside else "",
                  c["min_sj"], c["mean_sj"], c["folded"], outside, c["placement"],
                  p["max_distance_rel"], c["max_distance_rel"], d["max_between_rel"], p["uv_tree_difference_rel"],
                  d["reproduction_rel"], yes(faster), "n/a" if better is None else yes(better), yes(grid_faster)))
    t.append("")
    failed = sum(1 for r in rows if r[3] is None)
    t.append("Aim: speed (>= %gx) met on %d of %d measured cases, quality on %d of %d%s. "
             "With the former uv AABB locator: speed met on %d of %d." %
             (AIM_SPEED, speed_met, total, quality_met, total,
              "; %d case(s) did not sweep" % failed if failed else "", grid_met, total))
    t.append("")
    if measured:
        shipped = [r["paper"]["shipped_ns_per_node"] for r in measured if r["paper"]["shipped_ns_per_node"] >= 0]
        t.append("The package's `project_onto_target_cap()` also lifts the boundary parameters, so it evaluates "
                 "phi_T at every node: per interior node it took %s ns in the measured cases without outside nodes "
                 "(the paper column counts the interior nodes only)." % ", ".join("%.0f" % x for x in shipped))
        t.append("")
    replace_results_section(os.path.join(HERE, "RESULTS.md"), MARKER, t)
    print("\n".join(t))
    return 0


if __name__ == "__main__":
    sys.exit(main())
