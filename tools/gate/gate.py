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
Accuracy mode (results folders of wsd run, see accuracy.py): every column under its role (roles.py,
tools/gate/roles.json); a gate that compared no value says INCONCLUSIVE and exits 1.
"""

import argparse
import json
import math
import os
import re
import sys

import accuracy
import callgrind
import limits
import timemode
from benchrun import CALIBRATION_PREFIX, load_run
from common import BadInput, check_report_path, write_report
from stats import median

ORDER = {"REGRESSION": 0, "inconclusive": 1, "improvement": 2, "ok": 3}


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


def compare_instructions(base, cur, threshold, records=None):
    """The rows of an instruction gate; records: the toolchain's history (per-case limits)."""
    rows = []
    for case in sorted(base):
        b, c = median(base[case]), median(cur[case])
        change = c / b - 1.0 if b > 0 else 0.0
        limit, source, noise, pairs = limits.case_limit(records or [], case, threshold)
        verdict = "REGRESSION" if change > limit else "improvement" if change < -limit else "ok"
        rows.append({"case": case, "baseline": b, "current": c, "unit": "instructions", "change": change,
                     "p_value": None, "verdict": verdict, "limit": limit, "limit_source": source,
                     "history_noise": noise, "history_pairs": pairs})
    return rows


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
    if "counts" in report:
        counts = report["counts"]
        criterion += "; %d values of %d runs compared, %d runs failed alike" % (
            counts["compared"], counts["runs"], counts["expected_failures"])
    if counted:
        sources = [r["limit_source"] for r in report["cases"]]
        criterion += "; limits from %s: %s" % (
            report.get("history") or "no history", ", ".join(
                "%d %s" % (sources.count(s), s) for s in ("stable", "history", "threshold", "fixed") if s in sources))
    if summary["REGRESSION"]:
        outcome = "FAIL"
    elif report["inconclusive_gate"]:
        outcome = "INCONCLUSIVE (nothing was compared: no result or contract value in %s)" % report["baseline"]
    else:
        outcome = "INCONCLUSIVE (not a failure)" if summary["inconclusive"] else "PASS"
    print("gate (%s, %s): %d regressed, %d inconclusive, %d improved, %d ok -> %s"
          % (report["kind"], criterion, summary["REGRESSION"], summary["inconclusive"],
             summary["improvement"], summary["ok"], outcome), file=stream)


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
        report["cases"], report["counts"] = accuracy.compare(args.baseline, args.current, args.threshold, pattern)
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
            report["history"], records = limits.history_records(args.history, cur_meta.get("toolchain"))
            report["cases"] = compare_instructions(base, cur, report["threshold"], records)
            attribute_rows(report["cases"], args.baseline, args.current)
        else:
            report["threshold"] = (5.0 if args.threshold is None else args.threshold) / 100.0
            report["alpha"] = args.alpha
            report["noise_k"] = timemode.NOISE_K
            report["pairing"] = timemode.pairing(base_meta, cur_meta, base, cur, args.baseline, args.current)
            report["load_samples"] = [base_meta.get("load_samples"), cur_meta.get("load_samples")]
            report["cases"], report["calibration"] = timemode.compare_time(
                base, cur, (base_calibrations, base_processes), (cur_calibrations, cur_processes),
                args.baseline, args.current, report["threshold"], args.alpha, report["pairing"] is not None)
    report["summary"] = {verdict: sum(r["verdict"] == verdict for r in report["cases"]) for verdict in ORDER}
    if "counts" in report:
        report["summary"]["ok"] = report["counts"]["same"]
    report["inconclusive_gate"] = report.get("counts", {}).get("compared", 1) == 0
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
    code = 1 if report["summary"]["REGRESSION"] or report["inconclusive_gate"] else 0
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
