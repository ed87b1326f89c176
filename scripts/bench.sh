#!/usr/bin/env bash
# Records one benchmark run for the regression gate (README, "Regression gate").
#
#   scripts/bench.sh --out DIR [--filter REGEX] [--repetitions N] [--sessions S] [--mode time|instructions]
#
# time          every build/bench/wsd_*_bench (the Release build of scripts/setup.sh) in S
#               independent sessions (default 5): a session runs every suite once, in its own
#               process and in a shuffled suite order, with N repetitions (default 4) in random
#               interleaving, CPU time, WSD_THREADS=1 unless set. Every suite process also runs the
#               calibration kernels (bench/calibration.cc, never filtered out), interleaved with its
#               cases. DIR gets one Google Benchmark JSON per suite and session,
#               SUITE.session-K.json. The gate's noise model needs the sessions.
# instructions  every case of wsd_workloads under valgrind --tool=callgrind (single-threaded,
#               deterministic), from a portable build (WSD_NATIVE=OFF: valgrind cannot decode
#               AVX-512) in ${WSD_INSTRUCTIONS_BUILD_DIR:-build-instructions}; N defaults to 1.
#               DIR gets workloads.json (instruction counts in Google Benchmark JSON form).
# Both write DIR/meta.json: mode, commit and dirty flag, compiler, flags, toolchain id, CPU model,
# cores, date, load average. DIR is written whole or not at all; an existing DIR must be an
# earlier bench run (it is replaced). Progress goes to stderr. Exit 0 done, 2 bad usage.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

fail() {
  echo "bench.sh: $*" >&2
  exit 2
}

out="" filter="" repetitions="" sessions=5 mode=time
while [ $# -gt 0 ]; do
  case "$1" in
    --out | --filter | --repetitions | --sessions | --mode)
      [ $# -ge 2 ] || fail "$1: missing value"
      case "$1" in
        --out) out=$2 ;;
        --filter) filter=$2 ;;
        --repetitions) repetitions=$2 ;;
        --sessions) sessions=$2 ;;
        --mode) mode=$2 ;;
      esac
      shift 2
      ;;
    -h | --help)
      sed -n '2,20p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
      exit 0
      ;;
    *) fail "unknown argument '$1' (usage: scripts/bench.sh --out DIR [--filter REGEX] [--repetitions N] [--sessions S] [--mode time|instructions])" ;;
  esac
done
[ -n "$out" ] || fail "--out DIR is required"
case "$mode" in time | instructions) ;; *) fail "--mode: '$mode' is not time or instructions" ;; esac
if [ -z "$repetitions" ]; then
  if [ "$mode" = time ]; then repetitions=4; else repetitions=1; fi
fi
[[ "$repetitions" =~ ^[1-9][0-9]{0,3}$ ]] || fail "--repetitions: '$repetitions' is not an integer in 1 … 9999"
[[ "$sessions" =~ ^[1-9][0-9]?$ ]] || fail "--sessions: '$sessions' is not an integer in 1 … 99"
if [ -n "$filter" ]; then
  { echo | grep -E -- "$filter" >/dev/null; [ $? -le 1 ]; } 2>/dev/null || fail "--filter: '$filter' is not a valid regular expression"
fi
if [ -e "$out" ] && [ ! -f "$out/meta.json" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ]; then
  fail "--out: '$out' exists and is not a bench run (no meta.json); refusing to replace it"
fi

# The tree's state before anything is written (the output folder may lie inside it).
commit=$(git rev-parse HEAD 2>/dev/null || echo unknown)
dirty=false
[ -z "$(git status --porcelain --untracked-files=no 2>/dev/null)" ] || dirty=true
export WSD_THREADS=${WSD_THREADS:-1}

if [ "$mode" = time ]; then
  build=${WSD_BUILD_DIR:-build}
  bash scripts/setup.sh
else
  command -v valgrind >/dev/null || fail "valgrind not found: install the Debian package valgrind (scripts/setup.sh does)"
  build=${WSD_INSTRUCTIONS_BUILD_DIR:-build-instructions}
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
  if [ ! -f "$build/build.ninja" ]; then
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DWSD_NATIVE=OFF -DWSD_BUILD_TESTS=OFF >/dev/null
  else
    cmake "$build" >/dev/null
  fi
  cmake --build "$build" --target wsd_workloads -- -j"$(nproc)" >&2
fi

mkdir -p "$(dirname "$out")"
staging=$(mktemp -d "${out%/}.tmp.XXXXXX")
trap 'rm -rf "$staging"' EXIT

if [ "$mode" = time ]; then
  suites=()
  for binary in "$build"/bench/wsd_*_bench; do
    [ -x "$binary" ] || continue
    listed=$("$binary" --benchmark_list_tests ${filter:+--benchmark_filter="($filter)|^BM_Calibration"} 2>/dev/null) || continue
    grep -q '^BM_CalibrationThroughput$' <<<"$listed" || continue  # not a suite of this tree (a stale binary)
    [ -z "$filter" ] || grep -qv '^BM_Calibration' <<<"$listed" || continue
    suites+=("$binary")
  done
  [ ${#suites[@]} -gt 0 ] || fail "no benchmark suites in $build/bench${filter:+ with cases matching '$filter'} (build with WSD_BUILD_BENCH=ON)"
  selection=${filter:+--benchmark_filter=($filter)|^BM_Calibration}
  for ((session = 1; session <= sessions; ++session)); do
    mapfile -t order < <(printf '%s\n' "${suites[@]}" | shuf)
    for binary in "${order[@]}"; do
      suite=$(basename "$binary")
      echo "bench.sh: session $session/$sessions: $suite ($repetitions repetitions)" >&2
      "$binary" --benchmark_repetitions="$repetitions" --benchmark_enable_random_interleaving=true \
        --benchmark_min_time=0.02 ${selection:+"$selection"} \
        --benchmark_out="$staging/$suite.session-$session.json" --benchmark_out_format=json >&2
    done
  done
else
  mapfile -t cases < <("$build/bench/wsd_workloads" --list)
  for name in "${cases[@]}"; do
    if [ -n "$filter" ] && ! grep -qE -- "$filter" <<<"$name"; then continue; fi
    for ((i = 0; i < repetitions; ++i)); do
      echo "bench.sh: callgrind $name ($((i + 1))/$repetitions)" >&2
      profile="$staging/$name.$i.callgrind"
      valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file="$profile" \
        "$build/bench/wsd_workloads" --case "$name" >/dev/null 2>"$staging/valgrind.log" ||
        { cat "$staging/valgrind.log" >&2; fail "valgrind failed on workload '$name'"; }
      count=$(awk '/^(summary|totals):/ {print $2; exit}' "$profile")
      [ -n "$count" ] || fail "no instruction total in the callgrind profile of '$name'"
      echo "$name $i $count" >>"$staging/counts.txt"
      rm -f "$profile"
    done
  done
  [ -f "$staging/counts.txt" ] || fail "--filter: '$filter' matches no workload ($("$build/bench/wsd_workloads" --list | tr '\n' ' '))"
  rm -f "$staging/valgrind.log"
fi

/usr/bin/python3 tools/gate/record_meta.py --mode "$mode" --build "$build" --commit "$commit" --dirty "$dirty" \
  --repetitions "$repetitions" --sessions "$sessions" --filter "$filter" --staging "$staging"
rm -rf "$out"
mv "$staging" "$out"
trap - EXIT
echo "bench.sh: wrote $out ($mode mode)" >&2
