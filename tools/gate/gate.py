"""The regression gate: compares two bench runs (scripts/bench.sh) or two experiment results
folders (rows.csv) and says whether anything regressed (README, "Regression gate").

  gate.py BASELINE CURRENT [--threshold PCT] [--report FILE] [--filter REGEX] [--alpha A]

Exit 0: nothing regressed (inconclusive cases are reported but do not fail), 1: a regression,
2: bad input (one line on stderr, no report written).

Time mode: a run holds S sessions (each suite once per session, in its own process, see
scripts/bench.sh), and every suite process also ran the calibration kernels (bench/calibration.cc)
interleaved with its cases. A session's value of a case is its fastest repetition divided by the
fastest repetition of the compute-bound kernel BM_CalibrationThroughput in the same process: a
uniformly slower machine, or a slower state of it during one process, is no regression, and the
fastest repetition ignores the bursts of interference a shared machine adds (they only ever slow
a repetition down). The change is the ratio of the medians over sessions. Its noise is what
varies between sessions: the two-sided Mann-Whitney U test takes the sessions as its samples
(the repetitions when either run has a single session), and the noise floor is NOISE_K standard
errors of the difference of the two medians, estimated from the pooled standard deviation s of
the log session values: floor = exp(NOISE_K sqrt(pi / 2) s sqrt(1/n_b + 1/n_c)) - 1. A case
regresses (or improves) when its change exceeds max(threshold, floor), p < alpha and its
uncalibrated change (of the fastest CPU times) goes the same way beyond the threshold: on a
shared machine the calibration kernel has slow states of its own, and a regression that is only
a faster calibration is none. A change beyond the threshold that is not decided so is
"inconclusive" (the floor above the change, too few samples for the exact test to reach alpha,
no significance, or calibrated and raw times disagree).
Paired time mode (both folders of one `scripts/bench.sh --baseline-build` run, meta.json "pairing"
with one id): round k measured every case in a baseline process and a current process back to
back, so both saw the machine state of that moment, and d_k, the log ratio of the two processes'
median repetitions (CPU time), holds only the noise within a pair: the pairing, not a calibration
kernel, removes the machine's state. change = exp(HL(d)) - 1 (HL: the Hodges-Lehmann estimate),
p from the two-sided Wilcoxon signed-rank test of d (exact below 31 untied nonzero d; the default
10 rounds reach p = 2 / 2^10), and the noise floor is NOISE_K standard errors of HL from the robust
spread of d: exp(NOISE_K sqrt(pi / 3) 1.4826 MAD(d) / sqrt(n)) - 1. A case regresses (improves) when its
change exceeds max(threshold, floor) and p < alpha; beyond the threshold otherwise, inconclusive.
A build that is slower in everything (other compiler flags) regresses: a slower machine slows
both processes of a pair.
Instruction mode: the counts of one toolchain (refused across compilers, flags or libraries);
any increase above the case's limit regresses (a decrease below it improves). The limit is the
threshold (default 2 %) unless the performance history of the toolchain (results/history/<toolchain>,
see history.py; --history DIR or none) has at least 3 consecutive records of the case whose commit
changed no code: then it is max(threshold, 3 x the root mean square of their relative changes),
or 0.5 % when those never moved (exactly stable counts; a change below 1e-5 counts as none). When both runs kept their callgrind
profiles (CASE.K.callgrind.gz, scripts/bench.sh), a regression or improvement is attributed to
the ten functions whose self and whose inclusive counts changed most (callgrind.py).
Accuracy mode (folders holding rows.csv, see accuracy.py): per-column tolerances.
"""

import argparse
import json
import math
import os
import re
import sys

import accuracy
import callgrind
import history
from common import BadInput, check_report_path, load_json, write_report

CALIBRATION_PREFIX = "BM_Calibration"
CALIBRATION_KERNEL = "BM_CalibrationThroughput"
NOISE_K = 3.0
SUITE_FILE = re.compile(r"^(wsd_[A-Za-z0-9_]+?)(?:\.session-([1-9][0-9]*))?(?:\.case-[0-9]+)?\.json$")
UNITS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
ORDER = {"REGRESSION": 0, "inconclusive": 1, "improvement": 2, "ok": 3}


def median(values):
    ordered = sorted(values)
    n = len(ordered)
    return ordered[n // 2] if n % 2 else 0.5 * (ordered[n // 2 - 1] + ordered[n // 2])


def load_run(folder):
    """(meta, cases, calibrations, processes) of a bench run.

    Instruction mode: cases = {case: [counts]}, calibrations = processes = None. Time mode: cases
    = {case: {session: [seconds]}}, calibrations = {case: {session: fastest seconds of
    BM_CalibrationThroughput in the process that ran the case}} and processes = [{kernel: fastest
    seconds}], one per suite process (file). The processes of a paired run need no calibration.
    """
    if not os.path.isdir(folder):
        raise BadInput("%s: no such folder" % folder)
    meta_path = os.path.join(folder, "meta.json")
    if not os.path.lexists(meta_path):
        raise BadInput("%s: no meta.json and no rows.csv (not a bench run or a results folder)" % folder)
    meta = load_json(meta_path)
    mode = meta.get("mode") if isinstance(meta, dict) else None
    if mode not in ("time", "instructions"):
        raise BadInput("%s: key 'mode' is %r, expected 'time' or 'instructions'" % (meta_path, mode))
    names = sorted(f for f in os.listdir(folder) if SUITE_FILE.match(f) or f == "workloads.json")
    if not names:
        raise BadInput("%s: no benchmark JSON files (wsd_*.json or workloads.json)" % folder)
    cases, calibrations, processes = {}, {}, []
    for name in names:
        path = os.path.join(folder, name)
        match = SUITE_FILE.match(name)
        suite, session = (match.group(1), int(match.group(2) or 1)) if match else ("workloads", 1)
        kernels, timed = {}, {}
        for case, value in read_rows(path, suite, mode):
            if mode == "instructions":
                cases.setdefault(case, []).append(value)
            elif case.startswith(suite + "/" + CALIBRATION_PREFIX):
                kernels.setdefault(case.split("/", 1)[1], []).append(value)
            else:
                timed.setdefault(case, []).append(value)
        if mode == "time":
            if CALIBRATION_KERNEL not in kernels and not isinstance(meta.get("pairing"), dict):
                raise BadInput("%s: no %s rows (every suite process of a time-mode run calibrates itself; "
                               "record the run with this tree's scripts/bench.sh)" % (path, CALIBRATION_KERNEL))
            processes.append({kernel: min(v) for kernel, v in kernels.items()})
            for case, values in timed.items():
                if session in cases.get(case, {}):
                    raise BadInput("%s: case '%s' appears twice in session %d" % (path, case, session))
                cases.setdefault(case, {})[session] = values
                if CALIBRATION_KERNEL in kernels:
                    calibrations.setdefault(case, {})[session] = processes[-1][CALIBRATION_KERNEL]
    if mode == "instructions":
        return meta, cases, None, None
    return meta, cases, calibrations, processes


def read_rows(path, suite, mode):
    """(case, value) of every iteration row of one Google Benchmark JSON: seconds or counts."""
    data = load_json(path)
    rows = data.get("benchmarks") if isinstance(data, dict) else None
    if not isinstance(rows, list):
        raise BadInput("%s: key 'benchmarks' missing or not a list" % path)
    for row in rows:
        if not isinstance(row, dict) or row.get("run_type", "iteration") != "iteration":
            continue
        try:
            case = "%s/%s" % (suite, row.get("run_name", row["name"]))
            if mode == "instructions":
                value = float(row["instructions"])
            else:
                if row.get("error_occurred"):
                    raise BadInput("%s: case '%s' reported an error: %s" % (path, case, row.get("error_message", "")))
                value = float(row["cpu_time"]) * UNITS[row["time_unit"]]
        except (KeyError, TypeError, ValueError):
            raise BadInput("%s: a row lacks name, cpu_time/time_unit or instructions: %s" % (path, json.dumps(row)[:120]))
        if not value > 0 or math.isinf(value):
            raise BadInput("%s: case '%s' has a non-positive or non-finite value %r" % (path, case, value))
        yield case, value


def check_toolchains(base_meta, cur_meta, baseline, current):
    for key in ("compiler", "flags", "libraries"):
        if base_meta.get(key) != cur_meta.get(key):
            raise BadInput("instruction counts of different toolchains are not comparable: %s differs between %s "
                           "(%s) and %s (%s); record a baseline with this toolchain (scripts/update-baseline.sh)"
                           % (key, baseline, json.dumps(base_meta.get(key)), current, json.dumps(cur_meta.get(key))))


def match_cases(base, cur, baseline, current, pattern):
    if pattern:
        base = {k: v for k, v in base.items() if pattern.search(k)}
        cur = {k: v for k, v in cur.items() if pattern.search(k)}
    for one, other, name in ((base, cur, current), (cur, base, baseline)):
        missing = sorted(set(one) - set(other))
        if missing:
            more = " and %d more" % (len(missing) - 1) if len(missing) > 1 else ""
            raise BadInput("case '%s'%s is missing from %s (runs of different case sets; gate a subset with --filter)"
                           % (missing[0], more, name))
    if not base:
        raise BadInput("--filter: %r matches no case of %s" % (pattern.pattern, baseline))
    return base, cur


def u_statistic(x, y):
    return sum(1.0 if a > b else 0.5 if a == b else 0.0 for a in x for b in y)


def exact_u_counts(n, m):
    """counts[u] = the number of the C(n+m, n) orderings of two untied samples with U = u."""
    table = {(0, j): [1] for j in range(m + 1)}
    for i in range(1, n + 1):
        table[(i, 0)] = [1]
        for j in range(1, m + 1):
            with_x_last, with_y_last = table[(i - 1, j)], table[(i, j - 1)]
            counts = [0] * (i * j + 1)
            for u, ways in enumerate(with_x_last):  # the largest value is an x: it beats all j y's
                counts[u + j] += ways
            for u, ways in enumerate(with_y_last):
                counts[u] += ways
            table[(i, j)] = counts
    return table[(n, m)]


def mann_whitney(x, y):
    """Two-sided p-value of the Mann-Whitney U test; None when it cannot be computed.

    Exact (the distribution of U by recursion) when there are no ties and n + m <= 40, else the
    normal approximation with tie and continuity corrections (as scipy.stats.mannwhitneyu).
    """
    n, m = len(x), len(y)
    if n < 2 or m < 2:
        return None
    u = u_statistic(x, y)
    pooled = sorted(x + y)
    tied = len(set(pooled)) < len(pooled)
    if not tied and n + m <= 40:
        counts = exact_u_counts(n, m)
        upper = int(max(u, n * m - u))
        return min(1.0, 2.0 * sum(counts[upper:]) / sum(counts))
    ties = {}
    for value in pooled:
        ties[value] = ties.get(value, 0) + 1
    total = n + m
    variance = n * m / 12.0 * ((total + 1) - sum(t ** 3 - t for t in ties.values()) / (total * (total - 1)))
    if variance <= 0:
        return None
    z = (abs(u - n * m / 2.0) - 0.5) / math.sqrt(variance)
    return min(1.0, math.erfc(max(z, 0.0) / math.sqrt(2.0)))


def smallest_p(n, m):
    """The smallest two-sided p-value the exact U test can give for samples of n and m."""
    return min(1.0, 2.0 / math.comb(n + m, n))


def pooled_log_sd(x, y):
    """The pooled standard deviation of log x and log y around their own means (0 without
    degrees of freedom)."""
    squares, freedom = 0.0, 0
    for values in (x, y):
        logs = [math.log(v) for v in values]
        mean = sum(logs) / len(logs)
        squares += sum((v - mean) ** 2 for v in logs)
        freedom += len(logs) - 1
    return math.sqrt(squares / freedom) if freedom > 0 else 0.0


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


def average_ranks(values):
    """The ranks (1-based) of values, ties sharing their average rank."""
    order = sorted(range(len(values)), key=lambda i: values[i])
    ranks = [0.0] * len(values)
    start = 0
    while start < len(order):
        end = start
        while end + 1 < len(order) and values[order[end + 1]] == values[order[start]]:
            end += 1
        for i in order[start:end + 1]:
            ranks[i] = 0.5 * (start + end) + 1.0
        start = end + 1
    return ranks


def signed_rank(differences):
    """Two-sided p-value of the Wilcoxon signed-rank test that the differences are centred on 0;
    None when none is nonzero.

    Zero differences are dropped (as scipy.stats.wilcoxon's zero_method "wilcox"). Exact (the
    distribution of the positive rank sum W+ by recursion over the ranks) when no two |d| tie and
    at most 30 remain, else the normal approximation with the tie correction of the variance.
    """
    values = [d for d in differences if d != 0]
    n = len(values)
    if n == 0:
        return None
    ranks = average_ranks([abs(d) for d in values])
    w = sum(r for r, d in zip(ranks, values) if d > 0)
    if len(set(abs(d) for d in values)) == n and n <= 30:
        counts = [1]  # counts[s]: the subsets of the ranks 1 .. i summing to s
        for i in range(1, n + 1):
            counts = [a + (counts[s - i] if s >= i else 0) for s, a in enumerate(counts + [0] * i)]
        w = int(round(w))
        return min(1.0, 2.0 * min(sum(counts[:w + 1]), sum(counts[w:])) / 2.0 ** n)
    ties = {}
    for r in ranks:
        ties[r] = ties.get(r, 0) + 1
    variance = n * (n + 1) * (2 * n + 1) / 24.0 - sum(t ** 3 - t for t in ties.values()) / 48.0
    z = (w - n * (n + 1) / 4.0) / math.sqrt(variance)
    return min(1.0, math.erfc(abs(z) / math.sqrt(2.0)))


def hodges_lehmann(values):
    """The Hodges-Lehmann estimate of the centre: the median of the Walsh averages (x_i + x_j) / 2,
    i <= j (the estimate that goes with the signed-rank test)."""
    return median([0.5 * (a + values[j]) for i, a in enumerate(values) for j in range(i, len(values))])


def robust_sd(values):
    """1.4826 times the median absolute deviation: the standard deviation for normal values,
    unmoved by a few pairs a burst of interference hit."""
    centre = median(values)
    return 1.4826 * median([abs(v - centre) for v in values])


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


def compare_instructions(base, cur, threshold, records=None):
    """The rows of an instruction gate; records: the toolchain's history (per-case limits)."""
    rows = []
    for case in sorted(base):
        b, c = median(base[case]), median(cur[case])
        change = c / b - 1.0 if b > 0 else 0.0
        limit, source, noise, pairs = history.case_limit(records or [], case, threshold)
        verdict = "REGRESSION" if change > limit else "improvement" if change < -limit else "ok"
        rows.append({"case": case, "baseline": b, "current": c, "unit": "instructions", "change": change,
                     "p_value": None, "verdict": verdict, "limit": limit, "limit_source": source,
                     "history_noise": noise, "history_pairs": pairs})
    return rows


def history_records(option, toolchain):
    """(folder, records) of the history the instruction gate reads: --history DIR, none, or by
    default results/history/<toolchain> when it exists."""
    if option == "none":
        return None, None
    folder = option or os.path.join(history.STORE, str(toolchain))
    path = os.path.join(folder, history.RECORDS)
    if not os.path.isfile(path):
        if option:
            raise BadInput("--history: %s has no %s" % (folder, history.RECORDS))
        return None, None
    records = history.read_records(path)
    if any(r["toolchain"] != toolchain for r in records):
        raise BadInput("--history: %s holds records of another toolchain than %s" % (folder, toolchain))
    return folder, records


def profile_of(folder, case):
    """The callgrind profile a bench run kept of a workload (its first repetition), or None."""
    name = case.split("/", 1)[-1]
    for suffix in (".callgrind.gz", ".callgrind"):
        path = os.path.join(folder, name + ".0" + suffix)
        if os.path.isfile(path):
            return path
    return None


def attribute_rows(rows, baseline, current):
    """Adds "functions" (callgrind.attribute) to every regressed or improved row whose two
    profiles exist, else "functions_missing" saying which is absent."""
    for row in rows:
        if row["verdict"] not in ("REGRESSION", "improvement"):
            continue
        paths = [profile_of(baseline, row["case"]), profile_of(current, row["case"])]
        if None in paths:
            row["functions_missing"] = "no callgrind profile of %s in %s" % (
                row["case"], baseline if paths[0] is None else current)
            continue
        row["functions"] = callgrind.attribute(paths[0], paths[1])


def format_value(value, unit):
    if isinstance(value, str):
        return value
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    if unit == "s":
        for name, scale in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6), ("ns", 1e-9)):
            if abs(value) >= scale or name == "ns":
                return "%.4g %s" % (value / scale, name)
    if unit == "instructions":
        return "{:,.0f}".format(value)
    return "%.6g" % value


def load_range(samples):
    return "%.1f-%.1f" % (min(samples), max(samples)) if samples else "not recorded"


def print_time_method(report, stream):
    """The line saying how a time-mode gate compared the runs, and the machine's load meanwhile."""
    if report["pairing"]:
        loads = report["load_samples"][1]
        print("paired run %s: %d rounds of a baseline and a current process per case back to back; Wilcoxon "
              "signed-rank test of the rounds' log ratios; load average during the run %s"
              % (report["pairing"], report["cases"][0]["sessions"][0], load_range(loads)), file=stream)
    else:
        print("unpaired runs: Mann-Whitney U test; load average during the runs %s (baseline), %s (current)"
              % tuple(load_range(samples) for samples in report["load_samples"]), file=stream)


def print_table(report, stream):
    rows = sorted(report["cases"], key=lambda r: (ORDER[r["verdict"]], -(r["change"] if r["change"] is not None else 0)))
    shown = [r for r in rows if r["verdict"] != "ok" or report["kind"] != "accuracy"]
    timed = report["kind"] == "time"
    counted = report["kind"] == "instructions"
    raw = timed and not report.get("pairing")  # in a paired run the change is of the raw times
    header = ("case", "baseline", "current", "change") + (("raw",) if raw else ()) + (("noise",) if timed else ()) + (
        ("limit",) if counted else ()) + ("p-value", "verdict")
    lines = [header]
    for r in shown:
        change = "-" if r["change"] is None else "%+.1f%%" % (100.0 * r["change"])
        noise = (("%+.1f%%" % (100.0 * r["raw_change"]),) if raw else ()) + (
            ("%.1f%%" % (100.0 * r["noise_floor"]),) if timed else ()) + (
            ("%.2g%% %s" % (100.0 * r["limit"], r["limit_source"]),) if counted else ())
        p = "-" if r["p_value"] is None else "%.3g" % r["p_value"]
        lines.append((r["case"], format_value(r["baseline"], r["unit"]), format_value(r["current"], r["unit"]),
                      change) + noise + (p, r["verdict"]))
    if len(lines) == 1:
        print("every compared value is within its tolerance", file=stream)
    else:
        widths = [max(len(line[i]) for line in lines) for i in range(len(header))]
        for i, line in enumerate(lines):
            cells = [line[0].ljust(widths[0])] + [c.rjust(w) for c, w in zip(line[1:-1], widths[1:-1])] + [line[-1]]
            print("  ".join(cells), file=stream)
            if i == 0:
                print("  ".join("-" * w for w in widths), file=stream)
            else:
                print_functions(shown[i - 1], stream)
    summary = report["summary"]
    if report["threshold"] is None:
        criterion = "tolerances per column"
    else:
        criterion = "threshold %.3g%%" % (100.0 * report["threshold"])
    if counted:
        sources = [r["limit_source"] for r in report["cases"]]
        criterion += "; limits from %s: %s" % (
            report.get("history") or "no history", ", ".join(
                "%d %s" % (sources.count(s), s) for s in ("stable", "history", "threshold", "fixed") if s in sources))
    print("gate (%s, %s): %d regressed, %d inconclusive, %d improved, %d ok -> %s"
          % (report["kind"], criterion, summary["REGRESSION"], summary["inconclusive"],
             summary["improvement"], summary["ok"],
             "FAIL" if summary["REGRESSION"] else "INCONCLUSIVE (not a failure)" if summary["inconclusive"] else "PASS"),
          file=stream)


def print_functions(row, stream, shown=3):
    """The top functions of an attributed row, by change of their self count, under its line."""
    if "functions_missing" in row:
        print("    (no attribution: %s)" % row["functions_missing"], file=stream)
    for entry in row.get("functions", {}).get("self", [])[:shown]:
        share = "" if entry["share"] is None else " (%.0f%% of the change)" % (100.0 * entry["share"])
        name = entry["function"] if len(entry["function"]) <= 90 else entry["function"][:87] + "..."
        print("    self %14s%s  %s  %s" % ("{:+,}".format(entry["change"]), share, name, callgrind.where(entry)),
              file=stream)


class Parser(argparse.ArgumentParser):
    def error(self, message):
        raise BadInput("%s (usage: scripts/gate.sh BASELINE CURRENT [--threshold PCT] [--report FILE])" % message)


def run(argv):
    parser = Parser(prog="gate.sh", description=__doc__.split("\n\n")[0])
    parser.add_argument("baseline")
    parser.add_argument("current")
    parser.add_argument("--threshold", type=float, help="percent (default 5 time, 2 instructions, per column accuracy)")
    parser.add_argument("--report", help="also write the report as JSON to this file")
    parser.add_argument("--filter", help="compare only the cases whose name matches this regular expression")
    parser.add_argument("--alpha", type=float, default=0.05, help="significance level of the U test (default 0.05)")
    parser.add_argument("--history", help="instruction mode: the history folder of the toolchain for per-case limits "
                        "(default results/history/<toolchain> when it exists; none: the fixed threshold)")
    args = parser.parse_args(argv)
    if args.threshold is not None and not (0.0 <= args.threshold < 1000.0):
        raise BadInput("--threshold: %r is not a percentage in [0, 1000)" % args.threshold)
    if not 0.0 < args.alpha < 1.0:
        raise BadInput("--alpha: %r is not in (0, 1)" % args.alpha)
    try:
        pattern = re.compile(args.filter) if args.filter else None
    except re.error as error:
        raise BadInput("--filter: %r is not a regular expression (%s)" % (args.filter, error))
    for folder in (args.baseline, args.current):
        if not os.path.isdir(folder):
            raise BadInput("%s: no such folder" % folder)
    if args.report is not None:
        check_report_path(args.report)  # before any work, and again once the inputs are known
    kinds = [accuracy.is_results_folder(f) for f in (args.baseline, args.current)]
    if kinds[0] != kinds[1]:
        raise BadInput("%s is %s but %s is %s: mismatched runs" % (
            args.baseline, "a results folder" if kinds[0] else "a bench run",
            args.current, "a results folder" if kinds[1] else "a bench run"))
    report = {"baseline": args.baseline, "current": args.current}
    if kinds[0]:
        report["kind"] = "accuracy"
        report["threshold"] = None if args.threshold is None else args.threshold / 100.0
        report["cases"] = accuracy.compare(args.baseline, args.current, args.threshold, pattern)
    else:
        base_meta, base, base_calibrations, base_processes = load_run(args.baseline)
        cur_meta, cur, cur_calibrations, cur_processes = load_run(args.current)
        if base_meta["mode"] != cur_meta["mode"]:
            raise BadInput("mode differs: %s is %s mode, %s is %s mode" % (
                args.baseline, base_meta["mode"], args.current, cur_meta["mode"]))
        base, cur = match_cases(base, cur, args.baseline, args.current, pattern)
        report["kind"] = base_meta["mode"]
        report["baseline_commit"], report["current_commit"] = base_meta.get("commit"), cur_meta.get("commit")
        if base_meta["mode"] == "instructions":
            check_toolchains(base_meta, cur_meta, args.baseline, args.current)
            report["toolchain"] = cur_meta.get("toolchain")
            report["threshold"] = (2.0 if args.threshold is None else args.threshold) / 100.0
            report["history"], records = history_records(args.history, cur_meta.get("toolchain"))
            report["cases"] = compare_instructions(base, cur, report["threshold"], records)
            attribute_rows(report["cases"], args.baseline, args.current)
        else:
            report["threshold"] = (5.0 if args.threshold is None else args.threshold) / 100.0
            report["alpha"] = args.alpha
            report["noise_k"] = NOISE_K
            report["pairing"] = pairing(base_meta, cur_meta, base, cur, args.baseline, args.current)
            report["load_samples"] = [base_meta.get("load_samples"), cur_meta.get("load_samples")]
            report["cases"], report["calibration"] = compare_time(
                base, cur, (base_calibrations, base_processes), (cur_calibrations, cur_processes),
                args.baseline, args.current, report["threshold"], args.alpha, report["pairing"] is not None)
    report["summary"] = {verdict: sum(r["verdict"] == verdict for r in report["cases"]) for verdict in ORDER}
    print("gate: %s -> %s" % (args.baseline, args.current))
    if "calibration" in report:
        print_time_method(report, sys.stdout)
    if report.get("pairing"):
        print("calibration: none (the pairing shares the machine state); times are the median over rounds of "
              "each process's median repetition")
    elif "calibration" in report:
        speeds = report["calibration"]["machine_speed_ratio"]
        print("calibration: the current run executes the fixed kernels at %s the baseline's speed; times are "
              "the median over sessions of the fastest CPU time, change is calibrated by %s" % (
                  ", ".join("%.3fx (%s)" % (ratio, kernel[len(CALIBRATION_PREFIX):]) for kernel, ratio in speeds.items()),
                  report["calibration"]["kernel"]))
    print_table(report, sys.stdout)
    code = 1 if report["summary"]["REGRESSION"] else 0
    report["exit"] = code
    if args.report:
        write_report(args.report, report)
    return code


def main():
    try:
        sys.exit(run(sys.argv[1:]))
    except BadInput as error:
        print("gate: %s" % error, file=sys.stderr)
        sys.exit(2)


if __name__ == "__main__":
    main()
