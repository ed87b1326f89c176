#!/usr/bin/env bash
# The accuracy gate on the committed reference (README, "Regression gate"): runs every quick
# experiment results/accuracy/<name>/experiment.yaml into OUT/<name> and gates OUT against
# results/accuracy (scripts/gate.sh: run by run, per-column tolerances). With --update it instead
# replaces the committed results/accuracy/<name>/rows.csv (and meta.json) with the fresh ones.
#
#   scripts/accuracy-gate.sh [--out DIR] [--update]
#
# Exit 0 nothing regressed, 1 a regression (or a run failed while updating), 2 bad input.
# WSD_BIN picks the wsd binary (default ${WSD_BUILD_DIR:-build}/bin/wsd).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

out="" update=false
while [ $# -gt 0 ]; do
  case "$1" in
    --out)
      [ $# -ge 2 ] || { echo "accuracy-gate.sh: --out: missing value" >&2; exit 2; }
      out=$2
      shift 2
      ;;
    --update) update=true; shift ;;
    *) echo "accuracy-gate.sh: unknown argument '$1' (usage: scripts/accuracy-gate.sh [--out DIR] [--update])" >&2; exit 2 ;;
  esac
done
wsd=${WSD_BIN:-${WSD_BUILD_DIR:-build}/bin/wsd}
[ -x "$wsd" ] || { echo "accuracy-gate.sh: no wsd binary at $wsd (build first: bash scripts/setup.sh)" >&2; exit 2; }
if [ -z "$out" ]; then
  out=$(mktemp -d "${TMPDIR:-/tmp}/wsd-accuracy.XXXXXX")
  trap 'rm -rf "$out"' EXIT
elif [ -e "$out" ]; then
  echo "accuracy-gate.sh: --out: '$out' already exists" >&2
  exit 2
fi

for config in results/accuracy/*/experiment.yaml; do
  name=$(basename "$(dirname "$config")")
  echo "accuracy-gate.sh: $name" >&2
  mkdir -p "$out"
  status=0
  "$wsd" run "$config" --out "$out/$name" 2>"$out/$name.log" || status=$?
  if [ "$status" -eq 2 ]; then
    cat "$out/$name.log" >&2
    exit 2
  fi
  if [ "$update" = true ]; then
    [ "$status" -eq 0 ] || { echo "accuracy-gate.sh: a run of $config failed; reference not updated" >&2; exit 1; }
    cp "$out/$name/rows.csv" "$out/$name/meta.json" "results/accuracy/$name/"
  fi
done
if [ "$update" = true ]; then
  echo "accuracy-gate.sh: updated results/accuracy/*/rows.csv" >&2
  exit 0
fi
status=0
bash scripts/gate.sh results/accuracy "$out" --report "$out/report.json" || status=$?
exit "$status"
