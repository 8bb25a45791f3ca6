#!/usr/bin/env bash
# sweep_mesh end to end: every refusal exits 1 with its message, writes no output and leaves the
# input unchanged; bad usage exits 2; a good solid exits 0 and its mesh is read back by meshio.
set -u
sweep_mesh=$1; data=$2; scratch=$3; python=$4
rm -rf "$scratch"; mkdir -p "$scratch"
failures=0
fail() { echo "FAILED: $*" >&2; failures=$((failures + 1)); }

expect_refusal() { # file, expected exit status, phrase of the message
  local input=$1 status=$2 phrase=$3
  local before=""; [[ -f "$input" ]] && before=$(sha256sum < "$input")
  "$sweep_mesh" "$input" -o "$scratch/out.vtu" --report "$scratch/out.json" --quiet 2> "$scratch/stderr"
  local got=$?
  [[ $got -eq $status ]] || fail "$(basename "$input"): exit status $got, expected $status"
  grep -qF -- "$phrase" "$scratch/stderr" || fail "$(basename "$input"): message lacks '$phrase': $(cat "$scratch/stderr")"
  [[ $(wc -l < "$scratch/stderr") -eq 1 ]] || fail "$(basename "$input"): the message is not one line: $(cat "$scratch/stderr")"
  [[ -e "$scratch/out.vtu" || -e "$scratch/out.json" ]] && fail "$(basename "$input"): an output file was written"
  ls "$scratch" | grep -q "tmp" && fail "$(basename "$input"): a temporary file was left"
  [[ -z "$before" || "$before" == "$(sha256sum < "$input")" ]] || fail "$(basename "$input"): the input was modified"
  rm -f "$scratch"/out.*
}

expect_refusal "$data/does_not_exist.off" 1 "no such file"
expect_refusal "$data/empty.off" 1 "the surface is empty"
expect_refusal "$data/garbage.off" 1 "line 1: the file does not start with the keyword OFF"
expect_refusal "$data/nan_coordinate.off" 1 "non-finite number"
expect_refusal "$data/open_box.off" 1 "4 border edges"
expect_refusal "$data/nonmanifold_edge.off" 1 "1 non-manifold edge"
expect_refusal "$data/self_intersecting.off" 1 "the surface intersects itself"
expect_refusal "$data/degenerate_face.off" 1 "1 degenerate face"
expect_refusal "$data/two_components.off" 1 "2 connected components"
expect_refusal "$data/sphere.off" 1 "no pair of opposite faces is joined by mappable linking sides"
# Hostile input (issue 15): one of each class CGAL 5.5's readers crashed on, accepted or allocated
# gigabytes for; each refused in one line naming the file, the line (or byte) and the problem.
hostile=$scratch/hostile; mkdir -p "$hostile"
printf 'ply\nformat ascii 1.0\nproperty double x\nend_header\n' > "$hostile/property_first.ply"
expect_refusal "$hostile/property_first.ply" 1 "property_first.ply: line 3: 'property' before any 'element'"
printf 'OFF\n0 100000000 0\n' > "$hostile/huge_count.off"
expect_refusal "$hostile/huge_count.off" 1 "line 2: the header declares 100000000 faces, but the file has room for at most 0"
sed "s/^3 0 3 2$/3 0 3 18446744073709551616/" "$data/inward_box.off" > "$hostile/index_2_64.off"
grep -q 18446744073709551616 "$hostile/index_2_64.off" || fail "index_2_64.off: the mutation did not apply"
expect_refusal "$hostile/index_2_64.off" 1 "a vertex index '18446744073709551616' is too large"
sed 's/^endloop$/enloop/' "$data/extruded_disc_ascii.stl" > "$hostile/enloop.stl"
expect_refusal "$hostile/enloop.stl" 1 "enloop.stl: line 7: expected 'endloop'"
{ cat "$data/extruded_disc_binary.stl"; printf 'trailing'; } > "$hostile/trailing.stl"
expect_refusal "$hostile/trailing.stl" 1 "trailing.stl: byte 80: the header declares"
sed '3s/.*/1.0.0 0 2.0/' "$data/extruded_disc.off" > "$hostile/number.off"
expect_refusal "$hostile/number.off" 1 "number.off: line 3: '1.0.0' is not a number"
rm -rf "$hostile"

cp "$data/extruded_disc.off" "$scratch/disc.xyz"
expect_refusal "$scratch/disc.xyz" 1 "unknown format"
rm -f "$scratch/disc.xyz"

# Bad usage: exit 2.
"$sweep_mesh" > /dev/null 2>&1; [[ $? -eq 2 ]] || fail "no argument: exit status not 2"
"$sweep_mesh" "$data/extruded_disc.off" --size -1 > /dev/null 2>&1; [[ $? -eq 2 ]] || fail "--size -1: exit status not 2"
"$sweep_mesh" "$data/extruded_disc.off" --source-near 1,2 > /dev/null 2>&1; [[ $? -eq 2 ]] || fail "--source-near 1,2: exit status not 2"
"$sweep_mesh" "$data/extruded_disc.off" --size-at 1,2,3 > "$scratch/stderr" 2>&1; [[ $? -eq 2 ]] || fail "--size-at 1,2,3: exit status not 2"
grep -q "expects x,y,z,h" "$scratch/stderr" || fail "--size-at 1,2,3: no message naming x,y,z,h"
"$sweep_mesh" "$data/extruded_disc.off" --size-at 0,0,0,0 > /dev/null 2>&1; [[ $? -eq 2 ]] || fail "--size-at with h = 0: exit status not 2"
"$sweep_mesh" "$data/extruded_disc.off" --size-grading -1 > /dev/null 2>&1; [[ $? -eq 2 ]] || fail "--size-grading -1: exit status not 2"
"$sweep_mesh" "$data/extruded_disc.off" --target-smoothing sometimes > "$scratch/stderr" 2>&1; [[ $? -eq 2 ]] || fail "--target-smoothing sometimes: exit status not 2"
grep -q "expects never, when-needed or always" "$scratch/stderr" || fail "--target-smoothing sometimes: no message naming the choices"
"$sweep_mesh" "$data/extruded_disc.off" --optimize sometimes > "$scratch/stderr" 2>&1; [[ $? -eq 2 ]] || fail "--optimize sometimes: exit status not 2"
grep -q "optimize expects never, when-needed or always" "$scratch/stderr" || fail "--optimize sometimes: no message naming the choices"
"$sweep_mesh" "$data/extruded_disc.off" --band-pairing nearest > "$scratch/stderr" 2>&1; [[ $? -eq 2 ]] || fail "--band-pairing nearest: exit status not 2"
grep -q "band-pairing expects affine, closest or better" "$scratch/stderr" || fail "--band-pairing nearest: no message naming the choices"
"$sweep_mesh" --help | grep -q -- "--band-pairing P" || fail "--help does not explain --band-pairing"
"$sweep_mesh" --help | grep -q -- "--optimize P" || fail "--help does not explain --optimize"
"$sweep_mesh" --help | grep -q -- "--sharp-angle" || fail "--help does not explain --sharp-angle"
"$sweep_mesh" --help | grep -q -- "--size-at x,y,z,h" || fail "--help does not explain --size-at"

# An assembly (several inputs): -o is needed, the cap hints and the face and picture outputs are
# not taken; a missing part is refused naming its file, with nothing written.
parts=$(dirname "$0")/../../../examples/Sweep_mesher_3/data/assemblies/box_tower
"$sweep_mesh" "$parts/part1.off" "$parts/part2.off" > "$scratch/stderr" 2>&1; [[ $? -eq 2 ]] || fail "assembly without -o: exit status not 2"
grep -q "an assembly (several inputs) needs -o OUTPUT" "$scratch/stderr" || fail "assembly without -o: message: $(cat "$scratch/stderr")"
"$sweep_mesh" "$parts/part1.off" "$parts/part2.off" -o "$scratch/a.vtu" --source-near 0,0,0 > "$scratch/stderr" 2>&1
[[ $? -eq 2 ]] || fail "assembly with --source-near: exit status not 2"
grep -q "not taken for an assembly" "$scratch/stderr" || fail "assembly with --source-near: message: $(cat "$scratch/stderr")"
"$sweep_mesh" "$parts/part1.off" "$parts/part2.off" -o "$scratch/a.vtu" --faces "$scratch/f.vtu" > /dev/null 2>&1
[[ $? -eq 2 ]] || fail "assembly with --faces: exit status not 2"
"$sweep_mesh" "$parts/part1.off" "$parts/part2.off" -o "$scratch/a.vtu" --picture "$scratch/a.png" --picture-cut > /dev/null 2>&1
[[ $? -eq 2 ]] || fail "assembly with --picture-cut: exit status not 2"
"$sweep_mesh" "$parts/part1.off" "$data/does_not_exist.off" -o "$scratch/a.vtu" --quiet 2> "$scratch/stderr"
[[ $? -eq 1 ]] || fail "assembly with a missing part: exit status not 1"
grep -q "does_not_exist.off.*no such file" "$scratch/stderr" || fail "assembly with a missing part: message: $(cat "$scratch/stderr")"
[[ -e "$scratch/a.vtu" ]] && fail "assembly with a missing part: an output file was written"
"$sweep_mesh" --help | grep -q -- "Several inputs are the parts of an assembly" || fail "--help does not explain assemblies"

# The paper's example 5 (convex source, target with concavities) without the target smoothing:
# refused, naming the node that leaves the target and the remedy; nothing written.
paper=$(dirname "$0")/../../../examples/Sweep_mesher_3/data/paper
"$sweep_mesh" "$paper/convex_to_concave.off" --size 0.105 --target-smoothing never -o "$scratch/c5.vtu" --quiet 2> "$scratch/stderr"
[[ $? -eq 1 ]] || fail "convex_to_concave --target-smoothing never: exit status not 1"
grep -q "outside the target cap.*the target needs smoothing" "$scratch/stderr" || fail "convex_to_concave --target-smoothing never: message: $(cat "$scratch/stderr")"
[[ -e "$scratch/c5.vtu" ]] && fail "convex_to_concave --target-smoothing never: an output file was written"

# Good solids: an inward box (reoriented) and a binary STL, meshed and read back by meshio.
"$sweep_mesh" "$data/inward_box.off" -o "$scratch/box.msh" --report "$scratch/box.json" > "$scratch/stdout" 2>&1
[[ $? -eq 0 ]] || fail "inward_box.off: exit status not 0: $(cat "$scratch/stdout")"
grep -q "reoriented" "$scratch/stdout" || fail "inward_box.off: the output does not say the surface was reoriented"
"$sweep_mesh" "$data/extruded_disc_binary.stl" -o "$scratch/disc.mesh" --report "$scratch/disc.json" --quiet
[[ $? -eq 0 ]] || fail "extruded_disc_binary.stl: exit status not 0"
# A tube's wall is an annular band: its pairing is in the report, the one asked for.
"$sweep_mesh" "$data/tilted_tube.off" -o "$scratch/tube.vtu" --report "$scratch/tube.json" --band-pairing closest --quiet
[[ $? -eq 0 ]] || fail "tilted_tube.off --band-pairing closest: exit status not 0"
grep -q '"band_correspondence": "closest in space"' "$scratch/tube.json" || fail "tilted_tube.off --band-pairing closest: not in the report"
grep -q '"band_correspondence": ""' "$scratch/box.json" || fail "inward_box.off: a band correspondence without an annular band"
# Graded: small elements at a corner of the box's source cap (the paper's example 7).
"$sweep_mesh" "$data/inward_box.off" -o "$scratch/graded.vtu" --report "$scratch/graded.json" --size 0.125 \
  --size-at 0,0,0,0.02 --size-grading 0.3 --source-near 0.5,0.5,0 --target-near 0.5,0.5,1 --quiet
[[ $? -eq 0 ]] || fail "inward_box.off --size-at: exit status not 0"
"$python" - "$scratch" <<'PY' || fail "read back"
import json, sys, meshio
scratch = sys.argv[1]
graded, box = json.load(open(f"{scratch}/graded.json")), json.load(open(f"{scratch}/box.json"))
assert graded["source_cap_quadrilaterals"] > 64, graded["source_cap_quadrilaterals"]
assert graded["source_cap_min_scaled_jacobian"] >= 0.3 and graded["source_cap_mean_scaled_jacobian"] >= 0.85, graded
for name in ("box.msh", "disc.mesh", "graded.vtu"):
    mesh = meshio.read(f"{scratch}/{name}")
    report = json.load(open(f"{scratch}/{name.split('.')[0]}.json"))
    hexes = sum(len(b.data) for b in mesh.cells if b.type == "hexahedron")
    assert hexes == report["hexahedra"] > 0, (name, hexes, report["hexahedra"])
    assert len(mesh.points) == report["vertices"], (name, len(mesh.points), report["vertices"])
    assert report["inverted"] == 0, name
    print(f"{name}: {hexes} hexahedra, {len(mesh.points)} points, as the report says")
PY
# --faces: the input triangles with their face and role, read back by meshio. A chamfered nut:
# 9 faces (6 walls, one composite bore, the two caps), each role present; a stepped pin (refused):
# the faces at sharp edges, every role -1, and no mesh.
parts="$data/../cad_parts"
"$sweep_mesh" "$parts/hex_nut_chamfered.off" -o "$scratch/nut.vtu" --faces "$scratch/nut_faces.vtu" --quiet
[[ $? -eq 0 ]] || fail "hex_nut_chamfered.off --faces: exit status not 0"
"$sweep_mesh" "$parts/stepped_pin.off" -o "$scratch/pin.vtu" --faces "$scratch/pin_faces.vtu" --quiet 2> "$scratch/stderr"
[[ $? -eq 1 ]] || fail "stepped_pin.off --faces: exit status not 1"
[[ -e "$scratch/pin.vtu" ]] && fail "stepped_pin.off --faces: a mesh was written"
"$python" - "$scratch" <<'PY' || fail "--faces read back"
import sys, meshio, numpy as np
scratch = sys.argv[1]
nut = meshio.read(f"{scratch}/nut_faces.vtu")
face, role = nut.cell_data["FaceId"][0], nut.cell_data["Role"][0]
assert nut.cells[0].type == "triangle" and len(nut.cells[0].data) == 5362, len(nut.cells[0].data)
assert len(set(face.tolist())) == 9, sorted(set(face.tolist()))
assert sorted(set(role.tolist())) == [0, 1, 2], sorted(set(role.tolist()))
assert len(set(face[role == 1].tolist())) == 1 and len(set(face[role == 2].tolist())) == 1
pin = meshio.read(f"{scratch}/pin_faces.vtu")
assert len(set(pin.cell_data["FaceId"][0].tolist())) == 5 and set(pin.cell_data["Role"][0].tolist()) == {-1}
print("--faces: nut 9 faces with roles 0, 1, 2; refused pin 5 faces, roles -1")
PY

# The report's stage times: one key per stage, a stage that ran more than once (the filleted-top
# nut retries three times and optimizes twice) with its total, equal to the sum of its stage lines.
"$sweep_mesh" "$parts/nut_filleted_top.off" -o "$scratch/nut.vtu" --report "$scratch/nut.json" > "$scratch/nut.txt" 2>&1
[[ $? -eq 0 ]] || fail "nut_filleted_top: exit status not 0"
"$python" - "$scratch/nut.json" "$scratch/nut.txt" <<'PY' || fail "nut_filleted_top: the report's stage times"
import json, re, sys
pairs = json.load(open(sys.argv[1]), object_pairs_hook=lambda p: p)
stages = dict(pairs)["stage_seconds"]
names = [name for name, _ in stages]
assert len(names) == len(set(names)), names
lines = {}
for line in open(sys.argv[2]):
    m = re.match(r"^(\S.*?)\s{2,}(\d+\.\d+) s", line)
    if m:
        lines.setdefault(m.group(1), []).append(float(m.group(2)))
assert len(lines["retry"]) >= 2 and len(lines["optimize"]) >= 2, lines
for name, seconds in stages:
    assert abs(seconds - sum(lines[name])) <= 0.002 * len(lines[name]), (name, seconds, lines[name])
print("report: %d stages, each once; retry %d times, optimize %d times, totals as the stage lines" %
      (len(names), len(lines["retry"]), len(lines["optimize"])))
PY

# --threads: the parallel stages give the same mesh, byte for byte, on one thread and on two
# (the spring: inner layers, closed-band turns, quality; the bent block with --optimize always:
# the optimizer's passes; the gear: its twelve teeth swept at once after the hub; the block array
# triangulated one by one: the imprint's contact checks), and the same report but for the times
# and the thread count.
paper="$data/../../../../examples/Sweep_mesher_3/data/paper"
assemblies="$data/../../../../examples/Sweep_mesher_3/data/assemblies"
for case in "spring:$paper/spring.off --size 0.04" "bent:$data/bent_block_two_holes.off --optimize always" \
            "gear:$assemblies/gear/part*.off --size 0.07" "array:$assemblies/block_array_not_imprinted/part*.off"; do
  name=${case%%:*}; arguments=${case#*:}
  for threads in 1 2; do
    # shellcheck disable=SC2086
    "$sweep_mesh" $arguments -o "$scratch/${name}_$threads.vtu" --report "$scratch/${name}_$threads.json" --threads $threads --quiet
    [[ $? -eq 0 ]] || fail "$name --threads $threads: exit status not 0"
  done
  cmp -s "$scratch/${name}_1.vtu" "$scratch/${name}_2.vtu" || fail "$name: the meshes made on 1 and 2 threads differ"
  "$python" - "$scratch/${name}_1.json" "$scratch/${name}_2.json" <<'PY' || fail "$name: the reports on 1 and 2 threads differ"
import json, sys
one, two = (json.load(open(f)) for f in sys.argv[1:3])
assert one["threads"] == 1 and two["threads"] == 2, (one["threads"], two["threads"])
for r in (one, two):
    for timing in ("stage_seconds", "threads", "optimization_seconds", "output"):
        r.pop(timing, None)
assert one == two, [k for k in one if one[k] != two.get(k)]
assert one["hexahedra"] > 1000 and one["inverted"] == 0, one["hexahedra"]
print(sys.argv[1], "and", sys.argv[2], ": the same figures,", one["hexahedra"], "hexahedra")
PY
done
# Progress: on a terminal (a pseudo-terminal from util-linux's script) the inner layers show a bar
# that reaches 100 % and the long stages of the program say they run; piped, stderr stays empty;
# the mesh is the same byte for byte.
spring_arguments="$paper/spring.off --size 0.04 --threads 1"
script -q -e -c "$sweep_mesh $spring_arguments -o $scratch/spring_tty.vtu" "$scratch/tty.log" > /dev/null
[[ $? -eq 0 ]] || fail "progress: the run on a terminal did not exit 0"
grep -qF "project and sweep [" "$scratch/tty.log" || fail "progress: no bar for the inner layers on a terminal"
grep -qF "] 100 %" "$scratch/tty.log" || fail "progress: the bar does not reach 100 %"
grep -qF "write ..." "$scratch/tty.log" || fail "progress: the write stage is not announced"
cmp -s "$scratch/spring_tty.vtu" "$scratch/spring_1.vtu" || fail "progress: the mesh made on a terminal differs"
# shellcheck disable=SC2086
"$sweep_mesh" $spring_arguments -o "$scratch/spring_piped.vtu" > "$scratch/stdout" 2> "$scratch/stderr"
[[ -s "$scratch/stderr" ]] && fail "progress: stderr not empty when it is not a terminal: $(head -c 200 "$scratch/stderr")"
grep -q $'\r' "$scratch/stdout" && fail "progress: a carriage return in the piped stage lines"
grep -qF "project and sweep" "$scratch/stdout" || fail "progress: the stage lines are missing when piped"
script -q -e -c "$sweep_mesh $spring_arguments -o $scratch/spring_quiet.vtu --quiet" "$scratch/quiet.log" > /dev/null
grep -qF "project and sweep" "$scratch/quiet.log" && fail "progress: output with --quiet"
echo "progress: bar on a terminal, nothing when piped or --quiet, the same mesh"

expect_usage_error() { # arguments..., then the expected phrase
  local phrase=${*: -1}
  "$sweep_mesh" "${@:1:$#-1}" > /dev/null 2> "$scratch/stderr"
  [[ $? -eq 2 ]] || fail "$*: exit status not 2"
  grep -qF -- "$phrase" "$scratch/stderr" || fail "$*: message lacks '$phrase': $(head -1 "$scratch/stderr")"
}
expect_usage_error "$data/inward_box.off" -o "$scratch/x.vtu" --threads 0 "--threads expects an integer from 1 to 1024, not '0'"
expect_usage_error "$data/inward_box.off" -o "$scratch/x.vtu" --threads 1.5 "--threads expects an integer from 1 to 1024, not '1.5'"

if [[ $failures -eq 0 ]]; then echo "sweep_mesh_cli: all checks passed"; else echo "sweep_mesh_cli: $failures check(s) failed"; exit 1; fi
