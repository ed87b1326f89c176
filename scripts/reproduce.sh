#!/usr/bin/env bash
# The main job: set-up and build as test.sh does, then run the experiments and draw their
# figures. Each experiment writes results/<experiment>/<UTC stamp>/ (rows.csv or summary.json,
# meta.json, per-run artifacts and PNG figures). A single experiment: scripts/reproduce.sh NAME.
# (The committed results/<experiment>/reference folders redraw the figures without running
# anything: results/README.md.)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
wsd=${WSD_BUILD_DIR:-build}/bin/wsd
python=/usr/bin/python3
stamp=$(date -u +%Y%m%dT%H%M%SZ)
only=${1:-}
failed=0

# run_experiment NAME: runs experiments/NAME/experiment.yaml into out=results/NAME/<stamp>.
run_experiment() {
  out=results/$1/$stamp
  echo "== $1 -> $out" >&2
  "$wsd" run "experiments/$1/experiment.yaml" --out "$out" || { echo "== $1: some runs failed (see its records)" >&2; failed=1; }
}

# Every figure is drawn from its experiment's fresh results folder (plotting/*.py read only its files).
if [ -z "$only" ] || [ "$only" = moment_accuracy ]; then
  run_experiment moment_accuracy
  $python plotting/moment_accuracy.py "$out" >&2
fi
if [ -z "$only" ] || [ "$only" = density_accuracy ]; then
  run_experiment density_accuracy
  $python plotting/density_accuracy.py "$out" >&2
  $python plotting/density_fig1.py "$out" >&2
fi
if [ -z "$only" ] || [ "$only" = density_fig2 ]; then
  run_experiment density_fig2
  $python plotting/density_fig2.py "$out" >&2
fi
if [ -z "$only" ] || [ "$only" = pass_ur10e ]; then
  run_experiment pass_ur10e
  pass_out=$out
  $python plotting/pass_summary.py "$out" >&2
  $python plotting/pass_density.py "$out" >&2
  $python plotting/pass_trees.py "$out" 1 >&2
  $python plotting/pass_tracking.py "$out" 1 >&2
fi
if [ -z "$only" ] || [ "$only" = dexterity_maps ]; then
  run_experiment dexterity_maps
  $python plotting/dexterity_maps.py "$out" ${pass_out:+"$pass_out" 1} >&2
fi
if [ -z "$only" ] || [ "$only" = dexterity_paths ]; then
  run_experiment dexterity_paths
  $python plotting/dexterity_paths.py "$out" >&2
fi
echo "results are in results/*/$stamp" >&2
exit $failed
