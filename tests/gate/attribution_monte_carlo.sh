#!/usr/bin/env bash
# Attribution end to end: the Monte Carlo workload counted in this tree's instruction build and in
# a build of HEAD with tools/gate/monte-carlo-10pct.patch (the kernel draws 10 % more samples, in
# a worktree of its own, ccache); the gate must call it a regression of about +10 % and name the
# kernel's accumulation, wsd::AccumulateMonomialSums of src/wsd/kernels/monomial_sums.cc (where
# every sample's monomials are summed: 60 % of the workload's instructions), as the first
# function by self change, in the report and on the line under the case's row.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
work=$(mktemp -d "${TMPDIR:-/tmp}/wsd-attribution.XXXXXX")
trap 'git worktree remove --force "$work/inject" >/dev/null 2>&1 || true; rm -rf "$work"' EXIT
git worktree add --detach "$work/inject" HEAD >/dev/null 2>&1
git -C "$work/inject" apply "$PWD/tools/gate/monte-carlo-10pct.patch"
(
  cd "$work/inject"
  export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=1
  cmake -S . -B build-instructions -G Ninja -DCMAKE_BUILD_TYPE=Release -DWSD_NATIVE=OFF -DWSD_BUILD_TESTS=OFF \
    -DCMAKE_CXX_FLAGS=-g >/dev/null
  cmake --build build-instructions --target wsd_workloads >/dev/null
)
bash scripts/bench.sh --mode instructions --filter '^monte-carlo$' --out "$work/clean"
WSD_INSTRUCTIONS_BUILD_DIR="$work/inject/build-instructions" \
  bash scripts/bench.sh --mode instructions --filter '^monte-carlo$' --out "$work/injected"
code=0
bash scripts/gate.sh "$work/clean" "$work/injected" --history none --report "$work/report.json" >"$work/gate.txt" || code=$?
cat "$work/gate.txt"
[ $code -eq 1 ] || { echo "attribution: the gate exited $code, expected 1 (a regression)" >&2; exit 1; }
/usr/bin/python3 - "$work/report.json" "$work/gate.txt" <<'PY'
import json, sys
row = json.load(open(sys.argv[1]))["cases"][0]
assert row["case"] == "workloads/monte-carlo" and row["verdict"] == "REGRESSION", row
assert 0.08 < row["change"] < 0.12, row["change"]
first = row["functions"]["self"][0]
assert first["function"].startswith("wsd::AccumulateMonomialSums("), row["functions"]["self"][:3]
assert first["file"] == "src/wsd/kernels/monomial_sums.cc" and first["line"], first
assert len(row["functions"]["self"]) == 10 and len(row["functions"]["inclusive"]) == 10
lines = open(sys.argv[2]).read().splitlines()
at = next(i for i, line in enumerate(lines) if line.startswith("workloads/monte-carlo "))
assert "wsd::AccumulateMonomialSums(" in lines[at + 1] and "src/wsd/kernels/monomial_sums.cc:" in lines[at + 1], lines[at + 1]
print("attribution: %s (%+.1f %%) first by self change: %s %+d at %s:%d" % (
    row["case"], 100 * row["change"], first["function"][:40], first["change"], first["file"], first["line"]))
PY
