#!/usr/bin/env bash
# Records one benchmark run for the regression gate (README, "Regression gate").
#
#   scripts/bench.sh --out DIR [--filter REGEX] [--repetitions N] [--sessions S] [--mode time|instructions]
#   scripts/bench.sh --out DIR --baseline-build BUILD [--filter REGEX] [--repetitions N] [--pairs P]
#
# time          every build/bench/wsd_*_bench (the Release build of scripts/setup.sh) in S
#               independent sessions (default 5): a session runs every suite once, in its own
#               process and in a shuffled suite order, with N repetitions (default 4) in random
#               interleaving, CPU time, WSD_THREADS=1 unless set. Every suite process also runs the
#               calibration kernels (bench/calibration.cc, never filtered out), interleaved with its
#               cases. DIR gets one Google Benchmark JSON per suite and session,
#               SUITE.session-K.json. The gate's noise model needs the sessions.
# paired time   with --baseline-build BUILD (the Release build folder of the baseline's tree): the
#               baseline's and this tree's suite processes alternate, one case at a time. A pilot
#               process of this build times one iteration of every case and fixes its plan
#               (tools/gate/case_plan.py: a warm-up, then up to 3 repetitions, one
#               iteration of a slower case; N repetitions for every case with --repetitions N). In
#               each of P rounds (default 10) every case of both builds runs in a baseline
#               process and in a current process back to back (which goes first alternates from
#               round to round; the cases are shuffled), no calibration kernel (the pairing shares
#               the machine state). DIR gets baseline/ and current/, two time-mode runs marked as
#               one paired run (meta.json "pairing", "plan"), SUITE.session-K.case-J.json for round K
#               and case J; scripts/gate.sh DIR/baseline DIR/current tests the pairs.
# instructions  every case of wsd_workloads under valgrind --tool=callgrind (single-threaded,
#               deterministic), from a portable build (WSD_NATIVE=OFF: valgrind cannot decode
#               AVX-512) in ${WSD_INSTRUCTIONS_BUILD_DIR:-build-instructions}; N defaults to 1.
#               DIR gets workloads.json (instruction counts in Google Benchmark JSON form) and
#               the profiles, CASE.K.callgrind.gz (the gate attributes a change to functions).
# All write DIR/meta.json (in paired mode one per run): mode, commit and dirty flag, compiler,
# flags, toolchain id, CPU model, cores, date, load average (at the end and sampled during the
# run). DIR is written whole or not at all (through a fresh staging folder DIR.tmp.XXXXXX, removed on
# every exit path, Ctrl-C and SIGTERM included); an existing DIR must be empty or an earlier bench
# run, which holds the marker DIR/.wsd-owned "wsd-owned: bench" (docs/limits.md, "Folders wsd
# owns"); only then is it replaced. Each option is given at most once. Progress goes to stderr.
# Exit 0 done, 2 bad usage.
set -euo pipefail
caller=$PWD  # relative --out and --baseline-build paths are the caller's, not the repository's
cd "$(dirname "${BASH_SOURCE[0]}")/.."

fail() {
  echo "bench.sh: $*" >&2
  exit 2
}

usage="scripts/bench.sh --out DIR [--filter REGEX] [--repetitions N] [--sessions S | --baseline-build BUILD [--pairs P]] [--mode time|instructions]"
out="" filter="" repetitions="" sessions="" mode=time baseline_build="" pairs="" given=" "
while [ $# -gt 0 ]; do
  case "$1" in
    --out | --filter | --repetitions | --sessions | --mode | --baseline-build | --pairs)
      [ $# -ge 2 ] || fail "$1: missing value"
      case "$given" in *" $1 "*) fail "$1: given twice (each option at most once)" ;; esac
      given="$given$1 "
      case "$1" in
        --out) out=$2 ;;
        --filter) filter=$2 ;;
        --repetitions) repetitions=$2 ;;
        --sessions) sessions=$2 ;;
        --mode) mode=$2 ;;
        --baseline-build) baseline_build=$2 ;;
        --pairs) pairs=$2 ;;
      esac
      shift 2
      ;;
    -h | --help)
      sed -n '2,36p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
      exit 0
      ;;
    *) fail "unknown argument '$1' (usage: $usage)" ;;
  esac
done
[ -n "$out" ] || fail "--out DIR is required"
case "$out" in /*) ;; *) out=$caller/$out ;; esac
case "$baseline_build" in "" | /*) ;; *) baseline_build=$caller/$baseline_build ;; esac
if [ -L "$out" ] || { [ -e "$out" ] && [ ! -d "$out" ]; }; then
  fail "--out: '$out' is a symlink or not a folder; refusing to replace it"
fi
case "$mode" in time | instructions) ;; *) fail "--mode: '$mode' is not time or instructions" ;; esac
if [ -n "$baseline_build" ]; then
  [ "$mode" = time ] || fail "--baseline-build: a paired run is a time-mode run (not --mode $mode)"
  [ -z "$sessions" ] || fail "--sessions: a paired run has rounds of pairs (--pairs), not sessions"
  [ -f "$baseline_build/CMakeCache.txt" ] && [ -d "$baseline_build/bench" ] ||
    fail "--baseline-build: '$baseline_build' is not a build folder (no CMakeCache.txt and bench/)"
  baseline_build=$(cd "$baseline_build" && pwd)
  pairs=${pairs:-10}
  [[ "$pairs" =~ ^[1-9][0-9]?$ ]] || fail "--pairs: '$pairs' is not an integer in 1 … 99"
else
  [ -z "$pairs" ] || fail "--pairs: only a paired run (--baseline-build BUILD) has pairs"
fi
if [ -z "$repetitions" ] && [ -z "$baseline_build" ]; then
  if [ "$mode" = instructions ]; then repetitions=1; else repetitions=4; fi
fi
sessions=${sessions:-5}
[ -z "$repetitions" ] || [[ "$repetitions" =~ ^[1-9][0-9]{0,3}$ ]] ||
  fail "--repetitions: '$repetitions' is not an integer in 1 … 9999"
[[ "$sessions" =~ ^[1-9][0-9]?$ ]] || fail "--sessions: '$sessions' is not an integer in 1 … 99"
if [ -n "$filter" ]; then
  { echo | grep -E -- "$filter" >/dev/null; [ $? -le 1 ]; } 2>/dev/null || fail "--filter: '$filter' is not a valid regular expression"
fi
marker_line="wsd-owned: bench"
if [ -e "$out" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ] &&
  { [ -L "$out/.wsd-owned" ] || [ ! -f "$out/.wsd-owned" ] || [ "$(head -n 1 "$out/.wsd-owned")" != "$marker_line" ]; }; then
  fail "--out: '$out' is not empty and is not a bench run (no .wsd-owned marker \"$marker_line\"); refusing to replace it"
fi

# "COMMIT DIRTY" of the source tree of build folder $1 (this tree while it is not configured), taken
# before anything is written (the output folder may lie inside the tree).
tree_state() {
  local source=. dirty=false commit
  [ ! -f "$1/CMakeCache.txt" ] || source=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$1/CMakeCache.txt")
  commit=$(git -C "$source" rev-parse HEAD 2>/dev/null) || { echo "unknown false"; return; }
  [ -z "$(git -C "$source" status --porcelain --untracked-files=no 2>/dev/null)" ] || dirty=true
  echo "$commit $dirty"
}
if [ "$mode" = time ]; then build=${WSD_BUILD_DIR:-build}; else build=${WSD_INSTRUCTIONS_BUILD_DIR:-build-instructions}; fi
read -r commit dirty < <(tree_state "$build")
[ -z "$baseline_build" ] || read -r baseline_commit baseline_dirty < <(tree_state "$baseline_build")
export WSD_THREADS=${WSD_THREADS:-1}

if [ "$mode" = time ]; then
  bash scripts/setup.sh
else
  command -v valgrind >/dev/null || fail "valgrind not found: install the Debian package valgrind (scripts/setup.sh does)"
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
  # -g: file:line in the profiles for the gate's attribution (GCC's -g leaves the code unchanged).
  if [ ! -f "$build/build.ninja" ]; then
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DWSD_NATIVE=OFF -DWSD_BUILD_TESTS=OFF -DCMAKE_CXX_FLAGS=-g >/dev/null
  else
    cmake -DCMAKE_CXX_FLAGS=-g "$build" >/dev/null
  fi
  cmake --build "$build" --target wsd_workloads -- -j"$(nproc)" >&2
fi

mkdir -p "$(dirname "$out")"
staging=$(mktemp -d "${out%/}.tmp.XXXXXX")
trap 'rm -rf "$staging"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM HUP

# Suite SUITE's cases (not the calibration kernels) matching the filter, one per line; nothing for a
# binary that is not a suite of a tree with calibration kernels (a stale binary).
list_cases() {
  local listed
  listed=$("$1" --benchmark_list_tests ${filter:+--benchmark_filter="($filter)|^BM_Calibration"} 2>/dev/null) || return 0
  grep -q '^BM_CalibrationThroughput$' <<<"$listed" || return 0
  grep -v '^BM_Calibration' <<<"$listed" || true
}

# One suite process of a paired run: case $3 of binary $1 alone, written to $2, with Google
# Benchmark arguments $4 … (the case's plan).
run_case() {
  local binary=$1 output=$2 name=$3 pattern
  shift 3
  pattern=$(sed 's/[][\.*^$+?(){}|]/\\&/g' <<<"$name")
  "$binary" "$@" --benchmark_filter="^$pattern\$" --benchmark_out="$output" --benchmark_out_format=json \
    >/dev/null 2>"$staging/run.log" || { cat "$staging/run.log" >&2; fail "$(basename "$binary") failed on case '$name' ($binary)"; }
}

if [ -n "$baseline_build" ]; then
  case_suites=() case_names=()
  for binary in "$build"/bench/wsd_*_bench; do
    [ -x "$binary" ] || continue
    suite=$(basename "$binary")
    mapfile -t current_cases < <(list_cases "$binary")
    baseline_cases=()
    [ ! -x "$baseline_build/bench/$suite" ] || mapfile -t baseline_cases < <(list_cases "$baseline_build/bench/$suite")
    for name in "${current_cases[@]}"; do
      if printf '%s\n' "${baseline_cases[@]}" | grep -qxF -- "$name"; then
        case_suites+=("$suite") case_names+=("$name")
      else
        echo "bench.sh: $suite/$name is not a case of the baseline build: not measured" >&2
      fi
    done
    for name in "${baseline_cases[@]}"; do
      printf '%s\n' "${current_cases[@]}" | grep -qxF -- "$name" ||
        echo "bench.sh: $suite/$name is not a case of this build: not measured" >&2
    done
  done
  [ ${#case_names[@]} -gt 0 ] ||
    fail "no case common to $build/bench and $baseline_build/bench${filter:+ matching '$filter'} (build both with WSD_BUILD_BENCH=ON)"
  mkdir "$staging/baseline" "$staging/current" "$staging/pilot"
  plans=()
  for j in "${!case_names[@]}"; do
    suite=${case_suites[$j]} name=${case_names[$j]}
    echo "bench.sh: pilot $((j + 1))/${#case_names[@]}: $suite/$name" >&2
    run_case "$build/bench/$suite" "$staging/pilot/case-$j.json" "$name" --benchmark_repetitions=1 --benchmark_min_time=0.01
    case_plan=$(/usr/bin/python3 tools/gate/case_plan.py "$staging/pilot/case-$j.json" $repetitions) ||
      fail "no plan for case '$name' from its pilot process ($suite)"
    read -r case_repetitions min_time warmup seconds <<<"$case_plan"
    plans[j]="--benchmark_repetitions=$case_repetitions --benchmark_min_time=$min_time --benchmark_min_warmup_time=$warmup"
    printf '%s\t%s\t%s\t%s\t%s\n' "$suite/$name" "$seconds" "$case_repetitions" "$min_time" "$warmup" >>"$staging/plan.tsv"
  done
  rm -rf "$staging/pilot"
  for ((round = 1; round <= pairs; ++round)); do
    cut -d' ' -f1 /proc/loadavg >>"$staging/load.txt"
    mapfile -t order < <(seq 0 $((${#case_names[@]} - 1)) | shuf)
    for j in "${order[@]}"; do
      suite=${case_suites[$j]} name=${case_names[$j]}
      file="$suite.session-$round.case-$j.json"
      echo "bench.sh: round $round/$pairs: $suite/$name" >&2
      read -ra plan <<<"${plans[j]}"
      if (((round + j) % 2)); then
        run_case "$build/bench/$suite" "$staging/current/$file" "$name" "${plan[@]}"
        run_case "$baseline_build/bench/$suite" "$staging/baseline/$file" "$name" "${plan[@]}"
      else
        run_case "$baseline_build/bench/$suite" "$staging/baseline/$file" "$name" "${plan[@]}"
        run_case "$build/bench/$suite" "$staging/current/$file" "$name" "${plan[@]}"
      fi
    done
  done
  cut -d' ' -f1 /proc/loadavg >>"$staging/load.txt"
  rm -f "$staging/run.log"
elif [ "$mode" = time ]; then
  suites=()
  for binary in "$build"/bench/wsd_*_bench; do
    if [ -x "$binary" ] && [ -n "$(list_cases "$binary")" ]; then suites+=("$binary"); fi
  done
  [ ${#suites[@]} -gt 0 ] || fail "no benchmark suites in $build/bench${filter:+ with cases matching '$filter'} (build with WSD_BUILD_BENCH=ON)"
  selection=${filter:+--benchmark_filter=($filter)|^BM_Calibration}
  for ((session = 1; session <= sessions; ++session)); do
    cut -d' ' -f1 /proc/loadavg >>"$staging/load.txt"
    mapfile -t order < <(printf '%s\n' "${suites[@]}" | shuf)
    for binary in "${order[@]}"; do
      suite=$(basename "$binary")
      echo "bench.sh: session $session/$sessions: $suite ($repetitions repetitions)" >&2
      "$binary" --benchmark_repetitions="$repetitions" --benchmark_enable_random_interleaving=true \
        --benchmark_min_time=0.02 ${selection:+"$selection"} \
        --benchmark_out="$staging/$suite.session-$session.json" --benchmark_out_format=json >&2
    done
  done
  cut -d' ' -f1 /proc/loadavg >>"$staging/load.txt"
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
      gzip -n "$profile"
    done
  done
  [ -f "$staging/counts.txt" ] || fail "--filter: '$filter' matches no workload ($("$build/bench/wsd_workloads" --list | tr '\n' ' '))"
  rm -f "$staging/valgrind.log"
fi

if [ -n "$baseline_build" ]; then
  pairing=$(cat /proc/sys/kernel/random/uuid)
  for role in baseline current; do
    if [ $role = baseline ]; then set -- "$baseline_build" "$baseline_commit" "$baseline_dirty"; else set -- "$build" "$commit" "$dirty"; fi
    cp "$staging/load.txt" "$staging/$role/load.txt"
    cp "$staging/plan.tsv" "$staging/$role/plan.tsv"
    /usr/bin/python3 tools/gate/record_meta.py --mode time --build "$1" --commit "$2" --dirty "$3" \
      --repetitions "${repetitions:-0}" --sessions "$pairs" --filter "$filter" --staging "$staging/$role" \
      --pairing "$pairing" --role $role
  done
  rm "$staging/load.txt" "$staging/plan.tsv"
else
  /usr/bin/python3 tools/gate/record_meta.py --mode "$mode" --build "$build" --commit "$commit" --dirty "$dirty" \
    --repetitions "$repetitions" --sessions "$sessions" --filter "$filter" --staging "$staging"
fi
printf '%s\n%s\n' "$marker_line" "This folder was written by scripts/bench.sh; a later bench run may replace it." >"$staging/.wsd-owned"
rm -rf "$out"
mv "$staging" "$out"
trap - EXIT INT TERM HUP
if [ -n "$baseline_build" ]; then
  echo "bench.sh: wrote $out/baseline and $out/current (one paired run; gate: scripts/gate.sh $out/baseline $out/current)" >&2
else
  echo "bench.sh: wrote $out ($mode mode)" >&2
fi
