#!/usr/bin/python3
"""The paper's examples 1-7 (Roca, Sarrate, Huerta, IMR 2004, section 3) run by sweep_mesh.

    /usr/bin/python3 examples/Sweep_mesher_3/run_paper_examples.py --sweep-mesh BUILD/examples/Sweep_mesher_3/sweep_mesh
        [--check] [--write-results] [--out DIR]

Each entry of examples/Sweep_mesher_3/data/paper/examples.json is one `sweep_mesh` call on a
bundled solid at the paper's element count. The mesh written by sweep_mesh is read back by VTK
(vtkXMLUnstructuredGridReader) and measured by VTK's Verdict (vtkMeshQuality); those figures
must agree with sweep_mesh's own report to 1e-9.

--check asserts, per example: exit code 0, 0 inverted hexahedra, hexahedra within 25% of the
paper's count, min scaled Jacobian at least the entry's "expect_min_scaled_jacobian", and for
the examples whose entry says "expect_target_smoothing" that the target cap was smoothed.
--write-results writes the table into the "paper examples" section of
benchmark/Sweep_mesher_3/RESULTS.md.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "benchmark", "Sweep_mesher_3"))
from benchmark_common import machine_line, replace_results_section, vtu_hex_quality  # noqa: E402

EXAMPLES = os.path.join(HERE, "data", "paper", "examples.json")
MARKER = "<!-- section: paper examples -->"


def run_example(sweep_mesh, example, out_dir):
    vtu = os.path.join(out_dir, example["name"] + ".vtu")
    report = os.path.join(out_dir, example["name"] + ".json")
    command = [sweep_mesh, os.path.join(ROOT, example["input"])] + example["args"] + ["-o", vtu, "--report", report, "--quiet"]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    result = dict(example=example, exit_code=done.returncode, stderr=done.stderr.strip(),
                  command="sweep_mesh " + " ".join([example["input"]] + example["args"]))
    if done.returncode == 0:
        with open(report) as f:
            result["report"] = json.load(f)
        result["verdict"] = vtu_hex_quality(vtu)
    return result


def check(result):
    """The failures of one example, as messages."""
    e, failures = result["example"], []
    if result["exit_code"] != 0:
        return ["%s: sweep_mesh exited with %d: %s" % (e["name"], result["exit_code"], result["stderr"])]
    r = result["report"]
    vtk_min, vtk_mean, vtk_inverted, hexahedra = result["verdict"]
    if hexahedra != r["hexahedra"]:
        failures.append("%s: VTK reads %d hexahedra, the report says %d" % (e["name"], hexahedra, r["hexahedra"]))
    if abs(vtk_min - r["min_scaled_jacobian"]) > 1e-9 or abs(vtk_mean - r["mean_scaled_jacobian"]) > 1e-9:
        failures.append("%s: Verdict min/mean %.12g/%.12g, the report %.12g/%.12g" % (
            e["name"], vtk_min, vtk_mean, r["min_scaled_jacobian"], r["mean_scaled_jacobian"]))
    if vtk_inverted != 0 or r["inverted"] != 0:
        failures.append("%s: %d inverted hexahedra" % (e["name"], vtk_inverted))
    if abs(r["hexahedra"] - e["paper_hexahedra"]) > 0.25 * e["paper_hexahedra"]:
        failures.append("%s: %d hexahedra, not within 25%% of the paper's %d" % (e["name"], r["hexahedra"], e["paper_hexahedra"]))
    if r["min_scaled_jacobian"] < e["expect_min_scaled_jacobian"]:
        failures.append("%s: min scaled Jacobian %.4f below the expected %.4f" % (
            e["name"], r["min_scaled_jacobian"], e["expect_min_scaled_jacobian"]))
    if e.get("expect_target_smoothing", False) != r["target_smoothed"]:
        failures.append("%s: target smoothed is %s, expected %s" % (e["name"], r["target_smoothed"], e.get("expect_target_smoothing", False)))
    return failures


def table(results):
    lines = ["| Ex. | Solid | Paper hex | Our hex (ratio) | Min SJ | Mean SJ | Inverted | Target smoothed | Time (s) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for res in results:
        e = res["example"]
        if res["exit_code"] != 0:
            lines.append("| %d | %s | %d | failed: %s | | | | | |" % (e["paper_example"], e["name"], e["paper_hexahedra"], res["stderr"]))
            continue
        r = res["report"]
        smoothed = "no"
        if r["target_smoothed"]:
            smoothed = "yes (%d folded, %d outside)" % (r["target_folded_before"], r["target_outside_before"])
        lines.append("| %d | `%s` | %d | %d (%.2f) | %.3f | %.3f | %d | %s | %.2f |" % (
            e["paper_example"], e["name"], e["paper_hexahedra"], r["hexahedra"], r["hexahedra"] / e["paper_hexahedra"],
            r["min_scaled_jacobian"], r["mean_scaled_jacobian"], r["inverted"], smoothed, sum(r["stage_seconds"].values())))
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    parser.add_argument("--sweep-mesh", required=True, help="the sweep_mesh program")
    parser.add_argument("--check", action="store_true", help="assert the expected figures")
    parser.add_argument("--write-results", action="store_true", help="write the table into RESULTS.md")
    parser.add_argument("--out", help="directory for the meshes and reports (default: a temporary one)")
    args = parser.parse_args()
    with open(EXAMPLES) as f:
        examples = json.load(f)
    with tempfile.TemporaryDirectory() as tmp:
        out_dir = args.out or tmp
        os.makedirs(out_dir, exist_ok=True)
        results = [run_example(os.path.abspath(args.sweep_mesh), e, out_dir) for e in examples]
    lines = table(results)
    print("\n".join(lines))
    if args.write_results:
        replace_results_section(os.path.join(ROOT, "benchmark", "Sweep_mesher_3", "RESULTS.md"), MARKER, [
            MARKER, "## The paper's examples 1-7", "",
            "`/usr/bin/python3 examples/Sweep_mesher_3/run_paper_examples.py --sweep-mesh build/release/examples/"
            "Sweep_mesher_3/sweep_mesh --write-results` (Release build). Solids: "
            "`examples/Sweep_mesher_3/data/paper/` (made by `make_paper_solids.py`), calls in `examples.json`. "
            "Scaled Jacobians are VTK's Verdict on the written VTU (equal to sweep_mesh's report to 1e-9). "
            "Time: the whole sweep_mesh run (reading and validating the triangulated input, meshing, writing). "
            "The paper smooths the target cap in examples 5 and 7 and the whole mesh in example 7; here only "
            "example 5 needs it (the target smoothing of `Target_cap_smoothing.h`, applied when the projection "
            "folds), no hexahedral smoothing anywhere.", "", machine_line(), ""] + lines + [""])
    if args.check:
        failures = [f for res in results for f in check(res)]
        for f in failures:
            print("FAILED: " + f, file=sys.stderr)
        return 1 if failures else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
