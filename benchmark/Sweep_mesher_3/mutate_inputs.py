#!/usr/bin/env python3
"""Malformed-input campaign through sweep_mesh (issue 15).

Mutates small well-formed solids in every format that is read (a unit box as OFF, OBJ, ASCII and
binary STL, ASCII and binary PLY, plus the bundled extruded disc files) and runs sweep_mesh on each
mutant, ideally an AddressSanitizer + UBSan build (scripts/run_sanitizers.sh leaves one in
build/sanitizers/sweep_mesh). Mutations: byte flips, truncation, huge header counts, NaN
coordinates, out-of-range indices, keyword typos, trailing bytes.

Outcomes counted:
  crash             killed by a signal, or an exit status other than 0, 1, 2 and 3
  sanitizer report  AddressSanitizer, LeakSanitizer or UBSan printed a report
  hang              still running after --timeout seconds
  refused           exit 1 with one line naming the file
  refused, bad message  exit 1 with several lines, or without the file name
  accepted malformed    exit 0 or 3 on a mutant that is malformed by construction (every kind but
                    byte flips), or on a byte flip that is not known to leave the file well formed
  accepted well formed  exit 0 or 3 on a byte flip that leaves the file well formed: the line keeps
                    its tokens but a coordinate that is still a finite decimal or a face index
                    that is still a vertex's, or the flip is in a comment, a name, a binary float
                    or the 80-byte STL header
Every "accepted malformed", crash, hang and bad message is kept in --keep for inspection.

  python3 benchmark/Sweep_mesher_3/mutate_inputs.py --sweep-mesh build/sanitizers/sweep_mesh --count 10000
"""
import argparse
import collections
import json
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

BOX_POINTS = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
BOX_FACES = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
             (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]


def box_files():
    """The unit box in every format: name -> (bytes, kind) with kind text or binary."""
    P, F = BOX_POINTS, BOX_FACES
    off = "OFF\n# unit box\n8 12 0\n" + "".join("%g %g %g\n" % p for p in P) + "".join("3 %d %d %d\n" % f for f in F)
    obj = "# unit box\n" + "".join("v %g %g %g\n" % p for p in P) + "".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in F)
    stl = "solid box\n" + "".join(
        "facet normal 0 0 0\nouter loop\n" + "".join("vertex %g %g %g\n" % P[i] for i in f) + "endloop\nendfacet\n"
        for f in F) + "endsolid box\n"
    bstl = b"binary box" + b" " * 70 + struct.pack("<I", len(F))
    for f in F:
        bstl += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *P[i]) for i in f) + struct.pack("<H", 0)
    header = ("ply\nformat %s 1.0\ncomment unit box\nelement vertex 8\nproperty float x\nproperty float y\n"
              "property float z\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n")
    ply = header % "ascii" + "".join("%g %g %g\n" % p for p in P) + "".join("3 %d %d %d\n" % f for f in F)
    bply = (header % "binary_little_endian").encode() + b"".join(struct.pack("<3f", *p) for p in P) + \
        b"".join(struct.pack("<B3i", 3, *f) for f in F)
    return {"box.off": (off.encode(), "text"), "box.obj": (obj.encode(), "text"), "box_ascii.stl": (stl.encode(), "text"),
            "box_binary.stl": (bstl, "binary"), "box_ascii.ply": (ply.encode(), "text"), "box_binary.ply": (bply, "binary")}


def bundled_files():
    d = os.path.join(ROOT, "test/Sweep_mesher_3/data/solids")
    out = {}
    for name in ("extruded_disc.off", "extruded_disc.obj", "extruded_disc.ply", "extruded_disc_ascii.stl",
                 "extruded_disc_binary.stl"):
        with open(os.path.join(d, name), "rb") as f:
            out[name] = (f.read(), "binary" if "binary" in name else "text")
    return out


def ext_of(name):
    return name.rsplit(".", 1)[1]


def binary_float_ranges(name, data):
    """Byte ranges of a binary file where any value is well formed (float payload, STL header)."""
    if name.endswith(".stl"):
        n = struct.unpack_from("<I", data, 80)[0]
        return [(0, 80)] + [(84 + 50 * i, 84 + 50 * i + 50) for i in range(n)]
    start = data.index(b"end_header\n") + len(b"end_header\n")
    return [(start, start + 12 * 8)]  # the 8 vertices of the box: three floats each


# ---------------------------------------------------------------- mutations

NUMBER = re.compile(rb"-?\d+(?:\.\d+)?(?:e-?\d+)?")


def header_count_spans(name, data):
    """(start, end) of the counts in the header, where a huge count is malformed by construction."""
    ext = ext_of(name)
    if ext == "off":
        m = re.search(rb"\n(\d+) (\d+) (\d+)\n", data)
        return [m.span(1), m.span(2)]
    if ext == "ply":
        return [m.span(1) for m in re.finditer(rb"element \w+ (\d+)", data)]
    return []


def keyword_spans(name, data):
    ext = ext_of(name)
    words = {"off": [rb"OFF"], "obj": [rb"^v(?= )", rb"^f(?= )"],
             "stl": [rb"solid", rb"facet", rb"normal", rb"outer", rb"loop", rb"vertex", rb"endloop", rb"endfacet",
                     rb"endsolid"],
             "ply": [rb"^ply", rb"format", rb"ascii", rb"binary_little_endian", rb"element", rb"property", rb"list",
                     rb"uchar", rb"float", rb"vertex_indices", rb"end_header"]}[ext]
    limit = data.index(b"end_header") + 10 if ext == "ply" else len(data)
    spans = []
    for w in words:
        spans += [m.span() for m in re.finditer(w, data[:limit], re.M)]
    return spans


def coordinate_spans(name, data):
    """Spans of the vertex coordinates in a text file."""
    ext = ext_of(name)
    spans, pos = [], 0
    vertices_left = 0 if ext in ("off", "ply") else -1  # -1: vertex lines are told by their keyword
    counts_seen = False
    for line in data.split(b"\n"):
        words = line.split()
        numbers = [(pos + m.start(), pos + m.end()) for m in NUMBER.finditer(line)]
        if ext == "off" and not counts_seen and len(words) == 3 and words[0].isdigit():
            counts_seen, vertices_left = True, int(words[0])
        elif ext == "ply" and line.startswith(b"element vertex "):
            vertices_left = -2 - int(words[2])  # the vertices start after end_header
        elif ext == "ply" and line == b"end_header":
            vertices_left = -2 - vertices_left
        elif vertices_left > 0 and len(words) == 3:
            spans += numbers
            vertices_left -= 1
        elif (ext == "obj" and words[:1] == [b"v"]) or (ext == "stl" and words[:1] == [b"vertex"]):
            spans += numbers
        pos += len(line) + 1
    return spans


def index_spans(name, data):
    """Spans of the face indices in a text file (the numbers after the count of a face line)."""
    ext = ext_of(name)
    spans, pos = [], 0
    seen_header = ext != "ply"
    for i, line in enumerate(data.split(b"\n")):
        words = line.split()
        if ext == "ply" and line == b"end_header":
            seen_header = True
        elif seen_header and ((ext in ("off", "ply") and len(words) == 4 and words[0] == b"3" and i > 2)
                              or (ext == "obj" and words[:1] == [b"f"])):
            spans += [(pos + m.start(), pos + m.end()) for m in NUMBER.finditer(line)][1:]
        pos += len(line) + 1
    return spans


SPANS = {}  # file name -> (coordinate spans, index spans)
DECIMAL = re.compile(rb"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")


def text_flip_well_formed(name, data, out, p):
    """Whether a byte flip at p leaves a text file well formed: the line keeps its tokens but
    one, which was a coordinate and is still a finite decimal, or was a face index and is still an
    index of a vertex, or the flip is inside a comment or a name."""
    ext = ext_of(name)
    start = data.rfind(b"\n", 0, p) + 1
    end = data.find(b"\n", p)
    end = len(data) if end < 0 else end
    line, new_line = data[start:end], out[start:end + (1 if out[p:p + 1] == b"\n" else 0)]
    if b"\n" in new_line:
        return False  # the line is split in two
    if ext in ("off", "obj"):  # a comment runs from '#' to the end of the line, wherever it starts
        line, new_line = line.split(b"#")[0], new_line.split(b"#")[0]
        if not line.strip():
            return True  # inside a comment line
    if ext == "ply" and line.startswith(b"comment ") and p - start >= 8:
        return True
    if ext == "stl" and (line.startswith(b"solid ") or line.startswith(b"endsolid ")) and p - start > line.index(b" ") \
            and len(new_line.split()) >= 2:
        return True  # the solid's name
    old_words, new_words = line.split(), new_line.split()
    if ext == "obj" and old_words[:1] == [b"v"] and new_words[:1] == [b"v"] and len(new_words) in (4, 5, 7, 8):
        # v x y z [w | r g b [a]]: a number split in two is a weight
        return all(DECIMAL.match(w) and abs(float(w)) < 1e300 for w in new_words[1:])
    if len(old_words) != len(new_words):
        return False
    changed = [k for k in range(len(old_words)) if old_words[k] != new_words[k]]
    if len(changed) != 1:
        return len(changed) == 0  # only blanks changed
    k = changed[0]
    word_start = start + [m.start() for m in re.finditer(rb"\S+", line)][k]
    if name not in SPANS:
        SPANS[name] = (coordinate_spans(name, data), index_spans(name, data))
    in_spans = lambda spans: any(a <= word_start < b for a, b in spans)
    normal = ext == "stl" and old_words[0] == b"facet" and k >= 2  # normals are read and ignored
    if in_spans(SPANS[name][0]) or normal:
        return bool(DECIMAL.match(new_words[k])) and abs(float(new_words[k])) < 1e300
    if in_spans(SPANS[name][1]) and new_words[k].isdigit():
        nv = 8 if name.startswith("box") else 608
        i = int(new_words[k])
        return (1 <= i <= nv) if ext == "obj" else (0 <= i < nv)
    return False


def mutate(name, data, kind, rng):
    """One mutant: (bytes, mutation kind, well_formed_by_construction)."""
    ext = ext_of(name)
    choices = ["flip", "flip", "truncate", "trailing", "huge_count"]
    if kind == "text":
        choices += ["nan"]
    if not (kind == "binary" and ext == "stl"):  # the 80-byte header of a binary STL file is free text
        choices += ["typo"]
    if ext != "stl":  # STL has no indices
        choices += ["index"]
    if kind == "text" and not header_count_spans(name, data):
        choices.remove("huge_count")
    what = rng.choice(choices)
    if what == "flip":
        p = rng.randrange(len(data))
        new = rng.choice([rng.randrange(256), ord(rng.choice("0123456789")), ord(rng.choice(" \t\n")),
                          ord(rng.choice("-.eE+#xX")), ord(rng.choice("abcdefghijklmnopqrstuvwxyz"))])
        if new == data[p]:
            new = (new + 1) % 256
        old = data[p]
        out = data[:p] + bytes([new]) + data[p + 1:]
        if kind == "binary":
            well = any(a <= p < b for a, b in binary_float_ranges(name, data))
            if ext == "ply":  # a header comment is free text
                line_start = data.rfind(b"\n", 0, p) + 1
                well = well or (data.startswith(b"comment ", line_start) and p - line_start >= 8 and new != ord("\n"))
        else:
            well = text_flip_well_formed(name, data, out, p)
        # a digit flip in a binary STL facet count or a PLY header count is not well formed
        if kind == "binary" and ext == "stl" and 80 <= p < 84:
            well = False
        return out, "byte flip", well
    if what == "truncate":
        cut = rng.randrange(1, max(2, int(len(data) * 0.95)))
        return data[:cut], "truncation", False
    if what == "trailing":
        tail = rng.choice([b"garbage 1 2 3\n", b"\x00\x01\x02", b"xyz", bytes(rng.randrange(256) for _ in range(7)) + b"z",
                           b"endsolid\n" if ext == "stl" else b"3 0 1 2\n"])
        if ext == "obj" and tail == b"3 0 1 2\n":
            tail = b"f 1 2\n"  # a face of two vertices: malformed too
        return data + tail, "trailing bytes", False
    if what == "typo":
        spans = keyword_spans(name, data)
        a, b = rng.choice(spans)
        word = data[a:b]
        k = rng.randrange(len(word))
        typo = rng.choice([word[:k] + word[k + 1:], word[:k] + b"x" + word[k:], word[:k] + bytes([word[k] ^ 0x04]) + word[k + 1:]])
        ply_types = {b"char", b"uchar", b"short", b"ushort", b"int", b"uint", b"float", b"double", b"int8", b"uint8",
                     b"int16", b"uint16", b"int32", b"uint32", b"float32", b"float64"}
        if typo.lower() == word.lower() or not typo or typo in ply_types:  # "uchar" less its u is a type too
            typo = word + b"q"
        return data[:a] + typo + data[b:], "keyword typo", False
    if what == "nan":
        a, b = rng.choice(coordinate_spans(name, data))
        return data[:a] + rng.choice([b"nan", b"-nan", b"inf", b"-inf", b"1e999", b"NaN"]) + data[b:], "NaN coordinate", False
    if what == "index":
        if kind == "binary":  # binary PLY: an index of the first face
            start = data.index(b"end_header\n") + 11 + 12 * 8
            p = start + 1 + 4 * rng.randrange(3) + 13 * rng.randrange(12)
            value = rng.choice([8, 9, 4000000000 - 2 ** 32, -1, 2 ** 31 - 1, -2 ** 31])
            return data[:p] + struct.pack("<i", value) + data[p + 4:], "index out of range", False
        a, b = rng.choice(index_spans(name, data))
        nv = 8 if name.startswith("box") else 608
        big = [str(nv + (1 if ext == "obj" else 0)).encode(), b"4294967296", b"18446744073709551616", b"1e300",
               b"99999999999999999999999"]
        big += [b"-1"] if ext != "obj" else [b"0", b"-" + str(nv + 1).encode()]
        return data[:a] + rng.choice(big) + data[b:], "index out of range", False
    # huge counts
    value = rng.choice([10 ** 8, 2 ** 32 - 1, 2 ** 31, 2 ** 64 - 1, 10 ** 12])
    if kind == "binary" and ext == "stl":
        return data[:80] + struct.pack("<I", value % 2 ** 32 or 1) + data[84:], "huge count", False
    a, b = rng.choice(header_count_spans(name, data))
    return data[:a] + str(value).encode() + data[b:], "huge count", False


# ---------------------------------------------------------------- running

SANITIZER = re.compile(r"ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:|UndefinedBehaviorSanitizer")


def run(sweep_mesh, path, out_dir, timeout):
    output = os.path.join(out_dir, "out.vtu")
    start = time.time()
    try:
        p = subprocess.run([sweep_mesh, path, "-o", output, "--quiet"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return "hang", "", time.time() - start
    err = p.stderr.decode("utf-8", "replace")
    wrote = os.path.exists(output)
    if wrote:
        os.remove(output)
    if SANITIZER.search(err):
        return "sanitizer report", err, time.time() - start
    if p.returncode < 0 or p.returncode not in (0, 1, 2, 3):
        return "crash", err, time.time() - start
    if p.returncode == 1:
        lines = err.strip("\n").split("\n")
        good = len(lines) == 1 and lines[0].startswith("sweep_mesh: " + path) and not wrote
        return ("refused" if good else "refused, bad message"), err, time.time() - start
    if p.returncode == 2:
        return "crash", err, time.time() - start  # a usage error: sweep_mesh was called wrongly
    return "accepted", err, time.time() - start


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sweep-mesh", default=os.path.join(ROOT, "build/sanitizers/sweep_mesh"))
    ap.add_argument("--count", type=int, default=10000)
    ap.add_argument("--seed", type=int, default=15)
    ap.add_argument("--timeout", type=float, default=120)
    ap.add_argument("--keep", default="mutants_kept", help="where the mutants worth a look are copied")
    ap.add_argument("--json", default="", help="write the counts here")
    args = ap.parse_args()

    rng = random.Random(args.seed)
    bases = {**box_files(), **bundled_files()}
    names = sorted(bases)
    counts = collections.Counter()
    by_kind = collections.defaultdict(collections.Counter)
    os.makedirs(args.keep, exist_ok=True)
    work = tempfile.mkdtemp(prefix="sweep_mutants_")
    start = time.time()
    slowest = 0.0
    for i in range(args.count):
        name = rng.choice(names)
        data, kind = bases[name]
        mutant, mutation, well_formed = mutate(name, data, kind, rng)
        path = os.path.join(work, "m%05d_%s" % (i, name))
        with open(path, "wb") as f:
            f.write(mutant)
        outcome, err, seconds = run(args.sweep_mesh, path, work, args.timeout)
        slowest = max(slowest, seconds)
        if outcome == "accepted":
            outcome = "accepted well formed" if well_formed else "accepted malformed"
        counts[outcome] += 1
        by_kind[mutation][outcome] += 1
        if outcome not in ("refused", "accepted well formed"):
            shutil.copy(path, args.keep)
            with open(os.path.join(args.keep, os.path.basename(path) + ".txt"), "w") as f:
                f.write("%s (%s)\n%s" % (outcome, mutation, err))
        os.remove(path)
        if (i + 1) % 500 == 0:
            print("%d mutants, %.0f s: %s" % (i + 1, time.time() - start, dict(counts)), flush=True)
    shutil.rmtree(work, ignore_errors=True)
    total = time.time() - start
    print("\n%d mutants of %d files in %.0f s (slowest run %.1f s), sweep_mesh = %s" %
          (args.count, len(names), total, slowest, args.sweep_mesh))
    outcomes = ["crash", "sanitizer report", "hang", "refused, bad message", "accepted malformed", "refused",
                "accepted well formed"]
    print("| mutation | " + " | ".join(outcomes) + " |")
    print("|---" * (len(outcomes) + 1) + "|")
    for mutation in sorted(by_kind):
        print("| %s | " % mutation + " | ".join(str(by_kind[mutation][o]) for o in outcomes) + " |")
    print("| **all** | " + " | ".join(str(counts[o]) for o in outcomes) + " |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"mutants": args.count, "seconds": total, "counts": counts,
                       "by_mutation": {k: dict(v) for k, v in by_kind.items()}}, f, indent=1)
    bad = sum(counts[o] for o in outcomes[:5])
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
