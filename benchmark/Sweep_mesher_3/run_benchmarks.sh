#!/usr/bin/env bash
# Builds bench_layers (Release), runs it, measures the peak memory of each size in its own
# process and writes benchmark/Sweep_mesher_3/RESULTS.md.
#
#   benchmark/Sweep_mesher_3/run_benchmarks.sh                 # from anywhere
#   BEFORE_REV=<git revision> benchmark/Sweep_mesher_3/run_benchmarks.sh
#       also builds bench_layers_reference with Inner_layers.h and Hexahedra_from_layers.h of
#       that revision and runs it in the same session, for a before/after table.
#
# Environment: BUILD_DIR (default <root>/build-bench), JOBS (default 1), REPETITIONS (3),
# MIN_TIME (seconds per repetition, 0.2), BEFORE_REV (unset: no comparison).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${BUILD_DIR:-$root/build-bench}
jobs=${JOBS:-1}
repetitions=${REPETITIONS:-3}
min_time=${MIN_TIME:-0.2}
python=/usr/bin/python3
results=$here/RESULTS.md
work=$build/benchmark/Sweep_mesher_3/run
mkdir -p "$work"

reference_include=
if [ -n "${BEFORE_REV:-}" ]; then
  before_commit=$(git -C "$root" rev-parse "$BEFORE_REV")
  reference_include=$work/reference-include
  mkdir -p "$reference_include/CGAL/Sweep_mesher_3"
  for h in Inner_layers.h Hexahedra_from_layers.h; do
    git -C "$root" show "$before_commit:include/CGAL/Sweep_mesher_3/$h" > "$reference_include/CGAL/Sweep_mesher_3/$h"
  done
fi

configure=(cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSWEEP_MESHER_3_BUILD_BENCHMARKS=ON
           "-DSWEEP_MESHER_3_BENCH_REFERENCE_INCLUDE=$reference_include")
"${configure[@]}" > "$work/configure.log"
targets=(bench_layers)
[ -n "$reference_include" ] && targets+=(bench_layers_reference)
for t in "${targets[@]}"; do
  cmake --build "$build" --target "$t" -j"$jobs" > "$work/build-$t.log"
done
bench=$build/benchmark/Sweep_mesher_3/bench_layers
reference=$build/benchmark/Sweep_mesher_3/bench_layers_reference

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
bench_flags=(--benchmark_repetitions="$repetitions" --benchmark_min_time="$min_time" --benchmark_min_warmup_time=0.1
             --benchmark_report_aggregates_only=true --benchmark_format=console)
bench_cmd=("$bench" "${bench_flags[@]}" --benchmark_out="$work/bench.json" --benchmark_out_format=json)
echo "running: ${bench_cmd[*]}"
"${bench_cmd[@]}" | tee "$work/bench.txt"
reference_cmd=()
if [ -n "$reference_include" ]; then
  reference_cmd=("$reference" "${bench_flags[@]}" --benchmark_filter='copy_baseline|compute_layers|assemble_hexahedra|layers_and_hexahedra'
                 --benchmark_out="$work/reference.json" --benchmark_out_format=json)
  echo "running: ${reference_cmd[*]}"
  "${reference_cmd[@]}" | tee "$work/reference.txt"
fi

# Peak memory: one process per size, both stages once.
: > "$work/memory.txt"
for size in 1000 10000 100000 1000000 10000000; do
  /usr/bin/time -v "$bench" --peak_memory=$size > "$work/memory-$size.out" 2> "$work/memory-$size.time"
  if [ -n "$reference_include" ]; then
    /usr/bin/time -v "$reference" --peak_memory=$size > "$work/memory-reference-$size.out" 2> "$work/memory-reference-$size.time"
  fi
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

export ROOT="$root" WORK="$work" RESULTS="$results" LOAD_BEFORE="$load_before" LOAD_AFTER="$load_after"
export BENCH_CMD="${bench_cmd[*]}" REFERENCE_CMD="${reference_cmd[*]:-}" BEFORE_COMMIT="${before_commit:-}"
export CONFIGURE_CMD="${configure[*]}" BUILD_CMD="cmake --build $build --target ${targets[*]} -j$jobs"
export MEMORY_CMD="/usr/bin/time -v $bench --peak_memory=<hexahedra>"
export NPROC="$(nproc)" LSCPU="$(lscpu)" FREE="$(free -h)" UNAME="$(uname -srm)"
export CXX_VERSION="$(c++ --version | head -1)" HEAD_COMMIT="$(git -C "$root" rev-parse HEAD)"
export DIRTY="$(git -C "$root" status --porcelain -- include/CGAL/Sweep_mesher_3/internal/Sweep/Inner_layers.h include/CGAL/Sweep_mesher_3/internal/Sweep/Hexahedra_from_layers.h benchmark/Sweep_mesher_3 | wc -l)"
export THP="$(cat /sys/kernel/mm/transparent_hugepage/enabled 2>/dev/null || echo unknown)"
export BENCHMARK_VERSION="$(dpkg-query -W -f='${Version}' libbenchmark-dev 2>/dev/null || echo unknown)"
export CGAL_VERSION="$(dpkg-query -W -f='${Version}' libcgal-dev 2>/dev/null || echo unknown)"
export EIGEN_VERSION="$(dpkg-query -W -f='${Version}' libeigen3-dev 2>/dev/null || echo unknown)"
export CXX_FLAGS="$(grep -h '^CXX_FLAGS\|^CXX_DEFINES' "$build/benchmark/Sweep_mesher_3/CMakeFiles/bench_layers.dir/flags.make" | tr '\n' ' ')"

"$python" - <<'EOF'
import json, os, re

env = os.environ
work = env["WORK"]
sizes = [1000, 10000, 100000, 1000000, 10000000]

def load(path):
    if not os.path.exists(path):
        return {}
    out = {}
    for b in json.load(open(path))["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        name, size = re.match(r"BM_(\w+)/(\d+)", b["name"]).groups()
        unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
        b["seconds"] = b["real_time"] * unit
        out[(name, int(size))] = b
    return out

after = load(os.path.join(work, "bench.json"))
before = load(os.path.join(work, "reference.json"))

def max_cv(path):
    if not os.path.exists(path):
        return None
    cvs = [(b["real_time"], b["name"]) for b in json.load(open(path))["benchmarks"] if b.get("aggregate_name") == "cv"]
    return max(cvs) if cvs else None

def memory(prefix, size):
    path = os.path.join(work, "memory-%s%d" % (prefix, size))
    if not os.path.exists(path + ".out"):
        return None
    fields = dict(kv.split("=") for kv in open(path + ".out").read().split())
    text = open(path + ".time").read()
    fields["time_maxrss"] = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", text).group(1)) * 1024
    return fields

def si(x):
    for unit, scale in (("G", 1e9), ("M", 1e6), ("k", 1e3)):
        if x >= scale:
            return "%.3g %s" % (x / scale, unit)
    return "%.3g" % x

def t(seconds):
    return "%.3g ms" % (seconds * 1e3) if seconds >= 1e-3 else "%.3g us" % (seconds * 1e6)

def mib(x):
    return "%.1f MiB" % (x / 2**20)

L = []
w = L.append
w("# Sweep_mesher_3 benchmark: inner layers (eq. 27-28) and hexahedron assembly")
w("")
w("Generated by `benchmark/Sweep_mesher_3/run_benchmarks.sh`; do not edit by hand.")
w("Program: `benchmark/Sweep_mesher_3/bench_layers.cpp` (Google Benchmark %s)." % env["BENCHMARK_VERSION"])
w("")
w("## Aim (from the issue)")
w("")
w("At least 20 million inner nodes per second on one core; peak memory within 2x of the output arrays.")
w("")
w("## Machine and build")
w("")
w("- `nproc`: %s; `uname -srm`: %s; transparent huge pages: `%s`" % (env["NPROC"], env["UNAME"], env["THP"]))
lscpu = dict((l.split(":", 1)[0].strip(), l.split(":", 1)[1].strip()) for l in env["LSCPU"].splitlines() if ":" in l)
for key in ("Model name", "CPU(s)", "Thread(s) per core", "Hypervisor vendor", "L1d cache", "L2 cache", "L3 cache", "BogoMIPS"):
    if key in lscpu:
        w("- lscpu %s: %s" % (key, lscpu[key]))
w("- `free -h`:")
w("")
w("```")
w(env["FREE"])
w("```")
w("")
w("- Compiler: %s; CGAL %s; Eigen %s" % (env["CXX_VERSION"], env["CGAL_VERSION"], env["EIGEN_VERSION"]))
w("- Flags of bench_layers: `%s`" % env["CXX_FLAGS"].strip())
w("- Source: HEAD %s%s" % (env["HEAD_COMMIT"], " with uncommitted changes to the measured files" if env["DIRTY"] != "0" else ""))
w("- Load average (1, 5, 15 min) before / after the runs: %s / %s. The machine has 2 cores shared with other work: "
  "figures are medians of repetitions, wall-clock time, one thread." % (env["LOAD_BEFORE"], env["LOAD_AFTER"]))
w("")
w("## Commands")
w("")
w("```")
w(env["CONFIGURE_CMD"])
w(env["BUILD_CMD"])
w(env["BENCH_CMD"])
if env.get("REFERENCE_CMD"):
    w(env["REFERENCE_CMD"])
w(env["MEMORY_CMD"] + "    # one process per size")
w("```")
w("")
w("## Input")
w("")
w("A curved source cap (paraboloid z = 0.2 (u^2 + v^2) over the unit disc) meshed by `make_disc_o_grid` "
  "(n x n block, r rings) and read by `make_cap_quad_mesh`; m intervals; level k's loop nodes are "
  "x_k = R_z(t pi/3) diag(1 + t/2, 1 + t/2, 1) x + (0, 0, 3t), t = k/m, of the source loop nodes; target nodes "
  "are the t = 1 image of the source nodes. Only `compute_layers` and `assemble_hexahedra` are timed; each "
  "iteration writes fresh output arrays (allocation and first touch of their pages included, release not).")
w("")
w("- **inner nodes** = (m - 1)(N - n): nodes placed by the blended map of eq. (27)-(28), inner levels only, loop nodes "
  "(copied from the levels) excluded. N cap nodes, n loop nodes, F cap quads.")
w("- **nodes/s** = inner nodes / time; **hexes/s** = m F / time.")
w("- **copy baseline**: (m + 1) N copies of the source nodes into a fresh `std::vector<Point_3>` (the memory-bandwidth "
  "reference for `compute_layers`); **write baseline**: the same plus m F hexahedra and the boundary quads of trivial "
  "content (reference for both stages). Ratio = stage time / baseline time, same process.")
w("")
w("| hexahedra | m | N | n | F | inner nodes | layer points |")
w("|---:|---:|---:|---:|---:|---:|---:|")
for s in sizes:
    b = after.get(("compute_layers", s))
    if not b:
        continue
    mem = memory("", s)
    w("| %d | %d | %d | %s | %s | %d | %s |" % (b["hexahedra"], b["m"], b["cap_nodes"],
      mem["loop_nodes"] if mem else "?", mem["cap_quads"] if mem else "?", b["inner_nodes"], mem["layer_points"] if mem else "?"))
w("")
w("## Timings (median of %s repetitions)" % (next(iter(after.values()))["repetitions"] if after else "?"))
w("")
w("| hexahedra | inner nodes | compute_layers | nodes/s | x copy baseline | assemble_hexahedra | hexes/s | both stages | nodes/s | hexes/s | x write baseline |")
w("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for s in sizes:
    c, a, both = after.get(("compute_layers", s)), after.get(("assemble_hexahedra", s)), after.get(("layers_and_hexahedra", s))
    copy, write = after.get(("copy_baseline", s)), after.get(("output_write_baseline", s))
    if not (c and a and both and copy and write):
        continue
    nodes, hexes = c["inner_nodes"], c["hexahedra"]
    w("| %d | %d | %s | **%s** | %.2f | %s | %s | %s | **%s** | %s | %.2f |" % (
        hexes, nodes, t(c["seconds"]), si(nodes / c["seconds"]), c["seconds"] / copy["seconds"],
        t(a["seconds"]), si(hexes / a["seconds"]), t(both["seconds"]), si(nodes / both["seconds"]),
        si(hexes / both["seconds"]), both["seconds"] / write["seconds"]))
w("")
cv = max_cv(os.path.join(work, "bench.json"))
if cv:
    w("Largest coefficient of variation of the repetitions' wall-clock times: %.0f%% (%s)." % (100 * cv[0], cv[1].replace("_cv", "")))
    w("")
rows = [s for s in sizes if ("compute_layers", s) in after and ("layers_and_hexahedra", s) in after]
if rows:
    worst_layers = min(after[("compute_layers", s)]["inner_nodes"] / after[("compute_layers", s)]["seconds"] for s in rows)
    worst_both = min(after[("layers_and_hexahedra", s)]["inner_nodes"] / after[("layers_and_hexahedra", s)]["seconds"] for s in rows)
    w("Aim of 20 M inner nodes/s: `compute_layers` alone, slowest size %s nodes/s (%s); both stages together, slowest "
      "size %s nodes/s (%s)." % (si(worst_layers), "met" if worst_layers >= 20e6 else "**missed**",
                                  si(worst_both), "met" if worst_both >= 20e6 else "**missed**"))
    w("")
w("Baselines:")
w("")
w("| hexahedra | copy baseline | layer points/s | write baseline | hexes/s |")
w("|---:|---:|---:|---:|---:|")
for s in sizes:
    copy, write = after.get(("copy_baseline", s)), after.get(("output_write_baseline", s))
    if copy and write:
        w("| %d | %s | %s | %s | %s |" % (copy["hexahedra"], t(copy["seconds"]), si(copy["layer_points_per_second"]),
                                          t(write["seconds"]), si(write["hexahedra"] / write["seconds"])))
w("")
w("## Peak memory (one process per size, both stages once)")
w("")
w("Output arrays = (m + 1) N x %s B (Point_3) + m F x 64 B (hexahedra) + boundary quads x 56 B, at their exact sizes. "
  "Peak = `ru_maxrss` after both stages (`/usr/bin/time -v` \"Maximum resident set size\" agrees within a page or so); "
  "increment = peak - resident set before the stages (input, program and libraries excluded)." % "24")
w("")
w("| hexahedra | output arrays | B/hex | peak RSS | peak B/hex | peak / output | increment | increment B/hex | increment / output | /usr/bin/time max RSS |")
w("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
for s in sizes:
    mem = memory("", s)
    if not mem:
        continue
    hexes, out = int(mem["hexahedra"]), int(mem["output_bytes"])
    peak, inc = int(mem["peak_after"]), int(mem["peak_after"]) - int(mem["rss_before"])
    w("| %d | %s | %.1f | %s | %.1f | %.2f | %s | %.1f | %.2f | %s |" % (
        hexes, mib(out), out / hexes, mib(peak), peak / hexes, peak / out, mib(inc), inc / hexes, inc / out, mib(mem["time_maxrss"])))
w("")
w("At 10^3 and 10^4 hexahedra the process itself (libraries, program, input, ~4-5 MiB) dominates the peak, "
  "so only the increment means something there, and it is page- and heap-granular.")
w("")

if before:
    w("## Before / after")
    w("")
    w("`bench_layers_reference` is the same program built against `Inner_layers.h` and `Hexahedra_from_layers.h` of "
      "revision %s, run right after `bench_layers` (one after the other, not interleaved: on this shared machine "
      "differences below ~20%% are within run-to-run noise; the baseline ratios are the steadier figures). Outputs are bitwise identical: the FNV-1a "
      "checksums of points, cells and boundary quads printed by `--peak_memory` agree at every size: %s." % (
        env["BEFORE_COMMIT"][:12],
        "yes" if all((memory("", s) or {}).get("checksum") == (memory("reference-", s) or {}).get("checksum") for s in sizes) else "**NO**"))
    w("")
    w("| hexahedra | compute_layers before | after | speed-up | x copy baseline before / after | assemble before | after | both stages before | after | nodes/s before / after | peak RSS before / after |")
    w("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for s in sizes:
        keys = ("compute_layers", "assemble_hexahedra", "layers_and_hexahedra", "copy_baseline")
        if not all((k, s) in before and (k, s) in after for k in keys):
            continue
        cb, ca = before[("compute_layers", s)], after[("compute_layers", s)]
        ab, aa = before[("assemble_hexahedra", s)], after[("assemble_hexahedra", s)]
        bb, ba = before[("layers_and_hexahedra", s)], after[("layers_and_hexahedra", s)]
        pb, pa = before[("copy_baseline", s)], after[("copy_baseline", s)]
        mb, ma = memory("reference-", s), memory("", s)
        nodes = ca["inner_nodes"]
        w("| %d | %s | %s | %.2f | %.2f / %.2f | %s | %s | %s | %s | %s / %s | %s / %s |" % (
            ca["hexahedra"], t(cb["seconds"]), t(ca["seconds"]), cb["seconds"] / ca["seconds"],
            cb["seconds"] / pb["seconds"], ca["seconds"] / pa["seconds"], t(ab["seconds"]), t(aa["seconds"]),
            t(bb["seconds"]), t(ba["seconds"]), si(nodes / bb["seconds"]), si(nodes / ba["seconds"]),
            mib(int(mb["peak_after"])) if mb else "?", mib(int(ma["peak_after"])) if ma else "?"))
    w("")

w("## Not measured")
w("")
w("- The earlier stages: cap meshing, `make_cap_quad_mesh`, linking sides, level assembly, the target cap "
  "projection (eq. 15), and `Sweep_mesher_3::mesh()` end to end; mesh writers; quality evaluation.")
w("- Exact or lazy kernels (only `Epick`), other cap topologies (holes, unstructured quads), levels that are "
  "not an affine family, the one-cap fallback of degenerate fits, the error paths.")
w("- Multi-threaded runs, other machines or compilers, `-march=native`; cache-cold input; variance between runs "
  "beyond the repetitions' medians (the machine is shared).")
w("- Releasing the output arrays (paused in the timed loop); memory of the setup's own peak beyond `ru_maxrss`.")
w("")
# Sections written by other scripts (from their marker on) are kept.
kept = ""
if os.path.exists(env["RESULTS"]):
    previous = open(env["RESULTS"]).read()
    marker = previous.find("<!-- section: ")
    if marker >= 0:
        kept = "\n" + previous[marker:]
open(env["RESULTS"], "w").write("\n".join(L) + kept)
print("wrote", env["RESULTS"])
EOF
