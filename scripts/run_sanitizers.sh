#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer (clang) on the input path and one sweep:
#  1. the read_solid() harness (test/Sweep_mesher_3/fuzz/read_solid_fuzzer.cpp) built as a libFuzzer
#     target, run once on each seed of the committed corpus, then fuzzed for SWEEP_FUZZ_SECONDS
#     (60 by default) with every single allocation above 64 MB counted as a finding;
#  2. sweep_mesh built with the same sanitizers, meshing examples/Sweep_mesher_3/data/toothed_prism.off
#     (exit 0) and refusing two hostile files (exit 1, one line).
# Any sanitizer report, crash, timeout or unexpected exit status fails the script. Measured on the
# 2-core machine: the fuzzer builds in 68 s alone (201 s beside other builds), sweep_mesh in 561 s
# beside them; the whole script took 13.8 min so, with 60 s of fuzzing.
# Longer fuzzing (not in CI):  SWEEP_FUZZ_SECONDS=1800 bash scripts/run_sanitizers.sh --fuzz-only
set -euo pipefail
cd "$(dirname "$0")/.."
out=${SWEEP_SANITIZER_DIR:-build/sanitizers}
fuzz_seconds=${SWEEP_FUZZ_SECONDS:-60}
fuzz_only=0; [[ "${1:-}" == "--fuzz-only" ]] && fuzz_only=1
mkdir -p "$out"
cxx=${SWEEP_SANITIZER_CXX:-clang++}
common=(-std=c++17 -g -O1 -fno-omit-frame-pointer -fno-sanitize-recover=all -Iinclude -I/usr/include/eigen3)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

start=$SECONDS
"$cxx" "${common[@]}" -fsanitize=fuzzer,address,undefined -DSWEEP_MESHER_3_LIBFUZZER \
  test/Sweep_mesher_3/fuzz/read_solid_fuzzer.cpp -o "$out/read_solid_fuzzer" -lgmp -lmpfr > "$out/build_fuzzer.log" 2>&1 \
  || { cat "$out/build_fuzzer.log"; echo "sanitizers: FAILED to build read_solid_fuzzer"; exit 1; }
echo "sanitizers: read_solid_fuzzer built in $((SECONDS - start)) s"

# Each seed once (libFuzzer runs the files it is given as arguments).
"$out/read_solid_fuzzer" -malloc_limit_mb=64 -timeout=10 test/Sweep_mesher_3/fuzz/corpus/* > "$out/seeds.log" 2>&1 \
  || { cat "$out/seeds.log"; echo "sanitizers: FAILED on a seed of the corpus"; exit 1; }
echo "sanitizers: $(ls test/Sweep_mesher_3/fuzz/corpus | wc -l) seeds read without a finding"

rm -rf "$out/corpus" "$out/artifacts"; mkdir -p "$out/corpus" "$out/artifacts"
cp test/Sweep_mesher_3/fuzz/corpus/* "$out/corpus/"
start=$SECONDS
"$out/read_solid_fuzzer" -max_total_time="$fuzz_seconds" -malloc_limit_mb=64 -rss_limit_mb=1024 -timeout=10 \
  -max_len=4096 -print_final_stats=1 -artifact_prefix="$out/artifacts/" "$out/corpus" > "$out/fuzz.log" 2>&1 \
  || { tail -60 "$out/fuzz.log"; echo "sanitizers: FAILED: libFuzzer found an input, in $out/artifacts/"; exit 1; }
echo "sanitizers: libFuzzer ran $((SECONDS - start)) s, $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$out/fuzz.log" | grep -o '[0-9]*$') inputs, no finding"
(( fuzz_only )) && exit 0

start=$SECONDS
"$cxx" "${common[@]}" -fsanitize=address,undefined examples/Sweep_mesher_3/sweep_mesh.cpp -o "$out/sweep_mesh" \
  -lgmp -lmpfr > "$out/build_sweep_mesh.log" 2>&1 \
  || { cat "$out/build_sweep_mesh.log"; echo "sanitizers: FAILED to build sweep_mesh"; exit 1; }
echo "sanitizers: sweep_mesh built in $((SECONDS - start)) s"
start=$SECONDS
"$out/sweep_mesh" examples/Sweep_mesher_3/data/toothed_prism.off -o "$out/toothed_prism.vtu" --quiet > "$out/sweep.log" 2>&1 \
  || { cat "$out/sweep.log"; echo "sanitizers: FAILED: sweep_mesh on toothed_prism.off"; exit 1; }
echo "sanitizers: sweep_mesh meshed toothed_prism.off in $((SECONDS - start)) s without a finding"
printf 'ply\nformat ascii 1.0\nproperty double x\nend_header\n' > "$out/property_first.ply"
printf 'OFF\n0 100000000 0\n' > "$out/huge_count.off"
for hostile in "$out/property_first.ply" "$out/huge_count.off"; do
  status=0; "$out/sweep_mesh" "$hostile" -o "$out/hostile.vtu" --quiet 2> "$out/hostile.log" || status=$?
  if [[ $status -ne 1 || $(wc -l < "$out/hostile.log") -ne 1 || -e "$out/hostile.vtu" ]]; then
    cat "$out/hostile.log"; echo "sanitizers: FAILED: sweep_mesh on $hostile exited $status"; exit 1
  fi
done
echo "sanitizers: sweep_mesh refused 2 hostile files in one line each, no output"
