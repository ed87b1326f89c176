#!/usr/bin/env bash
# Short libFuzzer runs of every reader of fuzz/ (docs/limits.md, "Fuzzing"): the clang ASan + UBSan
# build of scripts/asan-configure.sh (shared with scripts/sanitize.sh), then each target
# from its seed corpus fuzz/corpus/<target>/ (read only; new inputs go to <build>/corpus/<target>/)
# for ${WSD_FUZZ_SECONDS:-40} seconds, or for exactly ${WSD_FUZZ_RUNS} inputs when that is set.
# A crash, sanitizer report, hang or oracle failure fails the script (exit 1) and leaves the input
# in <build>/findings/<target>/: fix the reader and commit the input to fuzz/regressions/<target>/
# (ctest replays it). Usage: scripts/fuzz.sh [TARGET...]  (robot_file urdf experiment_config scene mixture_json meta_json density_file)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(robot_file urdf experiment_config scene mixture_json meta_json density_file)
source scripts/asan-configure.sh
build_dir=$asan_build_dir
cmake --build "$build_dir" --target "${targets[@]/#/wsd_fuzz_}" -- -j"$(nproc)"

if [ -n "${WSD_FUZZ_RUNS:-}" ]; then budget=(-runs="$WSD_FUZZ_RUNS"); else budget=(-max_total_time="${WSD_FUZZ_SECONDS:-40}"); fi
# malloc_context_size=0: no allocation stack is recorded per malloc (a profile of the robot-file
# target spent 29 % in ASan's stack depot, which grew to 1 GB over 3000 inputs: yaml-cpp's
# recursion gives every allocation a new stack); a report still shows the faulting access's stack,
# and a finding is replayed with the default options to see where its memory came from.
# quarantine_size_mb=16: freed memory is held back 16 MB deep instead of 256 MB, far more than one
# input of at most 4 KB allocates, so a use after free within an input is still caught, without
# touching fresh pages for every allocation. Together: 33-100 -> about 1000 inputs/s.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:malloc_context_size=0:quarantine_size_mb=16}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for target in "${targets[@]}"; do
  mkdir -p "$build_dir/corpus/$target" "$build_dir/findings/$target"
  log="$build_dir/findings/$target.log"
  # -timeout: one input may take 30 s of wall-clock time (the slowest seed, dexterity_paths.yaml,
  # builds a task plane: 3 s of CPU under ASan, 30 s on a machine loaded 5-fold); -rss_limit_mb:
  # the resource guards keep every accepted input far below it.
  if "$build_dir/fuzz/wsd_fuzz_$target" "${budget[@]}" -max_len=4096 -timeout=30 -rss_limit_mb=2048 \
      -artifact_prefix="$build_dir/findings/$target/" -print_final_stats=1 \
      "$build_dir/corpus/$target" "fuzz/corpus/$target" >"$log" 2>&1; then
    result=ok
  else
    result="FAILED (input in $build_dir/findings/$target/, log $log)"
    status=1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  seconds=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  echo "wsd fuzz: $target: ${runs:-?} executions in ${seconds:-?} s: $result" >&2
done
exit $status
