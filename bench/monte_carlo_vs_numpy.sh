#!/usr/bin/env bash
# Monte Carlo throughput of wsd (FK + moments to order 4, all cores) against the numpy peer,
# measured in the same run. Usage: bench/monte_carlo_vs_numpy.sh [build dir]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build}
wsd_rate=$("$build/bench/wsd_moments_bench" --benchmark_filter='BM_MonteCarlo/ur10e_pseudo/4/' \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true --benchmark_format=json |
  /usr/bin/python3 -c 'import json,sys; b=[x for x in json.load(sys.stdin)["benchmarks"] if x.get("aggregate_name")=="median"]; print(b[0]["items_per_second"])')
numpy=$(/usr/bin/python3 bench/peers/numpy_fk.py 4000000)
/usr/bin/python3 - "$wsd_rate" "$numpy" <<'PY'
import json, sys
wsd = float(sys.argv[1]); peer = json.loads(sys.argv[2])
print(f"wsd monte-carlo (FK + moments to order 4): {wsd/1e6:.1f} M samples/s")
print(f"numpy FK only:                             {peer['fk_per_s']/1e6:.2f} M samples/s  -> wsd is {wsd/peer['fk_per_s']:.1f}x")
print(f"numpy FK + moments to order 4:             {peer['fk_moments4_per_s']/1e6:.2f} M samples/s  -> wsd is {wsd/peer['fk_moments4_per_s']:.1f}x")
PY
