#!/usr/bin/env bash
# Finds the first commit whose instruction count rose beyond the gate's limit (README,
# "Regression gate"; docs/gate.md, "Bisect"), by `git bisect run` on the first-parent commits from
# GOOD to BAD, each counted as scripts/history.sh record counts it (its own worktree, ccache).
#
#   scripts/gate-bisect.sh GOOD BAD [--case NAME] [--threshold PCT] [--work DIR]
#
# NAME: a workload (default: the one that rose most). Prints the commit, the change from its
# parent and the functions behind it; the last line is the commit id. Exit 0 found, 1 nothing
# rose beyond the limit, 2 bad input.
set -euo pipefail
exec /usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/../tools/gate/gate_bisect.py" "$@"
