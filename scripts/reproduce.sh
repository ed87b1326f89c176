#!/usr/bin/env bash
# The main job: set-up and build as test.sh does, then run the experiments and draw their
# figures. Each experiment writes results/<experiment>/<UTC stamp>/ (rows.csv, meta.json, plots).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
wsd=${WSD_BUILD_DIR:-build}/bin/wsd

run_experiment() {  # run_experiment NAME PLOT_SCRIPT
  local name=$1 plot=$2 out
  out=results/$name/$(date -u +%Y%m%dT%H%M%SZ)
  echo "== $name -> $out" >&2
  "$wsd" run "experiments/$name/experiment.yaml" --out "$out"
  /usr/bin/python3 "$plot" "$out"
  echo "== $name: results in $out" >&2
}

run_experiment moment_accuracy plotting/moment_accuracy.py
