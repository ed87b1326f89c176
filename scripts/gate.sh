#!/usr/bin/env bash
# The regression gate (README, "Regression gate"): compares two bench runs of scripts/bench.sh
# (time or instruction mode; DIR/baseline and DIR/current of one paired run are tested pair by
# pair) or two experiment results folders (rows.csv).
#
#   scripts/gate.sh BASELINE_DIR CURRENT_DIR [--threshold PCT] [--report FILE] [--filter REGEX]
#
# Prints a table (case, baseline, current, change, p-value, verdict; regressions first) and writes
# the same as JSON with --report. Exit 0 nothing regressed, 1 a regression, 2 bad input.
set -euo pipefail
exec /usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/../tools/gate/gate.py" "$@"
