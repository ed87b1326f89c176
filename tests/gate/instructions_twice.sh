#!/usr/bin/env bash
# Instruction mode end to end: scripts/bench.sh counts the exact-moments workload twice under
# callgrind; the two counts must agree within 0.1 % (single-threaded, fixed inputs: they are
# expected to be identical) and the gate of the run against itself must pass.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
out=$(mktemp -d "${TMPDIR:-/tmp}/wsd-instructions.XXXXXX")
trap 'rm -rf "$out"' EXIT
bash scripts/bench.sh --mode instructions --filter '^exact-moments$' --repetitions 2 --out "$out/run"
/usr/bin/python3 - "$out/run/workloads.json" <<'PY'
import json, sys
counts = [row["instructions"] for row in json.load(open(sys.argv[1]))["benchmarks"]]
print("exact-moments instruction counts:", counts)
assert len(counts) == 2 and min(counts) > 100000, counts
assert abs(counts[0] - counts[1]) <= 1e-3 * counts[0], counts
PY
bash scripts/gate.sh "$out/run" "$out/run"
