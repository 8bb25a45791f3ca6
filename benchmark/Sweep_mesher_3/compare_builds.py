#!/usr/bin/python3
"""Runs two builds of sweep_mesh on every bundled solid and prints what moved.

    /usr/bin/python3 benchmark/Sweep_mesher_3/compare_builds.py --before OLD/sweep_mesh --after NEW/sweep_mesh

The solids: test/Sweep_mesher_3/data/solids/*.off (defaults), the paper's examples
(examples/Sweep_mesher_3/data/paper/examples.json, with their arguments) and the CAD parts
(test/Sweep_mesher_3/data/cad_parts/parts.json, defaults). For each: exit code, hexahedra, minimum
and mean scaled Jacobian from sweep_mesh's --report. A refactoring must leave every line equal;
the script exits 1 when a line differs, and says which.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "test", "Sweep_mesher_3", "checks"))
from invariance import cases  # noqa: E402  the bundled solids, shared with the invariance check


def run(sweep_mesh, path, args, scratch):
    report = os.path.join(scratch, "report.json")
    if os.path.exists(report):
        os.remove(report)
    done = subprocess.run([sweep_mesh, path] + args + ["-o", os.path.join(scratch, "mesh.vtu"), "--report", report,
                           "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode not in (0, 3) or not os.path.exists(report):
        return (done.returncode, done.stderr.strip().split(": ")[-1][:60])
    with open(report) as f:
        r = json.load(f)
    return (done.returncode, r["hexahedra"], round(r["min_scaled_jacobian"], 4), round(r["mean_scaled_jacobian"], 4))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--before", required=True)
    parser.add_argument("--after", required=True)
    o = parser.parse_args()
    moved = 0
    with tempfile.TemporaryDirectory() as scratch:
        for name, path, args in cases():
            before, after = run(o.before, path, args, scratch), run(o.after, path, args, scratch)
            same = before == after
            moved += not same
            print(f"{name:34s} {'same' if same else 'MOVED'}  before {before}" + ("" if same else f"  after {after}"))
            sys.stdout.flush()
    print(f"{moved} of the solids moved")
    return 1 if moved else 0


if __name__ == "__main__":
    sys.exit(main())
