"""How long each suite process of a paired time-mode run measures its case (scripts/bench.sh
--baseline-build; docs/gate.md, "The per-case plan").

  case_plan.py PILOT.json [REPETITIONS]   prints "REPETITIONS MIN_TIME WARMUP T" for the pilot's case

A pilot process of the current build (one repetition, Google Benchmark's --benchmark_min_time
0.01) gives t, the wall time of one iteration of the case. Every process of both builds in every
round then runs MAX_REPETITIONS repetitions of a case up to 0.12 s an iteration, fewer of a slower
one, one iteration of a case above 0.2 s (what varies is the process, not its repetitions: the
spread of the process medians of a case between rounds was 3-21 %, of the repetitions inside a
process 1-5 % but for one case's slow first repetition, so rounds buy more than repetitions):

  repetitions = clamp(floor(MEASURE_SECONDS / t + 1/2), 1, MAX_REPETITIONS)
  min_time    = MIN_TIME_SECONDS (Google Benchmark then sizes a repetition of a fast case to about
                1.4 x min_time = 0.04 s; a case of t >= min_time runs one iteration a repetition)
  warmup      = WARMUP_SECONDS when t <= WARMUP_LIMIT_SECONDS, else 0 (at least one iteration
                before the measured repetitions: the first execution of a case in a process is up to
                25 % slower, e.g. the first RRT* solve; a case slower than the limit is not run once
                more for it)

The plan is fixed before the first round and is the same for both builds, so the two processes
of a pair stay exchangeable under "no change" and the signed-rank test stays exact. REPETITIONS
(bench.sh --repetitions) replaces the rule's count for every case.
"""

import sys

from common import BadInput, load_json

MEASURE_SECONDS = 0.3
MAX_REPETITIONS = 3
MIN_TIME_SECONDS = 0.03
WARMUP_SECONDS = 0.05
WARMUP_LIMIT_SECONDS = 0.3
UNITS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def plan(iteration_seconds, repetitions=None):
    """(repetitions, min_time, warmup) in seconds for a case whose iteration takes iteration_seconds."""
    if repetitions is None:
        repetitions = min(MAX_REPETITIONS, max(1, int(MEASURE_SECONDS / iteration_seconds + 0.5)))
    warmup = WARMUP_SECONDS if iteration_seconds <= WARMUP_LIMIT_SECONDS else 0.0
    return repetitions, MIN_TIME_SECONDS, warmup


def iteration_seconds(path):
    """The wall time of one iteration in the pilot's Google Benchmark JSON (its one iteration row)."""
    data = load_json(path)
    rows = [r for r in data.get("benchmarks", []) if isinstance(r, dict) and r.get("run_type") == "iteration"]
    try:
        seconds = float(rows[0]["real_time"]) * UNITS[rows[0]["time_unit"]]
    except (IndexError, KeyError, TypeError, ValueError):
        raise BadInput("%s: no iteration row with real_time and time_unit" % path)
    if not seconds > 0:
        raise BadInput("%s: a non-positive iteration time %r" % (path, seconds))
    return seconds


def main():
    try:
        seconds = iteration_seconds(sys.argv[1])
    except BadInput as error:
        print("case_plan: %s" % error, file=sys.stderr)
        sys.exit(2)
    repetitions, min_time, warmup = plan(seconds, int(sys.argv[2]) if len(sys.argv) > 2 else None)
    print("%d %g %g %.6g" % (repetitions, min_time, warmup, seconds))


if __name__ == "__main__":
    main()
