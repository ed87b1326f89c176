#!/usr/bin/env bash
# The main job: set-up and build as test.sh does, run the experiments, draw their figures, and say
# whether the paper reproduces. Each experiment writes results/<experiment>/<UTC stamp>/ (rows.csv
# or summary.json, meta.json, per-run artifacts and PNG figures), then is compared run by run with
# its committed results/<experiment>/reference under the column roles of tools/gate/roles.json
# (docs/gate.md, "Reproduction verdict"):
#
#   verdict: <experiment>: reproduced (<n> runs, <k> expected failures)
#   verdict: <experiment>: differs (<n> of <m> runs; first: <run_key> <column> <reference> -> <new>)
#   verdict: all reproduced | verdict: <k> of <n> experiments differ
#
# and the same as a Markdown table in results/<stamp>-verdict.md. A single experiment:
# scripts/reproduce.sh NAME. Exit 0 every experiment reproduces, 1 one differs, 2 bad input (an
# unknown experiment, a missing or malformed reference: one line, nothing run).
# (The committed reference folders redraw the figures without running anything: results/README.md.)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
python=/usr/bin/python3
experiments=(moment_accuracy density_accuracy density_fig2 pass_ur10e dexterity_maps dexterity_paths reach_maps
  dexterity_paths_reach)
if [ $# -gt 1 ]; then
  echo "reproduce.sh: too many arguments (usage: scripts/reproduce.sh [EXPERIMENT])" >&2
  exit 2
fi
selected=("${experiments[@]}")
if [ $# -eq 1 ]; then
  case " ${experiments[*]} " in
    *" $1 "*) selected=("$1") ;;
    *) echo "reproduce.sh: unknown experiment '$1' (known: ${experiments[*]})" >&2; exit 2 ;;
  esac
fi
$python tools/gate/verdict.py check "${selected[@]}"
bash scripts/setup.sh
wsd=${WSD_BUILD_DIR:-build}/bin/wsd
stamp=$(date -u +%Y%m%dT%H%M%SZ)

# run_experiment NAME: runs experiments/NAME/experiment.yaml into out=results/NAME/<stamp>; a run
# that fails is the verdict's to judge (the reference may hold the same failure), bad input stops.
run_experiment() {
  out=results/$1/$stamp
  echo "== $1 -> $out" >&2
  local status=0
  "$wsd" run "experiments/$1/experiment.yaml" --out "$out" || status=$?
  if [ "$status" -eq 2 ]; then exit 2; fi
  if [ "$status" -ne 0 ]; then echo "== $1: some runs failed (the verdict compares them with the reference's)" >&2; fi
}

# Every figure is drawn from its experiment's fresh results folder (plotting/*.py read only its files).
for experiment in "${selected[@]}"; do
  run_experiment "$experiment"
  case $experiment in
    moment_accuracy) $python plotting/moment_accuracy.py "$out" >&2 ;;
    density_accuracy)
      $python plotting/density_accuracy.py "$out" >&2
      $python plotting/density_fig1.py "$out" >&2
      ;;
    density_fig2) $python plotting/density_fig2.py "$out" >&2 ;;
    pass_ur10e)
      pass_out=$out
      $python plotting/pass_summary.py "$out" >&2
      $python plotting/pass_density.py "$out" >&2
      $python plotting/pass_trees.py "$out" 1 >&2
      $python plotting/pass_tracking.py "$out" 1 >&2
      ;;
    dexterity_maps) $python plotting/dexterity_maps.py "$out" ${pass_out:+"$pass_out" 1} >&2 ;;
    dexterity_paths | dexterity_paths_reach) $python plotting/dexterity_paths.py "$out" >&2 ;;
    reach_maps) $python plotting/reach_maps.py "$out" >&2 ;;
  esac
done
echo "results are in results/*/$stamp" >&2
exec $python tools/gate/verdict.py compare "$stamp" "${selected[@]}"
