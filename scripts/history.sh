#!/usr/bin/env bash
# The performance history (README, "Regression gate"; docs/gate.md, "Performance history").
#
#   scripts/history.sh record [REV | A..B] [--filter REGEX] [--store DIR] [--work DIR]
#   scripts/history.sh import RUN [--store DIR]
#   scripts/history.sh publish OUT [--no-gallery] [--store DIR]
#   scripts/history.sh check [--store DIR]
#
# record   counts the fixed workloads of every commit (REV, default HEAD, or the first-parent
#          commits of A..B, oldest first) under callgrind, each built in a git worktree of its own
#          (build-history/trees/, ccache, only wsd_workloads), and adds one record per commit and
#          case to results/history/<toolchain>/records.jsonl. Skips recorded commits, resumes
#          after a kill, reports a commit that does not build (no record; exit 1).
# import   adds the medians of a paired time-mode run (scripts/bench.sh --baseline-build, both
#          commits) or the counts of an instruction-mode run of a clean tree.
# publish  writes a static site to OUT (opens from file://): an index with sparklines, a page per
#          case, a gallery of the figures of results/*/reference.
# check    reads every record (a malformed one: one line, exit 2) and counts them.
# Exit 0 done, 1 a commit did not build, 2 bad input.
set -euo pipefail
exec /usr/bin/python3 "$(dirname "${BASH_SOURCE[0]}")/../tools/gate/history.py" "$@"
