#!/usr/bin/python3
"""How sweep_mesh's input stages grow with the triangle count: 10^4 to 10^6 triangles.

    /usr/bin/python3 benchmark/Sweep_mesher_3/scaling_input.py [--build DIR | --sweep-mesh EXE]
        [--baseline EXE] [--targets 1e4,1e5,1e6] [--threads 1,2] [--repeat N] [--no-results]

Two solids, each triangulated by Gmsh's OpenCASCADE kernel at a uniform size chosen for about
--targets triangles and written as binary and as ASCII STL (what a CAD export gives): a cylinder
(radius 1, height 2) and a slab with rounded vertical edges (4 x 2 x 0.6, fillets of radius 0.4,
tangent to the flat sides). sweep_mesh meshes each at its default element size (a few thousand
hexahedra: the mesh is not what is measured), with each --threads count. Times are the stages
of sweep_mesh's JSON report (best of --repeat runs): "read and validate" (parse, weld, orient,
the self-intersection test), "find sweep" (faces, caps), "parameterize" (the harmonic maps of the
faces); peak RSS from GNU time. With --baseline, another sweep_mesh (an older build) runs each
input too, alternately with this one, and the table gives its input total and the ratio, so that a
change is measured against its baseline in the same run on a machine whose speed drifts. The table
replaces the "input scaling" section of benchmark/Sweep_mesher_3/RESULTS.md (not with --no-results).
"""

import argparse
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_common import (build_release_target, log_log_slope as slope, machine_line,  # noqa: E402
                              replace_results_section, run_with_report)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
MARKER = "<!-- section: input scaling -->"
INPUT_STAGES = ["read and validate", "find sweep", "parameterize"]


def make_solid(kind, mesh_size, path, binary):
    """Triangulates `kind` with Gmsh at `mesh_size` into the STL `path`; returns the triangle count."""
    import gmsh
    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add(kind)
        if kind == "cylinder":
            gmsh.model.occ.addCylinder(0, 0, 0, 0, 0, 2, 1)
        else:
            box = gmsh.model.occ.addBox(0, 0, 0, 4, 2, 0.6)
            gmsh.model.occ.synchronize()
            vertical = [e for _, e in gmsh.model.getEntities(1)
                        if abs(gmsh.model.getBoundingBox(1, e)[5] - gmsh.model.getBoundingBox(1, e)[2]) > 0.5]
            gmsh.model.occ.fillet([box], vertical, [0.4])
        gmsh.model.occ.synchronize()
        gmsh.option.setNumber("Mesh.MeshSizeMin", mesh_size)
        gmsh.option.setNumber("Mesh.MeshSizeMax", mesh_size)
        gmsh.option.setNumber("Mesh.Binary", 1 if binary else 0)
        gmsh.model.mesh.generate(2)
        gmsh.write(path)
        return sum(len(tags) for tags in gmsh.model.mesh.getElementsByType(2)[:1])
    finally:
        gmsh.finalize()


def run(sweep_mesh, path, out_dir, threads):
    return run_with_report(sweep_mesh, [path, "-o", os.path.join(out_dir, "input.vtu"), "--quiet",
                                        "--threads", str(threads)], os.path.join(out_dir, "input.json"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    parser.add_argument("--build", default=os.path.join(ROOT, "build-bench"), help="Release build directory")
    parser.add_argument("--targets", default="1e4,1e5,1e6", help="triangle counts aimed at, comma separated")
    parser.add_argument("--threads", default="1,2", help="thread counts, comma separated")
    parser.add_argument("--repeat", type=int, default=1, help="runs per input (best time, largest memory)")
    parser.add_argument("--sweep-mesh", help="a Release sweep_mesh to use instead of building one in --build")
    parser.add_argument("--baseline", help="a sweep_mesh to compare with, run on every input alternately")
    parser.add_argument("--no-results", action="store_true", help="print the table, leave RESULTS.md alone")
    args = parser.parse_args()
    targets = [float(t) for t in args.targets.split(",")]
    thread_counts = [int(t) for t in args.threads.split(",")]
    sweep_mesh = args.sweep_mesh
    if not sweep_mesh:
        build_release_target(ROOT, args.build, "sweep_mesh")
        sweep_mesh = os.path.join(args.build, "examples", "Sweep_mesher_3", "sweep_mesh")
    total_of = lambda r: sum(r["stage_seconds"][s] for s in INPUT_STAGES)

    # Mesh sizes giving about 10^4 triangles (measured), scaled by the square root of the count.
    size_at_1e4 = {"cylinder": 0.067, "filleted slab": 0.078}
    rows = []
    with tempfile.TemporaryDirectory() as out_dir:
        for kind, base_size in size_at_1e4.items():
            for target in targets:
                for binary in (True, False):
                    path = os.path.join(out_dir, "solid.stl")
                    triangles = make_solid(kind if kind == "cylinder" else "slab",
                                           base_size * math.sqrt(1e4 / target), path, binary)
                    file_bytes = os.path.getsize(path)
                    for threads in thread_counts:
                        runs, baseline_runs = [], []
                        for _ in range(args.repeat):
                            runs.append(run(sweep_mesh, path, out_dir, threads))
                            if args.baseline:
                                baseline_runs.append(run(args.baseline, path, out_dir, threads))
                        best = min(runs, key=total_of)
                        best["peak_kib"] = max(r["peak_kib"] for r in runs)
                        best.update(kind=kind, triangles=triangles, binary=binary, file_bytes=file_bytes)
                        if baseline_runs:
                            base = min(baseline_runs, key=total_of)
                            best["baseline_total"] = total_of(base)
                            best["baseline_read"] = base["stage_seconds"]["read and validate"]
                        rows.append(best)
                        print("%s, %d triangles, %s, %d threads: %s" % (
                            kind, triangles, "binary" if binary else "ASCII", threads,
                            ", ".join("%s %.3f s" % (s, best["stage_seconds"][s]) for s in INPUT_STAGES)), flush=True)

    header = ["Solid", "Triangles", "STL", "File (MB)", "Threads"] + ["%s (s)" % s for s in INPUT_STAGES] + \
             ["Input total (s)", "s per 10^5 triangles", "Peak RSS (MiB)", "Hexahedra", "Min SJ"]
    if args.baseline:
        header += ["Baseline read and validate (s)", "Baseline input total (s)", "Input total / baseline"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        total = sum(r["stage_seconds"][s] for s in INPUT_STAGES)
        lines.append("| " + " | ".join(
            [r["kind"], "%d" % r["triangles"], "binary" if r["binary"] else "ASCII", "%.1f" % (r["file_bytes"] / 1e6),
             "%d" % r["threads"]] + ["%.3f" % r["stage_seconds"][s] for s in INPUT_STAGES]
            + ["%.2f" % total, "%.2f" % (1e5 * total / r["triangles"]), "%.0f" % (r["peak_kib"] / 1024.0),
               "%d" % r["hexahedra"], "%.3f" % r["min_scaled_jacobian"]]
            + (["%.3f" % r["baseline_read"], "%.2f" % r["baseline_total"], "%.2f" % (total / r["baseline_total"])]
               if args.baseline else [])) + " |")
    verdicts = []
    for kind in size_at_1e4:
        for binary in (True, False):
            for threads in thread_counts:
                mine = [r for r in rows if r["kind"] == kind and r["binary"] == binary and r["threads"] == threads]
                totals = [sum(r["stage_seconds"][s] for s in INPUT_STAGES) for r in mine]
                verdicts.append("%s, %s STL, %d thread%s: growth exponent %.2f (read and validate %.2f, "
                                "parameterize %.2f); %.2f s per 10^5 triangles at %d triangles" % (
                                    kind, "binary" if binary else "ASCII", threads, "" if threads == 1 else "s",
                                    slope([r["triangles"] for r in mine], totals),
                                    slope([r["triangles"] for r in mine], [r["stage_seconds"]["read and validate"] for r in mine]),
                                    slope([r["triangles"] for r in mine], [r["stage_seconds"]["parameterize"] for r in mine]),
                                    1e5 * totals[-1] / mine[-1]["triangles"], mine[-1]["triangles"]))
    print("\n".join(lines))
    print("\n".join(verdicts))
    if args.no_results:
        return 0
    replace_results_section(os.path.join(HERE, "RESULTS.md"), MARKER, [
        MARKER, "## sweep_mesh's input stages from 10^4 to 10^6 triangles", "",
        "`/usr/bin/python3 benchmark/Sweep_mesher_3/scaling_input.py --targets %s --threads %s --repeat %d%s` "
        "(Release build with TBB, one process per run). Inputs: Gmsh (OpenCASCADE) triangulations of a "
        "cylinder and of a slab with filleted vertical edges, written as binary and ASCII STL; each meshed "
        "at sweep_mesh's default size. The aim (issue 14) is 1 s per 10^5 triangles and linear growth.%s"
        % (args.targets, args.threads, args.repeat, " --sweep-mesh EXE --baseline OLD" if args.baseline else "",
           " The baseline columns: OLD, another build, run on each input right after EXE." if args.baseline else ""),
        "", machine_line(), ""] + lines + [""]
        + ["- " + v for v in verdicts] + [""])
    return 0


if __name__ == "__main__":
    sys.exit(main())
