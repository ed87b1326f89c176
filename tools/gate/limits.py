"""Per-case instruction limits from the history (docs/gate.md, "Adaptive limits"): the noise of
a case is the root mean square of the relative change between consecutive records of commits
that changed no code; the instruction gate and the dashboard read their limits from here.
"""

import math
import os

import store
from common import BadInput

# At least MIN_PAIRS consecutive records without a code change make a history limit.
MIN_PAIRS = 3
NOISE_K = 3.0
STABLE_FLOOR = 0.005
# A count's resolution: relative changes below it are the process's own jitter, not a change (a
# few to a few thousand instructions of string work on paths and the environment, which differ
# between build folders; docs/gate.md, "Adaptive limits").
RESOLUTION = 1e-5


def case_noise(records, case):
    """(noise, pairs) of a case's instruction counts: the root mean square of the relative change
    between consecutive records (a record whose parent is the record before it) of commits that
    changed no code, a change below RESOLUTION counted as 0, and how many such pairs there were;
    noise is None below MIN_PAIRS."""
    ordered = store.chain(records, case)
    changes = [cur["instructions"] / prev["instructions"] - 1.0 for prev, cur in zip(ordered, ordered[1:])
               if cur["parent"] == prev["commit"] and not cur["code_changed"]]
    changes = [c if abs(c) >= RESOLUTION else 0.0 for c in changes]
    if len(changes) < MIN_PAIRS:
        return None, len(changes)
    return math.sqrt(sum(c * c for c in changes) / len(changes)), len(changes)


def case_limit(records, case, threshold, k=NOISE_K):
    """(limit, source, noise, pairs): the instruction gate's threshold for one case from its history:
    STABLE_FLOOR when the counts never moved (beyond RESOLUTION) without a code change ("stable"), max(threshold,
    k noise) when they did ("history" when k noise is the larger, else "threshold"), the fixed
    threshold without enough history ("fixed")."""
    noise, pairs = case_noise(records, case) if records else (None, 0)
    if noise is None:
        return threshold, "fixed", None, pairs
    if noise == 0.0:
        return STABLE_FLOOR, "stable", 0.0, pairs
    if k * noise > threshold:
        return k * noise, "history", noise, pairs
    return threshold, "threshold", noise, pairs


def history_records(option, toolchain):
    """(folder, records) of the history the instruction gate reads: --history DIR, none, or by
    default results/history/<toolchain> when it exists."""
    if option == "none":
        return None, None
    folder = option or os.path.join(store.STORE, str(toolchain))
    path = os.path.join(folder, store.RECORDS)
    if not os.path.isfile(path):
        if option:
            raise BadInput("--history: %s has no %s" % (folder, store.RECORDS))
        return None, None
    records = store.read_records(path)
    if any(r["toolchain"] != toolchain for r in records):
        raise BadInput("--history: %s holds records of another toolchain than %s" % (folder, toolchain))
    return folder, records
