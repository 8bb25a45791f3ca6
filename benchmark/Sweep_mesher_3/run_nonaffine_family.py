#!/usr/bin/python3
"""sweep_mesh at its defaults on the randomized family of non-affine sweepable solids (issue 11).

    /usr/bin/python3 benchmark/Sweep_mesher_3/run_nonaffine_family.py [--sweep-mesh PATH]
        [--first I] [--count N] [--kinds K1,K2] [--jobs 2] [--timeout 120] [--keep DIR | --cases DIR]
        [--json OUT.json] [--write-results [--label TEXT] [--note TEXT]] [--check]

Generates the cases I .. I+N-1 (default 0-199) of test/Sweep_mesher_3/checks/nonaffine_family.py
into a temporary folder (or --keep DIR; --cases DIR reuses the cases and family.json that
nonaffine_family.py or an earlier --keep wrote there), runs

    sweep_mesh CASE.off -o CASE.vtu --report CASE.json --quiet

on each, without any other option, with a timeout, --jobs at a time, and records per case: the
exit code and outcome (0 ok, 1 refused, 3 written with inverted hexahedra, anything else a crash,
or the timeout), the refusal's cause (stderr's first line reduced to a class), hexahedra, the
minimum and mean scaled Jacobian and the inverted count of the VTU read back by VTK and measured
by its Verdict (benchmark_common.vtu_hex_quality), the volume of the hexahedra (computed here:
each hexahedron as 24 tetrahedra on its face and cell centres) relative to the case's CAD
volume, and the wall time. It prints the tables; --write-results puts them in the "nonaffine
family" section of benchmark/Sweep_mesher_3/RESULTS.md. --check exits with 1 unless every case
run has exit code 0, no inverted hexahedron, a minimum scaled Jacobian of at least 0.3 and its
volume within 1 % (each failing case is printed with the reason).
"""

import argparse
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np
import vtk  # imported here, once: importing VTK's modules from two threads at a time breaks them

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "test", "Sweep_mesher_3", "checks"))
from benchmark_common import hexahedra_volume, machine_line, read_vtu_hexahedra, replace_results_section, vtu_hex_quality  # noqa: E402
import cad_family  # noqa: E402
import nonaffine_family  # noqa: E402

FAMILIES = dict(nonaffine=nonaffine_family, cad=cad_family)
family = nonaffine_family   # --family sets it

MARKER = "<!-- section: nonaffine family -->"
DEFAULT_BINARIES = [os.path.join(ROOT, "build", d, "examples", "Sweep_mesher_3", "sweep_mesh") for d in ("tests", "release")]
MIN_SCALED_JACOBIAN = 0.3      # --check's thresholds
VOLUME_TOLERANCE = 0.01

# The refusal's cause: the first pattern that matches sweep_mesh's message (case-insensitive).
CAUSES = [
    (r"stays? folded|folded target", "folded target cap"),
    (r"outside the target cap", "outside the target cap"),
    (r"caps? .* share an edge", "not sweepable: caps share an edge"),
    (r"one smooth face", "not sweepable: one smooth face"),
    (r"logical sides", "not sweepable: logical sides (a linking face without 4)"),
    (r"boundary loops", "not sweepable: a linking face with several loops"),
    (r"self-intersect", "self-intersecting input"),
    (r"parameteri[sz]", "parameterization failed"),
    (r"quad mesh of a uv domain", "source cap quad mesh"),
]


# --------------------------------------------------------------------------
# one case
# --------------------------------------------------------------------------

def cause_of(message):
    """The cause class of a refusal message ("sweep_mesh: ..." from stderr); an unknown one is
    "not sweepable: ..." or "other: ..." with its text, numbers replaced by #."""
    text = message.split(": ", 1)[-1] if message.startswith("sweep_mesh:") else message
    for pattern, name in CAUSES:
        if re.search(pattern, text, re.IGNORECASE):
            return name
    prefix = "not sweepable: " if re.search(r"no pair of opposite faces|not sweepable", text, re.IGNORECASE) else "other: "
    return prefix + re.sub(r"-?\d+(\.\d+)?", "#", text)[:80]


def run_case(sweep_mesh, case, folder, timeout):
    """Runs sweep_mesh at its defaults on one case; returns its record."""
    path = os.path.join(folder, case["file"])
    stem = os.path.splitext(path)[0]
    vtu, report = stem + ".vtu", stem + ".json"
    for stale in (vtu, report):
        if os.path.exists(stale):
            os.remove(stale)
    command = [sweep_mesh, path, "-o", vtu, "--report", report, "--quiet"]
    record = dict(index=case["index"], kind=case["kind"], file=case["file"], triangles=case["triangles"],
                  cad_volume=case["cad_volume"], sweepable=case.get("sweepable", True))
    if "cap_rim_min_angle_deg" in case:
        record["cap_rim_min_angle_deg"] = case["cap_rim_min_angle_deg"]
    start = time.monotonic()
    try:
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=timeout)
        record["exit_code"] = done.returncode
        stderr = done.stderr.strip()
    except subprocess.TimeoutExpired:
        record["exit_code"] = None
        stderr = "timeout after %g s" % timeout
    record["seconds"] = time.monotonic() - start
    record["message"] = stderr.splitlines()[0] if stderr else ""
    code = record["exit_code"]
    record["outcome"] = {0: "ok", 1: "refused", 3: "inverted"}.get(code, "timeout" if code is None else "crash")
    if record["outcome"] == "refused":
        record["cause"] = cause_of(record["message"])
    elif record["outcome"] in ("crash", "timeout"):
        record["cause"] = "timeout" if code is None else "exit code %d" % code
    if os.path.exists(report) and code in (0, 3):
        with open(report) as f:
            r = json.load(f)
        record["target_smoothed"] = r.get("target_smoothed")
        record["report_seconds"] = sum(r.get("stage_seconds", {}).values())
    record["written"] = os.path.exists(vtu)
    if code in (0, 3) and os.path.exists(vtu):
        record["min_sj"], record["mean_sj"], record["inverted"], record["hexahedra"] = vtu_hex_quality(vtu)
        record["mesh_volume"] = hexahedra_volume(*read_vtu_hexahedra(vtu))
        record["volume_error"] = record["mesh_volume"] / case["cad_volume"] - 1
    return record


def failures(record, min_scaled_jacobian=None, volume_tolerance=None):
    """Why a case fails --check (empty when it passes; the bounds default to the family's). A case
    that is not sweepable passes when it is refused (exit 1) and nothing is written."""
    min_scaled_jacobian = min_scaled_jacobian if min_scaled_jacobian is not None else MIN_SCALED_JACOBIAN
    volume_tolerance = volume_tolerance if volume_tolerance is not None else VOLUME_TOLERANCE
    if not record["sweepable"]:
        if record["exit_code"] == 1 and not record.get("written"):
            return []
        return ["not sweepable, yet exit code %s%s" % (record["exit_code"], ", a mesh written" if record.get("written") else "")]
    if record["exit_code"] != 0:
        return ["exit code %s (%s): %s" % (record["exit_code"], record["outcome"], record.get("cause", record["message"]))]
    out = []
    if record["inverted"]:
        out.append("%d inverted hexahedra" % record["inverted"])
    if record["min_sj"] < min_scaled_jacobian:
        out.append("min scaled Jacobian %.3f < %.2f" % (record["min_sj"], min_scaled_jacobian))
    if abs(record["volume_error"]) > volume_tolerance:
        out.append("volume %+.2f %% off" % (100 * record["volume_error"]))
    return out


# --------------------------------------------------------------------------
# the family
# --------------------------------------------------------------------------

def generate_one(arguments):
    """Writes one case (in a worker process) and returns its metadata."""
    family_name, folder, index = arguments
    generator = FAMILIES[family_name]
    return generator.make_case(index, os.path.join(folder, generator.case_name(index) + ".off"))


def generate(folder, indices, jobs):
    """Writes the cases into folder (jobs processes, Gmsh in each) and family.json; returns the
    records."""
    os.makedirs(folder, exist_ok=True)
    with concurrent.futures.ProcessPoolExecutor(jobs) as pool:
        records = list(pool.map(generate_one, [(family.__name__.replace("_family", ""), folder, i) for i in indices]))
    with open(os.path.join(folder, "family.json"), "w") as f:
        json.dump(records, f, indent=1)
    return records


def load_cases(folder, indices):
    """The metadata of the cases already in folder (its family.json)."""
    with open(os.path.join(folder, "family.json")) as f:
        by_index = {r["index"]: r for r in json.load(f)}
    missing = [i for i in indices if i not in by_index]
    if missing:
        sys.exit("%s/family.json has no case %s" % (folder, missing[:5]))
    return [by_index[i] for i in indices]


def run_all(sweep_mesh, cases, folder, jobs, timeout, log):
    """Runs sweep_mesh on the cases, `jobs` at a time; returns their records in case order."""
    records = []
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        futures = [pool.submit(run_case, sweep_mesh, c, folder, timeout) for c in cases]
        for future in futures:
            r = future.result()
            records.append(r)
            log("%s: %s%s" % (r["file"], r["outcome"], describe(r)))
    return records


def describe(r):
    """The figures of one record, for the progress lines."""
    if "min_sj" in r:
        return ", %d hexahedra, min SJ %.3f, mean %.3f, %d inverted, volume %+.2f %%, %.1f s" % (
            r["hexahedra"], r["min_sj"], r["mean_sj"], r["inverted"], 100 * r["volume_error"], r["seconds"])
    return " (%s), %.1f s" % (r.get("cause", r["message"]), r["seconds"])


# --------------------------------------------------------------------------
# tables
# --------------------------------------------------------------------------

def percentile(values, q):
    return float(np.percentile(values, q)) if values else float("nan")


def summary_row(name, rs):
    """One row of the table: counts by outcome, min SJ distribution, volume errors, times."""
    n = len(rs)
    meshed = [r for r in rs if "min_sj" in r]
    sj = [r["min_sj"] for r in meshed]
    err = [abs(r["volume_error"]) for r in meshed]
    count = {o: sum(1 for r in rs if r["outcome"] == o) for o in ("ok", "refused", "inverted", "crash", "timeout")}

    def share(k):
        return "%.0f %%" % (100.0 * k / n) if n else ""

    def g(x):
        return "" if x != x else "%.3f" % x
    times = [r["seconds"] for r in rs]
    return "| %s | %d | %d | %d | %d | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.2f | %.1f |" % (
        name, n, count["ok"], count["refused"], count["inverted"], count["crash"] + count["timeout"],
        "%.0f" % percentile([r["hexahedra"] for r in meshed], 50) if meshed else "",
        g(min(sj) if sj else float("nan")), g(percentile(sj, 5)), g(percentile(sj, 25)), g(percentile(sj, 50)),
        share(sum(1 for s in sj if s >= 0.3)), share(sum(1 for s in sj if s >= 0.5)),
        "%.2f %%" % (100 * percentile(err, 50)) if err else "", "%.2f %%" % (100 * percentile(err, 90)) if err else "",
        share(sum(1 for e in err if e <= VOLUME_TOLERANCE)),
        share(sum(1 for r in rs if not failures(r))), percentile(times, 50), max(times))


def tables(records):
    kinds = [k for k in family.KINDS if any(r["kind"] == k for r in records)]
    lines = ["| kind | cases | ok | refused | inverted (exit 3) | crash / timeout | hexahedra, median "
             "| min SJ: min | 5 % | 25 % | median "
             "| min SJ >= 0.3 | >= 0.5 | volume error: median | 90 % | volume within " + "%g %%" % (100 * VOLUME_TOLERANCE) +
             " | meets --check "
             "| time median (s) | max (s) |",
             "|---|" + "---:|" * 18]
    lines.append(summary_row("**all**", records))
    if any(not r["sweepable"] for r in records):
        lines.append(summary_row("all sweepable", [r for r in records if r["sweepable"]]))
    lines += [summary_row(k, [r for r in records if r["kind"] == k]) for k in kinds]
    lines += ["", "Min SJ columns: over the cases with a mesh (exit 0 or 3); the shares (>= 0.3, >= 0.5, volume, "
              "--check) are of all cases, a case without a mesh counting as not meeting them. Volume error: "
              "|volume of the hexahedra / CAD volume - 1| over the meshed cases.", ""]

    causes = {}
    for r in records:
        if r["outcome"] in ("refused", "crash", "timeout"):
            causes.setdefault(r["cause"], []).append(r)
    lines += ["Refusals, crashes and timeouts by cause:", "",
              "| cause | cases | by kind | indices (first 12) | cap rim min angle (deg) | a message |",
              "|---|---:|---|---|---|---|"]
    for cause, rs in sorted(causes.items(), key=lambda kv: (-len(kv[1]), kv[0])):
        by_kind = ", ".join("%s %d" % (k, sum(1 for r in rs if r["kind"] == k)) for k in kinds
                            if any(r["kind"] == k for r in rs))
        message = rs[0]["message"].replace("|", "/")
        rim = [r.get("cap_rim_min_angle_deg", float("nan")) for r in rs]
        lines.append("| %s | %d | %s | %s | %.0f-%.0f | %s |" % (
            cause, len(rs), by_kind, " ".join(str(r["index"]) for r in rs[:12]), min(rim), max(rim),
            message[:160] + ("..." if len(message) > 160 else "")))
    if not causes:
        lines.append("| none | 0 | | | | |")
    low = [r for r in records if r.get("cap_rim_min_angle_deg", 90.0) < 40.0]
    lines += [] if not any("cap_rim_min_angle_deg" in r for r in records) else ["", "Cap rim min angle: the smallest angle between the normals of the two triangles at an edge of "
              "a cap's rim; sweep_mesh splits faces at 40 degrees by default. %d of the %d cases have rim edges "
              "below 40 degrees; of these %d were refused as not sweepable, %d meshed." % (
                  len(low), len(records), sum(1 for r in low if r.get("cause", "").startswith("not sweepable")),
                  sum(1 for r in low if "min_sj" in r))]

    meshed = sorted((r for r in records if "min_sj" in r), key=lambda r: (-r["inverted"], r["min_sj"]))
    lines += ["", "The 10 worst meshed cases (most inverted hexahedra, then lowest min SJ):", "",
              "| index | kind | outcome | hexahedra | min SJ | mean SJ | inverted | volume error | target smoothed | time (s) |",
              "|---:|---|---|---:|---:|---:|---:|---:|---|---:|"]
    for r in meshed[:10]:
        lines.append("| %d | %s | %s | %d | %.3f | %.3f | %d | %+.2f %% | %s | %.1f |" % (
            r["index"], r["kind"], r["outcome"], r["hexahedra"], r["min_sj"], r["mean_sj"], r["inverted"],
            100 * r["volume_error"], "yes" if r.get("target_smoothed") else "no", r["seconds"]))
    return lines


def main():
    global family, MIN_SCALED_JACOBIAN, VOLUME_TOLERANCE, MARKER
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--family", choices=sorted(FAMILIES), default="nonaffine",
                        help="the non-affine sweeps of issue 11 (default) or the CAD parts of issue 10 "
                        "(test/Sweep_mesher_3/checks/cad_family.py: --check bounds 0.2 and 3 %%, parts that are "
                        "not sweepable must be refused)")
    parser.add_argument("--sweep-mesh", help="the sweep_mesh program (default: build/tests/..., else build/release/...)")
    parser.add_argument("--first", type=int, default=0, help="first case index")
    parser.add_argument("--count", type=int, default=200, help="number of case indices")
    parser.add_argument("--indices", help="comma-separated case indices (instead of --first/--count)")
    parser.add_argument("--kinds", help="comma-separated kinds to keep (the family's KINDS)")
    parser.add_argument("--jobs", type=int, default=2, help="cases generated / sweep_mesh runs at a time")
    parser.add_argument("--timeout", type=float, default=120.0, help="seconds per sweep_mesh run")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--keep", help="write the cases, meshes and reports into this folder")
    where.add_argument("--cases", help="reuse the cases (and family.json) already in this folder")
    parser.add_argument("--json", help="write the per-case records here")
    parser.add_argument("--write-results", action="store_true", help="write the section into RESULTS.md")
    parser.add_argument("--label", default="", help="what the binary is, for the section's title")
    parser.add_argument("--note", default="", help="a sentence for the section (how the binary was built)")
    parser.add_argument("--section", default="",
                        help="a name of the RESULTS.md section besides the baseline's (e.g. 'current'), so that both stay")
    parser.add_argument("--check", action="store_true", help="exit 1 unless every case meets the thresholds")
    parser.add_argument("--min-scaled-jacobian", type=float,
                        help="--check's bound on each case's minimum scaled Jacobian (default: the family's, %g or %g)"
                        % (MIN_SCALED_JACOBIAN, cad_family.CHECK_MIN_SCALED_JACOBIAN))
    args = parser.parse_args()
    family = FAMILIES[args.family]
    if args.family == "cad":
        MIN_SCALED_JACOBIAN, VOLUME_TOLERANCE = cad_family.CHECK_MIN_SCALED_JACOBIAN, cad_family.CHECK_VOLUME_TOLERANCE
        MARKER = "<!-- section: cad family -->"

    sweep_mesh = args.sweep_mesh or next((b for b in DEFAULT_BINARIES if os.path.exists(b)), DEFAULT_BINARIES[0])
    if not os.access(sweep_mesh, os.X_OK):
        sys.exit("no sweep_mesh program at %s (--sweep-mesh)" % sweep_mesh)
    indices = list(range(args.first, args.first + args.count))
    if args.indices:
        indices = [int(i) for i in args.indices.split(",")]
    if args.kinds:
        kinds = args.kinds.split(",")
        unknown = set(kinds) - set(family.KINDS)
        if unknown:
            sys.exit("unknown kinds: %s" % ", ".join(sorted(unknown)))
        indices = [i for i in indices if family.kind_of(i) in kinds]

    def log(line):
        print(line, flush=True)

    with tempfile.TemporaryDirectory() as tmp:
        folder = args.cases or args.keep or tmp
        start = time.monotonic()
        if args.cases:
            cases = load_cases(folder, indices)
        else:
            cases = generate(folder, indices, args.jobs)
        generation = time.monotonic() - start
        log("%d cases in %s (%.0f s)" % (len(cases), folder, generation))
        records = run_all(os.path.abspath(sweep_mesh), cases, folder, args.jobs, args.timeout, log)

    if args.json:
        with open(args.json, "w") as f:
            json.dump(records, f, indent=1)
    lines = tables(records)
    print("\n".join(lines))

    if args.write_results:
        command = "/usr/bin/python3 benchmark/Sweep_mesher_3/run_nonaffine_family.py%s --sweep-mesh %s --first %d --count %d%s --jobs %d --write-results" % (
            " --family cad" if args.family == "cad" else "",
            os.path.relpath(sweep_mesh, ROOT) if sweep_mesh.startswith(ROOT) else sweep_mesh, args.first, args.count,
            " --kinds " + args.kinds if args.kinds else "", args.jobs)
        if args.label:
            command += " --label '%s'" % args.label
        if args.note:
            command += " --note '...'"
        generation_times = [c["seconds"] for c in cases if "seconds" in c]
        generation_cpu = [c.get("cpu_seconds", c["seconds"]) for c in cases if "seconds" in c]
        retries = sum(c["retries"] for c in cases)
        heading = ("## sweep_mesh on the CAD part family (issue 10)" if args.family == "cad" else
                   "## sweep_mesh on the non-affine family (issue 11)") + (": " + args.label if args.label else "")
        marker = MARKER if not args.section else MARKER.replace(" -->", ": %s -->" % args.section)
        replace_results_section(os.path.join(HERE, "RESULTS.md"), marker, [
            marker, heading, "",
            "`%s` (from the repository root). %s%s" % (command, args.note + " " if args.note else "", machine_line()), "",
            "Cases: `test/Sweep_mesher_3/checks/%s.py` indices %d-%d%s, %d cases (%s; its docstring "
            "gives the shapes and the parameter ranges), each drawn from `random.Random(index)`, checked (closed, "
            "manifold, outward, triangulated volume within 1 %% of the CAD volume%s; %d redraws in all), %d-%d "
            "triangles, scaled, turned and moved at random. Each is meshed by "
            "`sweep_mesh CASE.off -o CASE.vtu --report CASE.json --quiet` (its defaults, see `sweep_mesh --help`), "
            "%d at a time, timeout %g s; the VTU is read back by VTK and measured by its Verdict; the volume "
            "of the hexahedra (24 tetrahedra each) is compared with the CAD volume (divergence theorem on the OCC "
            "faces). Time: the wall time of the sweep_mesh process. Generation: %s s per case (median wall "
            "time, max %.1f s, %d processes; CPU time median %s s, max %s s)." % (
                family.__name__, indices[0], indices[-1], " of kinds " + args.kinds if args.kinds else "", len(cases),
                ", ".join(family.KINDS), "" if args.family == "cad" else ", sections that do not cut themselves", retries, min(c["triangles"] for c in cases), max(c["triangles"] for c in cases),
                args.jobs, args.timeout, "%.1f" % percentile(generation_times, 50) if generation_times else "?",
                max(generation_times) if generation_times else float("nan"), args.jobs,
                "%.1f" % percentile(generation_cpu, 50) if generation_cpu else "?",
                "%.1f" % max(generation_cpu) if generation_cpu else "?"), ""] + lines + [""])
    if args.check:
        bad = [(r, failures(r, args.min_scaled_jacobian)) for r in records if failures(r, args.min_scaled_jacobian)]
        for r, why in bad:
            print("FAILED: %s: %s" % (r["file"], "; ".join(why)), file=sys.stderr)
        print("%d of %d cases meet the thresholds" % (len(records) - len(bad), len(records)))
        return 1 if bad else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
