#!/usr/bin/env bash
# The performance history (README, "Regression gate"; docs/gate.md, "Performance history").
#
#   scripts/history.sh record [REV | A..B] [--filter REGEX] [--store DIR] [--work DIR]
#   scripts/history.sh status [--store DIR]
#   scripts/history.sh import RUN [--store DIR]
#   scripts/history.sh publish OUT [--no-gallery] [--store DIR]
#   scripts/history.sh check [--store DIR]
#
# record   counts the fixed workloads of every commit (REV, the first-parent commits of A..B
#          oldest first, or by default every first-parent commit of HEAD after the newest
#          recorded one) under callgrind, each built in a git worktree of its own
#          (build-history/trees/, ccache, only wsd_workloads), and adds one record per commit and
#          case to results/history/<toolchain>/records.jsonl. Skips recorded commits, resumes
#          after a kill, reports a commit that does not build (no record; exit 1). Refuses a
#          detached HEAD or uncommitted changes outside results/history (exit 2).
# status   "history: N commits behind HEAD" (N: the commits after the newest recorded one that
#          change what the workloads build from) and the cases with fewer than 5 points.
# import   adds the medians of a paired time-mode run (scripts/bench.sh --baseline-build, both
#          commits) or the counts of an instruction-mode run of a clean tree.
# publish  writes a static site to OUT (opens from file://): an index with sparklines and the
#          history's lag, a page per case, a gallery of the figures of results/*/reference and
#          the latest reproduction verdict (tools/gate/dashboard.py). OUT is replaced only if it
#          is new, empty or a site publish wrote (its .wsd-owned marker "wsd-owned: site").
# check    reads every record (a malformed one, by tools/gate/record_schema.py: one line, exit 2),
#          counts them and prints a digest of their values.
# Exit 0 done, 1 a commit did not build, 2 bad input.
set -euo pipefail
gate=$(dirname "${BASH_SOURCE[0]}")/../tools/gate
if [ "${1:-}" = publish ]; then
  shift
  exec /usr/bin/python3 "$gate/dashboard.py" "$@"
fi
exec /usr/bin/python3 "$gate/history.py" "$@"
