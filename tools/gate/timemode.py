"""The time-mode gate (docs/gate.md, "Paired time mode" and "Unpaired time mode"): the verdict of
each case from the sessions (unpaired, calibrated) or rounds (paired) of two bench runs.
"""

import math

from benchrun import CALIBRATION_KERNEL
from common import BadInput
from stats import hodges_lehmann, mann_whitney, median, pooled_log_sd, robust_sd, signed_rank, smallest_p

NOISE_K = 3.0


def time_verdict(change, raw_change, p, limit, decidable, threshold, alpha):
    if abs(change) <= threshold:
        return "ok"
    confirmed = raw_change * change > 0 and abs(raw_change) > threshold
    if decidable and p is not None and p < alpha and abs(change) > limit and confirmed:
        return "REGRESSION" if change > 0 else "improvement"
    return "inconclusive"


def compare_case(base_sessions, cur_sessions, base_cal, cur_cal, threshold, alpha):
    """One case of a time-mode gate from {session: [seconds]} of each run and {session:
    calibration seconds} of the case's suite in each run."""
    b = [min(v) / base_cal[s] for s, v in sorted(base_sessions.items())]
    c = [min(v) / cur_cal[s] for s, v in sorted(cur_sessions.items())]
    change = median(c) / median(b) - 1.0
    raw_change = median([min(v) for v in cur_sessions.values()]) / median([min(v) for v in base_sessions.values()]) - 1.0
    if min(len(b), len(c)) >= 2:
        unit, x, y = "sessions", b, c
        error = math.sqrt(math.pi / 2.0) * pooled_log_sd(b, c) * math.sqrt(1.0 / len(b) + 1.0 / len(c))
        floor = math.exp(NOISE_K * error) - 1.0
    else:
        unit, floor = "repetitions", 0.0
        x = [t / base_cal[s] for s, v in sorted(base_sessions.items()) for t in v]
        y = [t / cur_cal[s] for s, v in sorted(cur_sessions.items()) for t in v]
    p = mann_whitney(x, y)
    decidable = min(len(x), len(y)) >= 2 and smallest_p(len(x), len(y)) < alpha
    return {"change": change, "raw_change": raw_change, "p_value": p, "noise_floor": floor, "test_unit": unit,
            "sessions": [len(b), len(c)],
            "repetitions": [sum(map(len, base_sessions.values())), sum(map(len, cur_sessions.values()))],
            "verdict": time_verdict(change, raw_change, p, max(threshold, floor), decidable, threshold, alpha)}


def compare_paired_case(base_sessions, cur_sessions, threshold, alpha):
    """One case of a paired time-mode gate from {round: [seconds]} of each run: d_k =
    log(current / baseline) of the median repetitions of round k, change = exp(HL(d)) - 1, p from
    the signed-rank test of d, the noise floor exp(NOISE_K sqrt(pi / 3) robust_sd(d) / sqrt(n)) - 1
    (NOISE_K standard errors of HL)."""
    rounds = sorted(base_sessions)
    d = [math.log(median(cur_sessions[k]) / median(base_sessions[k])) for k in rounds]
    change = math.exp(hodges_lehmann(d)) - 1.0
    floor = math.exp(NOISE_K * math.sqrt(math.pi / 3.0) * robust_sd(d) / math.sqrt(len(d))) - 1.0
    p = signed_rank(d)
    nonzero = sum(v != 0 for v in d)
    decidable = nonzero > 0 and 2.0 ** (1 - nonzero) < alpha  # the smallest exact p is 2 / 2^n
    return {"change": change, "raw_change": change, "p_value": p, "noise_floor": floor, "test_unit": "pairs", "sessions": [len(rounds), len(rounds)],
            "repetitions": [sum(map(len, base_sessions.values())), sum(map(len, cur_sessions.values()))],
            "verdict": time_verdict(change, change, p, max(threshold, floor), decidable, threshold, alpha)}


def pairing(base_meta, cur_meta, base, cur, baseline, current):
    """The id of the paired run both folders belong to, or None (an unpaired comparison); refuses
    a paired run whose cases were not measured in the same rounds in both."""
    ids = [m.get("pairing", {}).get("id") if isinstance(m.get("pairing"), dict) else None for m in (base_meta, cur_meta)]
    if ids[0] is None or ids[0] != ids[1]:
        return None
    for case in sorted(base):
        if sorted(base[case]) != sorted(cur[case]):
            raise BadInput("case '%s' was measured in rounds %s of %s but %s of %s: not one complete paired run"
                           % (case, sorted(base[case]), baseline, sorted(cur[case]), current))
    return ids[0]


def machine_speed(base_processes, cur_processes):
    """Per calibration kernel: the baseline's median time over the current's (above 1: faster now)."""
    ratios = {}
    for kernel in sorted({k for kernels in base_processes for k in kernels}):
        b = [kernels[kernel] for kernels in base_processes if kernel in kernels]
        c = [kernels[kernel] for kernels in cur_processes if kernel in kernels]
        if b and c:
            ratios[kernel] = median(b) / median(c)
    return ratios


def compare_time(base, cur, base_run, cur_run, baseline, current, threshold, alpha, paired):
    """The rows of a time-mode gate; base_run and cur_run are (calibrations, processes) of load_run."""
    value = median if paired else min
    rows = []
    for case in sorted(base):
        for folder, calibrations in ((baseline, base_run[0]), (current, cur_run[0])):
            if not paired and case not in calibrations:
                raise BadInput("%s: case '%s' has no %s rows: the processes of a paired run do not calibrate "
                               "themselves, so its folders compare only with each other"
                               % (folder, case, CALIBRATION_KERNEL))
        row = {"case": case, "unit": "s", "baseline": median([value(v) for v in base[case].values()]),
               "current": median([value(v) for v in cur[case].values()])}
        if paired:
            row.update(compare_paired_case(base[case], cur[case], threshold, alpha))
        else:
            row.update(compare_case(base[case], cur[case], base_run[0][case], cur_run[0][case], threshold, alpha))
        rows.append(row)
    return rows, {"kernel": CALIBRATION_KERNEL, "machine_speed_ratio": machine_speed(base_run[1], cur_run[1])}


