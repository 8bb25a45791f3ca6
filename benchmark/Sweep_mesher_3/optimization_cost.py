"""Cost of the hexahedral mesh optimization against the rest of sweep_mesh, from 10^4 to 10^6
hexahedra, on a case of the non-affine family whose layers leave poor cells (run with
/usr/bin/python3 from the repository root):

    python3 benchmark/Sweep_mesher_3/optimization_cost.py --sweep-mesh build/tests/examples/Sweep_mesher_3/sweep_mesh \
        [--case 8] [--sizes 0.12,0.055,0.026] [--write-results]

Each size runs sweep_mesh with --optimize always and --report; the table gives the hexahedra, the
optimization's own time (optimization_seconds), the whole run's time (sum of the stage times), their
ratio, and the minimum scaled Jacobian before and after."""

import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "test", "Sweep_mesher_3", "checks"))
from benchmark_common import machine_line, replace_results_section  # noqa: E402
import nonaffine_family as family  # noqa: E402

MARKER = "<!-- section: optimization cost -->"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sweep-mesh", required=True)
    parser.add_argument("--case", type=int, default=8, help="index of the non-affine family case")
    parser.add_argument("--sizes", default="0.12,0.055,0.026", help="element sizes, comma-separated")
    parser.add_argument("--write-results", action="store_true")
    args = parser.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        solid = os.path.join(tmp, "case.off")
        family.make_case(args.case, solid)
        for size in args.sizes.split(","):
            report = os.path.join(tmp, "report.json")
            subprocess.run([args.sweep_mesh, solid, "-o", os.path.join(tmp, "mesh.vtu"), "--size", size,
                            "--optimize", "always", "--report", report, "--quiet"], check=False)
            r = json.load(open(report))
            total = sum(r["stage_seconds"].values())
            rows.append((size, r["hexahedra"], r["optimization_seconds"], total, r["min_scaled_jacobian_before_optimization"],
                         r["min_scaled_jacobian"], r["inverted_before_optimization"], r["inverted"]))
            print("size %s: %d hexahedra, optimization %.3f s of %.3f s, min %.3f -> %.3f, inverted %d -> %d" % (
                size, rows[-1][1], rows[-1][2], total, rows[-1][4], rows[-1][5], rows[-1][6], rows[-1][7]), flush=True)
    lines = [MARKER, "## Cost of the hexahedral mesh optimization", "",
             "`/usr/bin/python3 benchmark/Sweep_mesher_3/optimization_cost.py --sweep-mesh SWEEP_MESH --case %d --sizes %s "
             "--write-results`: case %d of the non-affine family (%s) with `--optimize always`. %s" % (
                 args.case, args.sizes, args.case, family.kind_of(args.case), machine_line()), "",
             "| size | hexahedra | optimization (s) | whole run (s) | share | min SJ before | after | inverted before | after |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for size, hexahedra, opt, total, before, after, inv_before, inv_after in rows:
        lines.append("| %s | %d | %.3f | %.3f | %.0f %% | %.3f | %.3f | %d | %d |" % (
            size, hexahedra, opt, total, 100 * opt / total if total > 0 else 0, before, after, inv_before, inv_after))
    lines += ["", "Share: the optimization's time over the whole run (the report's stage times). The sweeps tried "
              "(band pairings, caps swapped) are ranked before the optimization, which runs on the best one; when "
              "its mesh falls short of the goal and another is optimized too, that time is in the stage 'retry' "
              "(part of the whole run, not of the optimization's column).", ""]
    print("\n".join(lines))
    if args.write_results:
        replace_results_section(os.path.join(HERE, "RESULTS.md"), MARKER, lines)


if __name__ == "__main__":
    main()
