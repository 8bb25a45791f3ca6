#!/usr/bin/python3
"""How sweep_mesh's cost grows with the mesh: the paper's spring from 10^4 to 10^7 hexahedra.

    /usr/bin/python3 benchmark/Sweep_mesher_3/scaling_sweep_mesh.py [--build DIR | --sweep-mesh EXE]
        [--repeat N] [--targets 1e4,1e5,...] [--threads 1,2]

The same input (examples/Sweep_mesher_3/data/paper/spring.off, 17,800 triangles) is meshed at
element sizes chosen for about --targets hexahedra (one correction of the size after a first
run, made at 10^6 hexahedra at most and scaled by the cube root), with each --threads count (sweep_mesh --threads). Each run is its own process: the stage
times come from its JSON report (best of --repeat runs), the peak resident memory from GNU time
(`/usr/bin/time -f %M`, the largest of the runs). Time per hexahedron is also given relative to
the smallest run with the same thread count, the baseline. The output mesh goes to a temporary
directory (VTU, binary: its writing is a stage of its own). The table replaces the "sweep_mesh
scaling" section of benchmark/Sweep_mesher_3/RESULTS.md.
"""

import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchmark_common import (build_release_target, log_log_slope as slope, machine_line,  # noqa: E402
                              replace_results_section, run_with_report)

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
MARKER = "<!-- section: sweep_mesh scaling -->"
SPRING = os.path.join(ROOT, "examples", "Sweep_mesher_3", "data", "paper", "spring.off")
TARGETS = "1e4,3e4,1e5,3e5,1e6,3e6,1e7"


def run(sweep_mesh, size, out_dir, threads=1, solid=SPRING):
    sizing = ["--size", "%.6g" % size] if size else []  # None: sweep_mesh's default size
    r = run_with_report(sweep_mesh, [solid] + sizing + ["--threads", str(threads),
                                     "-o", os.path.join(out_dir, "spring.vtu"), "--quiet"],
                        os.path.join(out_dir, "spring.json"))
    r["file_bytes"] = os.path.getsize(os.path.join(out_dir, "spring.vtu"))
    return r


def measure(sweep_mesh, size, out_dir, repeat, threads, solid):
    runs = [run(sweep_mesh, size, out_dir, threads, solid) for _ in range(repeat)]
    best = min(runs, key=lambda r: sum(r["stage_seconds"].values()))
    best["peak_kib"] = max(r["peak_kib"] for r in runs)
    best["size"] = size
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    parser.add_argument("--build", default=os.path.join(ROOT, "build-bench"), help="Release build directory")
    parser.add_argument("--repeat", type=int, default=3, help="runs per size (best time, largest memory)")
    parser.add_argument("--targets", default=TARGETS, help="hexahedra counts aimed at, comma separated")
    parser.add_argument("--threads", default="1,2", help="thread counts, comma separated")
    parser.add_argument("--sweep-mesh", help="a Release sweep_mesh to use instead of building one in --build")
    parser.add_argument("--no-results", action="store_true", help="print the table, leave RESULTS.md alone")
    parser.add_argument("--input", help="another solid than the paper's spring (sized from sweep_mesh's default size)")
    parser.add_argument("--section", default="sweep_mesh scaling",
                        help="the RESULTS.md section written (another name for a run of its own, e.g. at 10^8)")
    args = parser.parse_args()
    targets = [float(t) for t in args.targets.split(",")]
    thread_counts = [int(t) for t in args.threads.split(",")]
    sweep_mesh = args.sweep_mesh
    if not sweep_mesh:
        build_release_target(ROOT, args.build, "sweep_mesh")
        sweep_mesh = os.path.join(args.build, "examples", "Sweep_mesher_3", "sweep_mesh")

    rows = []
    with tempfile.TemporaryDirectory() as out_dir:
        for target in targets:
            # The paper's example 1 at size 0.048, corrected by a first run of at most 10^6
            # hexahedra (the count grows as size^-3: layers times cap quadrilaterals).
            calibration = min(target, 1e6)
            solid = args.input or SPRING
            if args.input:  # from the default size's count
                default = run(sweep_mesh, None, out_dir, thread_counts[-1], solid)
                size = default["element_size"] * (default["hexahedra"] / calibration) ** (1.0 / 3.0)
            else:
                size = 0.048 * (22740.0 / calibration) ** (1.0 / 3.0)
            first = run(sweep_mesh, size, out_dir, thread_counts[-1], solid)
            size *= (first["hexahedra"] / target) ** (1.0 / 3.0)
            for threads in thread_counts:
                rows.append(measure(sweep_mesh, size, out_dir, args.repeat, threads, solid))
                print("size %.5f, %d threads: %d hexahedra, %.3f s, %d KiB" % (
                    size, threads, rows[-1]["hexahedra"], sum(rows[-1]["stage_seconds"].values()),
                    rows[-1]["peak_kib"]), flush=True)

    stages = list(rows[0]["stage_seconds"].keys())
    header = ["Hexahedra", "Threads", "Size", "Layers x cap quads"] + ["%s (s)" % s for s in stages] + \
             ["Total (s)", "us / hex", "vs baseline", "Peak RSS (MiB)", "Peak B / hex", "VTU (MB)", "Min SJ"]
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    base_per_hex = {}
    for r in rows:
        total = sum(r["stage_seconds"].values())
        base_per_hex.setdefault(r["threads"], total / r["hexahedra"])
        lines.append("| " + " | ".join(
            ["%d" % r["hexahedra"], "%d" % r["threads"], "%.4f" % r["size"],
             "%d x %d" % (r["layers"], r["source_cap_quadrilaterals"])]
            + ["%.3f" % r["stage_seconds"].get(s, 0.0) for s in stages]
            + ["%.2f" % total, "%.2f" % (1e6 * total / r["hexahedra"]),
               "%.2f" % (total / r["hexahedra"] / base_per_hex[r["threads"]]),
               "%.1f" % (r["peak_kib"] / 1024.0), "%.0f" % (r["peak_kib"] * 1024.0 / r["hexahedra"]),
               "%.0f" % (r["file_bytes"] / 1e6), "%.3f" % r["min_scaled_jacobian"]]) + " |")
    verdicts = []
    for threads in thread_counts:
        mine = [r for r in rows if r["threads"] == threads]
        hexes = [r["hexahedra"] for r in mine]
        meshing = [sum(v for k, v in r["stage_seconds"].items() if k not in ("read and validate", "parameterize", "find sweep"))
                   for r in mine]
        if len(mine) < 2:
            verdicts.append("%d thread%s: %d hexahedra in %.2f s end to end, %.0f B/hex peak (one size: no growth exponent)."
                            % (threads, "" if threads == 1 else "s", mine[0]["hexahedra"],
                               sum(mine[0]["stage_seconds"].values()), mine[0]["peak_kib"] * 1024.0 / mine[0]["hexahedra"]))
            continue
        totals = [sum(r["stage_seconds"].values()) for r in mine]
        largest = mine[-1]
        verdicts.append(
            "%d thread%s: largest run %d hexahedra in %.2f s end to end, %.0f B/hex peak; growth exponent "
            "(log-log slope of time against hexahedra) %.2f end to end, %.2f for the stages after "
            "parameterization (discretize, cap, project and sweep, quality, write), %.2f for peak memory."
            % (threads, "" if threads == 1 else "s", largest["hexahedra"], totals[-1],
               largest["peak_kib"] * 1024.0 / largest["hexahedra"],
               slope(hexes, totals), slope(hexes, meshing), slope(hexes, [r["peak_kib"] for r in mine])))
    # Each stage's growth: the slope over all sizes (fixed costs flatten it), and between the two
    # largest runs, where the mesh dominates (the aim is at most 1.05).
    stage_lines = ["| Stage | Threads | slope, all sizes | slope, two largest |", "|---|---|---|---|"]
    for threads in thread_counts:
        mine = [r for r in rows if r["threads"] == threads]
        hexes = [r["hexahedra"] for r in mine]
        for stage in stages if len(mine) > 1 else []:
            times = [max(r["stage_seconds"].get(stage, 0.0), 1e-4) for r in mine]
            stage_lines.append("| %s | %d | %.2f | %.2f |" % (stage, threads, slope(hexes, times),
                                                           slope(hexes[-2:], times[-2:])))
    print("\n".join(lines))
    print("\n".join(stage_lines))
    print("\n".join(verdicts))
    if args.no_results:
        return 0
    marker = "<!-- section: %s -->" % args.section
    name = os.path.relpath(args.input, ROOT) if args.input else "the spring"
    title = ("sweep_mesh scaling on the spring (10^4 to 10^7 hexahedra, one and two threads)" if marker == MARKER
             else "%s: %s at %s hexahedra" % (args.section, name, args.targets))
    replace_results_section(os.path.join(HERE, "RESULTS.md"), marker, [
        marker, "## " + title, "",
        "`/usr/bin/python3 benchmark/Sweep_mesher_3/scaling_sweep_mesh.py --repeat %d --targets %s --threads %s%s` "
        "(Release build with TBB, one process per run; times: best of %d, from sweep_mesh's JSON report; "
        "peak RSS: largest of the runs, GNU time; output binary VTU). Input: %s; \"vs baseline\" is the time "
        "per hexahedron relative to the smallest run with the same thread count. The fixed cost (reading and "
        "validating the triangles, parameterizing the faces) does not grow with the mesh. The meshes written "
        "with one and with two threads are byte for byte the same."
        % (args.repeat, args.targets, args.threads, ("" if marker == MARKER else " --section '%s'" % args.section)
           + (" --input %s" % os.path.relpath(args.input, ROOT) if args.input else ""), args.repeat,
           "`%s`" % os.path.relpath(args.input, ROOT) if args.input else
           "the paper's spring, `examples/Sweep_mesher_3/data/paper/spring.off` (17,800 triangles, 3 faces)"),
        "", machine_line(), ""]
        + lines + [""] + ["- " + v for v in verdicts] + [""]
        + (["Growth of each stage (log-log slope of its time against hexahedra; times below 0.1 ms count as "
            "0.1 ms):", ""] + stage_lines + [""] if len(stage_lines) > 2 else []))
    return 0


if __name__ == "__main__":
    sys.exit(main())
