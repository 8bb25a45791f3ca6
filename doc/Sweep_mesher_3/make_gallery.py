#!/usr/bin/python3
# Copyright (c) 2026 Sweep_mesher_3 contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Pictures of the paper's examples for the manual: runs sweep_mesh --picture --picture-cut on
each example of examples/Sweep_mesher_3/data/paper/examples.json and writes the Doxygen page
doc/Sweep_mesher_3/Gallery.txt with one picture and the measured figures per example.

usage: make_gallery.py --sweep-mesh build/release/examples/Sweep_mesher_3/sweep_mesh
                       [--examples FILE.json] [--no-run] [--output-dir DIR]

sweep_mesh must be built with -DSWEEP_MESHER_3_WITH_VTK=ON; it runs under xvfb-run -a (Debian
packages xvfb and xauth). The pictures go to doc/Sweep_mesher_3/fig/NAME.png, each at the
largest of 800x600, 720x540 and 640x480 that stays under 150 KB (dense edges compress badly).
--no-run rewrites
the page from the reports of the last run (kept in build-doc/gallery). --output-dir writes the
pictures to DIR/fig and the page to DIR/Gallery.txt instead, for trying a list of examples out.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.normpath(os.path.join(here, "..", ".."))
default_examples = os.path.join(root, "examples", "Sweep_mesher_3", "data", "paper", "examples.json")
figures = os.path.join(here, "fig")
page = os.path.join(here, "Gallery.txt")
work = os.path.join(root, "build-doc", "gallery")  # meshes and reports: not part of the manual
size_limit_bytes = 150 * 1024
picture_sizes = ["800x600", "720x540", "640x480"]


def load_examples(filename):
    with open(filename) as f:
        examples = json.load(f)
    if not isinstance(examples, list) or not examples:
        sys.exit(f"make_gallery.py: {filename}: expected a non-empty JSON list")
    for e in examples:
        missing = [k for k in ("name", "paper_example", "title", "input", "args", "paper_hexahedra") if k not in e]
        if missing:
            sys.exit(f"make_gallery.py: {filename}: an example lacks {missing}: {e}")
        if not e["name"].replace("_", "").isalnum():
            sys.exit(f"make_gallery.py: {filename}: the name '{e['name']}' must be a plain file name")
    return examples


def run_example(sweep_mesh, xvfb_run, example, figures):
    name = example["name"]
    vtu, report = os.path.join(work, name + ".vtu"), os.path.join(work, name + ".json")
    png = os.path.join(figures, name + ".png")
    for picture_size in picture_sizes:
        for f in (vtu, report, png):
            if os.path.exists(f):
                os.remove(f)
        command = [xvfb_run, "-a", sweep_mesh, os.path.join(root, example["input"]), *map(str, example["args"]),
                   "-o", vtu, "--report", report, "--picture", png, "--picture-cut", "--picture-size", picture_size,
                   "--quiet"]
        start = time.monotonic()
        run = subprocess.run(command, capture_output=True, text=True, timeout=3600)
        wall = time.monotonic() - start
        # Exit 3 means inverted hexahedra: the mesh, report and picture are still written and shown.
        if run.returncode not in (0, 3) or not os.path.exists(report) or not os.path.exists(png):
            print(f"make_gallery.py: {name}: sweep_mesh exited {run.returncode}: {run.stderr.strip()}", file=sys.stderr)
            return None
        size = os.path.getsize(png)
        print(f"{name}: exit {run.returncode}, {wall:.1f} s, {png} {picture_size} {size // 1024} KB")
        if size <= size_limit_bytes:
            break
    else:
        print(f"make_gallery.py: {name}: {png} is over {size_limit_bytes // 1024} KB even at {picture_sizes[-1]}",
              file=sys.stderr)
    with open(report) as f:
        result = json.load(f)
    result["picture_size"] = picture_size
    return result


def figures_table(example, report):
    stages = report["stage_seconds"]
    mesh_seconds = sum(t for s, t in stages.items() if s != "picture")
    rows = [
        ("hexahedra", f"{report['hexahedra']:,}".replace(",", " ") +
         f" (paper: {int(example['paper_hexahedra']):,})".replace(",", " ")),
        ("layers", str(report["layers"])),
        ("scaled Jacobian, min / mean", f"{report['min_scaled_jacobian']:.3f} / {report['mean_scaled_jacobian']:.3f}"),
        ("inverted hexahedra", str(report["inverted"])),
        ("time, mesh (all stages) / picture",
         f"{mesh_seconds:.2f} s / {stages.get('picture', 0):.2f} s ({report.get('picture_size', '?')} pixels)"),
    ]
    arguments = " ".join(map(str, example["args"]))
    command = f"sweep_mesh {example['input']}" + (f" {arguments}" if arguments else "")
    lines = [f"`{command}`", "", "<table>"]
    lines += [f"<tr><td>{k}</td><td>{v}</td></tr>" for k, v in rows]
    lines.append("</table>")
    return lines


def machine():
    try:
        with open("/proc/cpuinfo") as f:
            models = [line.split(":", 1)[1].strip() for line in f if line.startswith("model name")]
        return f"{models[0]} ({len(models)} logical CPUs)" if models else "this machine"
    except OSError:
        return "this machine"


def write_page(examples, reports, page):
    lines = [
        "// Generated by doc/Sweep_mesher_3/make_gallery.py: edit that script, not this file.",
        "/*!",
        "\\page PkgSweepMesher3Gallery Gallery of the Paper's Examples",
        "",
        "The examples of Roca, Sarrate and Huerta (IMR 2004), meshed by `sweep_mesh` from the",
        "triangulated solids of `examples/Sweep_mesher_3/data/paper/` and drawn by its `--picture`",
        "option (see \\ref SweepMesher3Pictures). On the left, the boundary of the",
        "hexahedral mesh with its element edges; on the right, the hexahedra of the middle layer colored",
        "by scaled Jacobian on a fixed scale from 0 (red) to 1 (blue), inverted elements in purple,",
        "in front of the far side of the boundary. The times are the stage times of sweep_mesh's report,",
        f"one run on {machine()} under Xvfb.",
        "",
        "Regenerate the pictures and this page with",
        "\\code{.sh}",
        "/usr/bin/python3 doc/Sweep_mesher_3/make_gallery.py --sweep-mesh build/release/examples/Sweep_mesher_3/sweep_mesh",
        "\\endcode",
        "(`sweep_mesh` built with `-DSWEEP_MESHER_3_WITH_VTK=ON`; the script runs it under `xvfb-run -a`).",
        "",
    ]
    for example, report in zip(examples, reports):
        anchor = "SweepMesher3Gallery_" + example["name"]
        lines.append(f"\\section {anchor} Example {int(example['paper_example'])}: {example['title']}")
        lines.append("")
        if report is None:
            lines += ["`sweep_mesh` did not mesh this example (see the script's output).", ""]
            continue
        lines.append(f"\\image html fig/{example['name']}.png")
        lines.append("")
        lines += figures_table(example, report)
        lines.append("")
    lines.append("*/")
    with open(page, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {page}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sweep-mesh", help="the sweep_mesh program, built with -DSWEEP_MESHER_3_WITH_VTK=ON")
    parser.add_argument("--examples", default=default_examples, help="the JSON list of examples")
    parser.add_argument("--no-run", action="store_true", help="rewrite the page from the last run's reports")
    parser.add_argument("--output-dir", help="write DIR/fig/*.png and DIR/Gallery.txt, not the manual's")
    args = parser.parse_args()
    figures_dir, page_file = figures, page
    if args.output_dir:
        figures_dir, page_file = os.path.join(args.output_dir, "fig"), os.path.join(args.output_dir, "Gallery.txt")
    examples = load_examples(args.examples)
    os.makedirs(work, exist_ok=True)
    if args.no_run:
        reports = []
        for e in examples:
            report = os.path.join(work, e["name"] + ".json")
            if os.path.exists(report) and os.path.exists(os.path.join(figures_dir, e["name"] + ".png")):
                with open(report) as f:
                    reports.append(json.load(f))
            else:
                reports.append(None)
    else:
        if not args.sweep_mesh or not os.access(args.sweep_mesh, os.X_OK):
            sys.exit("make_gallery.py: --sweep-mesh must name the sweep_mesh program")
        xvfb_run = shutil.which("xvfb-run")
        if xvfb_run is None:
            sys.exit("make_gallery.py: xvfb-run not found (Debian: apt-get install xvfb xauth)")
        os.makedirs(figures_dir, exist_ok=True)
        sweep_mesh = os.path.abspath(args.sweep_mesh)
        reports = [run_example(sweep_mesh, xvfb_run, e, figures_dir) for e in examples]
        for e, r in zip(examples, reports):  # --no-run reads them back
            if r is not None:
                with open(os.path.join(work, e["name"] + ".json"), "w") as f:
                    json.dump(r, f, indent=2)
    write_page(examples, reports, page_file)
    failed = [e["name"] for e, r in zip(examples, reports) if r is None]
    if failed:
        sys.exit(f"make_gallery.py: no picture for {failed}")


if __name__ == "__main__":
    main()
