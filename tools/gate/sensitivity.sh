#!/usr/bin/env bash
# Measures the paired time gate's false alarms and sensitivity (docs/gate.md, "The sensitivity measurement").
#
#   tools/gate/sensitivity.sh WORK [N] [scripts/bench.sh arguments, e.g. --filter REGEX --pairs P]
#
# Makes two detached git worktrees of HEAD in WORK (kept for the next call; `git worktree remove`
# drops them): WORK/clean, and WORK/inject with tools/gate/monte-carlo-10pct.patch applied (the
# Monte Carlo kernel draws 10 % more samples through its own loop). Builds the benchmarks of both
# (Release, no tests), then runs N times (default 10), alternately, a paired run of the clean build
# against itself (a self-comparison: a failure is a false alarm) and a paired run of the clean
# build against the injected one (a failure is a catch), with this tree's scripts/bench.sh, and
# gates each with its scripts/gate.sh. WORK/runs/{self,inject}-K hold the
# runs and report.json; WORK/tally.txt one line per comparison (verdict, Monte Carlo change, noise
# floor, minutes, load average range) and the counts. Exit 0 done, 2 bad usage.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

fail() {
  echo "sensitivity.sh: $*" >&2
  exit 2
}

[ $# -ge 1 ] || fail "usage: tools/gate/sensitivity.sh WORK [N] [bench.sh arguments]"
work=$1
shift
count=10
if [ $# -gt 0 ] && [[ "$1" =~ ^[0-9]+$ ]]; then
  count=$1
  shift
fi
[ "$count" -ge 1 ] || fail "N: '$count' is not a positive integer"
mkdir -p "$work/runs"
work=$(cd "$work" && pwd)

for tree in clean inject; do
  if [ ! -d "$work/$tree" ]; then
    git -C "$repo" worktree add --detach "$work/$tree" HEAD >&2
    [ $tree = clean ] || git -C "$work/$tree" apply "$repo/tools/gate/monte-carlo-10pct.patch"
  fi
  (
    cd "$work/$tree"
    export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=1
    [ -f build/build.ninja ] || cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DWSD_BUILD_TESTS=OFF >/dev/null
    cmake --build build -- -j"$(nproc)" >&2
  )
done

cd "$repo"
tally=$work/tally.txt
: >"$tally"
for ((k = 1; k <= count; ++k)); do
  for kind in self inject; do
    run=$work/runs/$kind-$k
    start=$(date +%s)
    current=$work/clean/build
    [ $kind = self ] || current=$work/inject/build
    WSD_BUILD_DIR=$current bash scripts/bench.sh --out "$run" --baseline-build "$work/clean/build" "$@" 2>"$run.log"
    minutes=$(awk -v seconds=$(($(date +%s) - start)) 'BEGIN { printf "%.1f", seconds / 60 }')
    code=0
    bash scripts/gate.sh "$run/baseline" "$run/current" --report "$run/report.json" >"$run/gate.txt" || code=$?
    [ $code -le 1 ] || fail "the gate of $run failed with exit $code (see $run/gate.txt)"
    /usr/bin/python3 - "$run/report.json" "$kind" "$k" "$minutes" >>"$tally" <<'PY'
import json, sys
report, kind, k, minutes = json.load(open(sys.argv[1])), sys.argv[2], sys.argv[3], sys.argv[4]
mc = [c for c in report["cases"] if "BM_MonteCarlo/ur10e_pseudo/4/" in c["case"]]
loads = report["load_samples"][1] or [float("nan")]
result = "FAIL" if report["exit"] else "PASS"
verdicts = ",".join("%d %s" % (report["summary"][v], v) for v in ("REGRESSION", "inconclusive", "ok", "improvement"))
monte_carlo = "%+.1f%% (noise %.1f%%, %s)" % (100 * mc[0]["change"], 100 * mc[0]["noise_floor"], mc[0]["verdict"]) if mc else "-"
print("%s-%s %s [%s] monte-carlo %s; %s min; load %.1f-%.1f" % (kind, k, result, verdicts, monte_carlo, minutes,
                                                                 min(loads), max(loads)))
PY
    tail -1 "$tally" >&2
  done
done
for kind in self inject; do
  echo "$kind: $(grep -c "^$kind-[0-9]* FAIL" "$tally" || true) of $count failed" | tee -a "$tally" >&2
done
