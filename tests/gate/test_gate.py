"""Tests of the regression gate (tools/gate) on synthetic bench runs and results folders.

Synthetic time-mode runs draw each repetition's time from a known distribution, so whether a
slowdown must be detected follows from the construction (a 10 % shift against 1 % noise is
many standard deviations; against 30 % noise with 3 repetitions the exact U test cannot reach
p < 0.05, since its smallest two-sided p is 2 / C(6, 3) = 0.1). Runs of several sessions test
the between-session noise model: per-session machine states (calibrated away), per-session drift
of the cases alone (its noise floor recomputed here from the drift's sample variance), bursts in
single repetitions. The U test itself is checked against its exact distribution computed by
enumeration here. Paired runs (scripts/bench.sh --baseline-build) share each round's machine
state and case drift between the baseline's and the current process, as back-to-back processes
do; their expected change, noise floor and signed-rank p are recomputed here from the known
per-round ratios (Walsh averages, the median absolute deviation, the 2^n sign flips).
"""

import itertools
import json
import math
import os
import random
import statistics
import subprocess
import sys
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
GATE = os.path.join(ROOT, "scripts", "gate.sh")
sys.path.insert(0, os.path.join(ROOT, "tools", "gate"))
import case_plan  # noqa: E402
import gate  # noqa: E402
import gate_harness  # noqa: E402
from gate_harness import run_gate  # noqa: E402
import stats  # noqa: E402
import timemode  # noqa: E402
from test_accuracy import MOMENT_COLUMNS, MOMENT_ROWS, write_rows  # noqa: E402

CASES = {"wsd_moments_bench": {"BM_Exact/ur10e/8": 40e-6, "BM_MonteCarlo/ur10e/4": 0.1},
         "wsd_gmm_bench": {"BM_AgmHomFit/4/2": 0.017}}
CALIBRATION = {"BM_CalibrationThroughput": 0.001, "BM_CalibrationMemory": 0.004}


def write_json(path, data):
    with open(path, "w", encoding="utf-8") as stream:
        json.dump(data, stream)


def rows_of(name, seconds, rng, repetitions, noise, burst=1.0):
    rows = [{"name": name, "run_name": name, "run_type": "iteration", "repetition_index": i,
             "cpu_time": seconds * (burst if i == 0 else 1.0) * (1 + noise * rng.gauss(0, 1)) * 1e3,
             "real_time": 0.0, "time_unit": "ms", "iterations": 10} for i in range(repetitions)]
    return rows + [{"name": name + "_median", "run_name": name, "run_type": "aggregate", "aggregate_name": "median",
                    "cpu_time": 0.0, "time_unit": "ms"}]


def bench_run(folder, seed, repetitions=10, noise=0.01, slowdown=None, speed=1.0, mode="time", meta=None,
              sessions=1, machine=None, drift=None, burst=1.0, kernels=1.0):
    """A time-mode run as scripts/bench.sh writes it: every suite file holds its cases and the
    calibration kernels. Session k (0-based) runs at machine[k] times `speed` (cases and calibration
    alike), the cases in `slowdown` at their factor and every case additionally at drift[k] (a
    slowdown of the cases only, that calibration cannot see) and the calibration kernels at
    `kernels` (a state of the kernels alone); the first repetition of every case is `burst` times
    slower (interference); each repetition carries relative Gaussian noise. One session writes
    SUITE.json, several SUITE.session-K.json."""
    rng = random.Random(seed)
    os.makedirs(folder)
    for k in range(sessions):
        state = speed * (machine[k] if machine else 1.0)
        for suite, cases in CASES.items():
            rows = []
            for name, seconds in cases.items():
                factor = state * (slowdown or {}).get(name, 1.0) * (drift[k] if drift else 1.0)
                rows += rows_of(name, seconds * factor, rng, repetitions, noise, burst)
            for name, seconds in CALIBRATION.items():
                rows += rows_of(name, seconds * state * kernels, rng, repetitions, noise)
            name = suite + (".session-%d.json" % (k + 1) if sessions > 1 else ".json")
            write_json(os.path.join(folder, name), {"context": {}, "benchmarks": rows})
    write_json(os.path.join(folder, "meta.json"), dict({"mode": mode, "commit": "x"}, **(meta or {})))
    return folder


def paired_run(folder, seed, pairs=8, repetitions=2, noise=0.005, machine=None, drift=None, slowdown=None,
               speed=1.0, ratios=None, pairing="pair-1", calibration=False):
    """folder/baseline and folder/current as a paired bench run writes them: one file per case and
    round, no calibration kernel (with `calibration`, one that the machine state slows as it slows
    the cases, so that the folders also pass as unpaired runs). In round k both processes run at
    machine[k] and drift[k]; the current process alone runs at `speed`, its cases in `slowdown` at
    their factor and every case at ratios[k] (the noise within a pair, known exactly)."""
    rng = random.Random(seed)
    folders = {}
    for role in ("baseline", "current"):
        folders[role] = os.path.join(folder, role)
        os.makedirs(folders[role])
        write_json(os.path.join(folders[role], "meta.json"),
                   {"mode": "time", "commit": role, "pairing": {"id": pairing, "role": role},
                    "load_samples": [3.0, 5.0]})
    for k in range(pairs):
        state = (machine[k] if machine else 1.0) * (drift[k] if drift else 1.0)
        for j, (suite, name, seconds) in enumerate((s, n, t) for s, cases in CASES.items() for n, t in cases.items()):
            for role in ("baseline", "current"):
                factor = state * (speed * (slowdown or {}).get(name, 1.0) * (ratios[k] if ratios else 1.0)
                                  if role == "current" else 1.0)
                rows = rows_of(name, seconds * factor, rng, repetitions, noise)
                if calibration:
                    rows += rows_of("BM_CalibrationThroughput", CALIBRATION["BM_CalibrationThroughput"] *
                                    (machine[k] if machine else 1.0), rng, repetitions, noise)
                path = os.path.join(folders[role], "%s.session-%d.case-%d.json" % (suite, k + 1, j))
                write_json(path, {"context": {}, "benchmarks": rows})
    return folders["baseline"], folders["current"]


def instruction_run(folder, counts, toolchain_flags=("-O3",)):
    os.makedirs(folder)
    rows = [{"name": n, "run_name": n, "run_type": "iteration", "instructions": c} for n, c in counts.items()]
    write_json(os.path.join(folder, "workloads.json"), {"benchmarks": rows})
    write_json(os.path.join(folder, "meta.json"), {"mode": "instructions", "compiler": {"id": "GNU", "version": "12"},
                                                    "flags": list(toolchain_flags), "libraries": {}})
    return folder


class Folders(gate_harness.Folders):
    def report(self, *args):
        report = self.path("report.json")
        code, out, err = run_gate(*(list(args) + ["--report", report]))
        with open(report, encoding="utf-8") as stream:
            return code, json.load(stream), out

    def verdicts(self, report):
        return {case["case"].split("/", 1)[1]: case["verdict"] for case in report["cases"]}


class TimeMode(Folders):
    def test_identical_runs_pass(self):
        run = bench_run(self.path("a"), 1)
        code, report, out = self.report(run, run)
        self.assertEqual(code, 0, out)
        self.assertEqual(set(self.verdicts(report).values()), {"ok"})
        self.assertIn("PASS", out)

    def test_ten_percent_slowdown_with_low_noise_fails(self):
        base = bench_run(self.path("a"), 1)
        cur = bench_run(self.path("b"), 2, slowdown={"BM_MonteCarlo/ur10e/4": 1.10})
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 1, out)
        self.assertEqual(self.verdicts(report)["BM_MonteCarlo/ur10e/4"], "REGRESSION")
        self.assertEqual(self.verdicts(report)["BM_Exact/ur10e/8"], "ok")
        self.assertTrue(out.splitlines()[5].startswith("wsd_moments_bench/BM_MonteCarlo"), out)  # regressions first
        case = [c for c in report["cases"] if c["verdict"] == "REGRESSION"][0]
        self.assertAlmostEqual(case["change"], 0.10, delta=0.02)
        self.assertLess(case["p_value"], 1e-3)

    def test_slowdown_inside_heavy_noise_with_three_repetitions_is_inconclusive(self):
        base = bench_run(self.path("a"), 3, repetitions=3, noise=0.3)
        cur = bench_run(self.path("b"), 4, repetitions=3, noise=0.3, slowdown={"BM_MonteCarlo/ur10e/4": 1.10})
        code, report, out = self.report(base, cur, "--filter", "MonteCarlo")
        self.assertEqual(code, 0, out)
        case = report["cases"][0]
        self.assertGreaterEqual(case["p_value"], 0.1 - 1e-12)
        self.assertEqual(case["verdict"], "inconclusive")
        self.assertIn("INCONCLUSIVE", out)

    def test_three_repetitions_never_decide_a_change_beyond_the_threshold(self):
        for seed in range(10):
            base = bench_run(self.path("a%d" % seed), seed, repetitions=3, noise=0.3)
            cur = bench_run(self.path("b%d" % seed), 100 + seed, repetitions=3, noise=0.3,
                            slowdown={"BM_MonteCarlo/ur10e/4": 1.10})
            code, report, out = self.report(base, cur)
            self.assertEqual(code, 0, out)
            for case in report["cases"]:
                expected = "inconclusive" if abs(case["change"]) > 0.05 else "ok"
                self.assertEqual(case["verdict"], expected, case)

    def test_uniformly_slower_machine_passes(self):
        base = bench_run(self.path("a"), 1)
        cur = bench_run(self.path("b"), 2, speed=1.5)
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 0, out)
        self.assertAlmostEqual(report["calibration"]["machine_speed_ratio"]["BM_CalibrationThroughput"], 1 / 1.5,
                               delta=0.02)
        self.assertEqual(set(self.verdicts(report).values()), {"ok"})

    def test_improvements_are_reported_and_pass(self):
        base = bench_run(self.path("a"), 1)
        cur = bench_run(self.path("b"), 2, slowdown={"BM_AgmHomFit/4/2": 0.8})
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 0, out)
        self.assertEqual(self.verdicts(report)["BM_AgmHomFit/4/2"], "improvement")
        self.assertIn("1 improved", out)


class Sessions(Folders):
    """The between-session noise model on runs of several sessions, with known answers."""

    MC = "BM_MonteCarlo/ur10e/4"

    def case(self, report, name=MC):
        return [c for c in report["cases"] if c["case"].endswith("/" + name)][0]

    def test_identical_runs_pass(self):
        run = bench_run(self.path("a"), 1, repetitions=4, sessions=5)
        code, report, out = self.report(run, run)
        self.assertEqual(code, 0, out)
        self.assertEqual(set(self.verdicts(report).values()), {"ok"})
        self.assertEqual(self.case(report)["test_unit"], "sessions")

    def test_ten_percent_slowdown_separating_every_session_fails_with_the_exact_p(self):
        base = bench_run(self.path("a"), 1, repetitions=4, noise=0.005, sessions=5)
        cur = bench_run(self.path("b"), 2, repetitions=4, noise=0.005, sessions=5, slowdown={self.MC: 1.10})
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 1, out)
        case = self.case(report)
        self.assertEqual(case["verdict"], "REGRESSION")
        self.assertAlmostEqual(case["p_value"], 2.0 / math.comb(10, 5), places=12)  # all 5 above all 5
        self.assertAlmostEqual(case["change"], 0.10, delta=0.02)
        self.assertEqual(case["sessions"], [5, 5])
        self.assertEqual(self.verdicts(report)["BM_Exact/ur10e/8"], "ok")

    def test_a_slower_machine_state_in_some_sessions_is_calibrated_away(self):
        base = bench_run(self.path("a"), 1, repetitions=4, sessions=5)
        cur = bench_run(self.path("b"), 2, repetitions=4, sessions=5, machine=[1.0, 1.5, 1.0, 1.4, 1.0])
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 0, out)
        for case in report["cases"]:
            self.assertLess(abs(case["change"]), 0.05, case)

    def test_a_calibration_kernel_slower_on_its_own_is_no_regression(self):
        base = bench_run(self.path("a"), 1, repetitions=4, sessions=5, kernels=1.3)
        cur = bench_run(self.path("b"), 2, repetitions=4, sessions=5)
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 0, out)
        for case in report["cases"]:
            self.assertAlmostEqual(case["change"], 0.3, delta=0.03)  # calibrated: 1.3x slower
            self.assertLess(abs(case["raw_change"]), 0.03)  # the case's own time did not move
            self.assertEqual(case["verdict"], "inconclusive")

    def test_interference_bursts_in_one_repetition_are_ignored(self):
        base = bench_run(self.path("a"), 1, repetitions=4, sessions=5)
        cur = bench_run(self.path("b"), 2, repetitions=4, sessions=5, burst=3.0)
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 0, out)
        self.assertEqual(set(self.verdicts(report).values()), {"ok"})

    def test_noise_floor_of_session_drift(self):
        drift = [1.00, 1.10, 0.90, 1.05, 0.95]
        logs = [math.log(d) for d in drift]
        # Both runs have the drift's spread, so the pooled variance is its sample variance.
        floor = math.exp(timemode.NOISE_K * math.sqrt(math.pi / 2) * statistics.stdev(logs) * math.sqrt(2 / 5)) - 1
        self.assertGreater(floor, 0.15)
        base = bench_run(self.path("a"), 1, repetitions=2, noise=0.0, sessions=5, drift=drift)
        for name, factor, verdict in (("small", 1.12, "inconclusive"), ("large", 1.5, "REGRESSION")):
            cur = bench_run(self.path(name), 2, repetitions=2, noise=0.0, sessions=5, drift=drift,
                            slowdown={self.MC: factor})
            code, report, out = self.report(base, cur, "--filter", "MonteCarlo")
            case = self.case(report)
            self.assertAlmostEqual(case["noise_floor"], floor, places=9)
            self.assertAlmostEqual(case["change"], factor - 1, places=9)
            self.assertEqual(case["verdict"], verdict, out)
            self.assertEqual(code, 1 if verdict == "REGRESSION" else 0)

    def test_three_sessions_cannot_decide(self):
        base = bench_run(self.path("a"), 1, repetitions=4, noise=0.001, sessions=3)
        cur = bench_run(self.path("b"), 2, repetitions=4, noise=0.001, sessions=3, slowdown={self.MC: 2.0})
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 0, out)
        case = self.case(report)
        self.assertAlmostEqual(case["p_value"], 0.1, places=12)  # 2 / C(6, 3): the smallest there is
        self.assertEqual(case["verdict"], "inconclusive")

    def test_pooled_log_sd_and_smallest_p(self):
        rng = random.Random(7)
        x = [math.exp(rng.gauss(0, 0.1)) for _ in range(6)]
        y = [math.exp(rng.gauss(0.3, 0.1)) for _ in range(6)]
        expected = math.sqrt((statistics.variance([math.log(v) for v in x]) +
                              statistics.variance([math.log(v) for v in y])) / 2)
        self.assertAlmostEqual(stats.pooled_log_sd(x, y), expected, places=12)
        self.assertEqual(stats.pooled_log_sd([1.0], [2.0]), 0.0)
        for n, m in ((3, 3), (4, 4), (5, 5), (2, 7)):
            separated = MannWhitney.exact_p(None, list(range(n)), list(range(n, n + m)))
            self.assertAlmostEqual(stats.smallest_p(n, m), separated, places=12)

    def test_runs_without_calibration_kernels_are_refused(self):
        base = bench_run(self.path("a"), 1, repetitions=4, sessions=2)
        cur = bench_run(self.path("b"), 2, repetitions=4, sessions=2)
        path = os.path.join(cur, "wsd_gmm_bench.session-2.json")
        with open(path, encoding="utf-8") as stream:
            data = json.load(stream)
        data["benchmarks"] = [r for r in data["benchmarks"] if not r["name"].startswith("BM_Calibration")]
        write_json(path, data)
        code, out, err = run_gate(base, cur)
        self.assertEqual(code, 2, out + err)
        self.assertIn("wsd_gmm_bench.session-2.json: no BM_CalibrationThroughput rows", err)


class Paired(Folders):
    """Paired runs: the signed-rank test over rounds of back-to-back processes."""

    MC = "BM_MonteCarlo/ur10e/4"
    DRIFT = [1.0, 1.35, 0.8, 1.2, 0.9, 1.5, 1.1, 0.85]  # case drift between rounds, shared within a pair

    def case(self, report, name=MC):
        return [c for c in report["cases"] if c["case"].endswith("/" + name)][0]

    def test_identical_builds_pass_despite_drift_between_rounds(self):
        base, cur = paired_run(self.path("p"), 1, drift=self.DRIFT, noise=0.01)
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 0, out)
        self.assertEqual(report["pairing"], "pair-1")
        self.assertEqual(set(self.verdicts(report).values()), {"ok"})
        self.assertEqual(self.case(report)["test_unit"], "pairs")
        self.assertIn("paired run pair-1: 8 rounds", out)
        self.assertIn("load average during the run 3.0-5.0", out)

    def test_ten_percent_slowdown_with_low_noise_fails_where_the_unpaired_test_cannot_decide(self):
        base, cur = paired_run(self.path("p"), 2, drift=self.DRIFT, slowdown={self.MC: 1.10}, calibration=True)
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 1, out)
        case = self.case(report)
        self.assertEqual(case["verdict"], "REGRESSION")
        self.assertAlmostEqual(case["p_value"], 2.0 / 2 ** 8, places=12)  # every round slower: the exact extreme
        self.assertAlmostEqual(case["change"], 0.10, delta=0.01)
        self.assertEqual(self.verdicts(report)["BM_Exact/ur10e/8"], "ok")
        for role in ("baseline", "current"):  # the same rows as two unpaired runs of 8 sessions
            meta = os.path.join(self.path("p"), role, "meta.json")
            write_json(meta, {"mode": "time", "commit": role})
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 0, out)
        self.assertIsNone(report["pairing"])
        self.assertEqual(self.case(report)["test_unit"], "sessions")
        self.assertEqual(self.case(report)["verdict"], "inconclusive")  # the drift between sessions hides it
        self.assertIn("unpaired runs", out)

    def test_slowdown_inside_the_paired_noise_is_inconclusive(self):
        ratios = [1.30, 0.92, 1.25, 0.95, 1.28, 1.02, 0.90, 1.22]
        base, cur = paired_run(self.path("p"), 3, drift=self.DRIFT, noise=0.0, ratios=ratios,
                               slowdown={self.MC: 1.10})
        code, report, out = self.report(base, cur, "--filter", "MonteCarlo")
        self.assertEqual(code, 0, out)
        d = [math.log(1.10 * r) for r in ratios]
        walsh = [(a + b) / 2 for a, b in itertools.combinations_with_replacement(d, 2)]
        centre = statistics.median(d)
        spread = 1.4826 * statistics.median([abs(v - centre) for v in d])
        floor = math.exp(timemode.NOISE_K * math.sqrt(math.pi / 3) * spread / math.sqrt(8)) - 1
        case = self.case(report)
        self.assertAlmostEqual(case["change"], math.exp(statistics.median(walsh)) - 1, places=9)
        self.assertAlmostEqual(case["noise_floor"], floor, places=9)
        self.assertGreater(case["change"], 0.05)
        self.assertGreater(floor, case["change"])
        self.assertEqual(case["verdict"], "inconclusive")

    def test_uniformly_slower_machine_passes(self):
        slow = [1.5 if k % 2 else 1.0 for k in range(8)]  # every other round 1.5x slower, cases and kernel alike
        base, cur = paired_run(self.path("p"), 4, machine=slow)
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 0, out)
        self.assertEqual(set(self.verdicts(report).values()), {"ok"})
        for case in report["cases"]:
            self.assertLess(abs(case["change"]), 0.01)
        self.assertIn("calibration: none", out)

    def test_a_build_slower_in_everything_regresses(self):
        base, cur = paired_run(self.path("p"), 4, drift=self.DRIFT, speed=1.5)  # e.g. other compiler flags
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 1, out)
        for case in report["cases"]:
            self.assertAlmostEqual(case["change"], 0.5, delta=0.02)
            self.assertEqual(case["verdict"], "REGRESSION")

    def test_improvement_is_reported_and_passes(self):
        base, cur = paired_run(self.path("p"), 5, machine=self.DRIFT, slowdown={"BM_AgmHomFit/4/2": 0.8})
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 0, out)
        self.assertEqual(self.verdicts(report)["BM_AgmHomFit/4/2"], "improvement")

    def test_ten_rounds_reach_the_exact_extreme_and_a_reversed_round_still_decides(self):
        ratios = [1.0 + 0.004 * k for k in range(10)]
        ratios[3] = 0.87  # one round measured the current build 4 % faster (1.10 * 0.87 = 0.957)
        base, cur = paired_run(self.path("p"), 10, pairs=10, noise=0.0, ratios=ratios, slowdown={self.MC: 1.10})
        code, report, out = self.report(base, cur, "--filter", "MonteCarlo")
        self.assertEqual(code, 1, out)
        expected = enumerated_signed_rank_p([math.log(1.10 * r) for r in ratios])
        self.assertAlmostEqual(self.case(report)["p_value"], expected, places=12)
        self.assertLess(expected, 0.05)
        self.assertEqual(self.case(report)["verdict"], "REGRESSION")
        base, cur = paired_run(self.path("q"), 11, pairs=10, slowdown={self.MC: 1.10})
        code, report, out = self.report(base, cur, "--filter", "MonteCarlo")
        self.assertAlmostEqual(self.case(report)["p_value"], 2.0 / 2 ** 10, places=12)

    def test_five_rounds_cannot_decide(self):
        base, cur = paired_run(self.path("p"), 6, pairs=5, slowdown={self.MC: 2.0})
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 0, out)
        case = self.case(report)
        self.assertAlmostEqual(case["p_value"], 2.0 / 2 ** 5, places=12)  # 0.0625: the smallest there is
        self.assertEqual(case["verdict"], "inconclusive")

    def test_runs_of_different_pairings_are_compared_unpaired_only_when_calibrated(self):
        base, _ = paired_run(self.path("p"), 7, pairing="one")
        _, cur = paired_run(self.path("q"), 8, pairing="other")
        code, out, err = run_gate(base, cur)
        self.assertEqual(code, 2, out + err)
        self.assertIn("compare only with each other", err)
        base, _ = paired_run(self.path("r"), 7, pairing="one", calibration=True)
        _, cur = paired_run(self.path("s"), 8, pairing="other", calibration=True)
        code, report, out = self.report(base, cur)
        self.assertIsNone(report["pairing"])
        self.assertEqual(self.case(report)["test_unit"], "sessions")

    def test_a_missing_round_is_refused(self):
        base, cur = paired_run(self.path("p"), 9)
        os.remove(os.path.join(cur, "wsd_moments_bench.session-3.case-1.json"))
        code, out, err = run_gate(base, cur)
        self.assertEqual(code, 2, out + err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertIn("not one complete paired run", err)


def enumerated_signed_rank_p(d):
    """Two-sided p of the signed-rank statistic by enumerating all 2^n sign flips (no ties)."""
    ranks = {v: i + 1 for i, v in enumerate(sorted(abs(x) for x in d))}
    n = len(d)
    mean = n * (n + 1) / 4.0
    w = sum(ranks[abs(x)] for x in d if x > 0)
    extreme = sum(abs(sum(r for r, s in zip(ranks.values(), signs) if s) - mean) >= abs(w - mean)
                  for signs in itertools.product((0, 1), repeat=n))
    return extreme / 2.0 ** n


class SignedRank(unittest.TestCase):
    def test_against_enumeration(self):
        rng = random.Random(11)
        for n in (1, 4, 7, 10):
            d = [rng.gauss(0.3, 1) for _ in range(n)]
            self.assertAlmostEqual(stats.signed_rank(d), enumerated_signed_rank_p(d), places=12)
        self.assertAlmostEqual(stats.signed_rank([0.1 * i for i in range(1, 9)]), 2.0 / 2 ** 8, places=12)
        self.assertIsNone(stats.signed_rank([0.0, 0.0]))

    def test_against_scipy(self):
        from scipy.stats import wilcoxon
        rng = random.Random(12)
        for n, ties, zeros in ((8, False, 0), (20, False, 0), (12, True, 0), (40, False, 0), (15, True, 2)):
            d = [rng.gauss(0.4, 1) for _ in range(n)] + [0.0] * zeros
            if ties:
                d = [round(v, 1) for v in d]
            method = "approx" if ties or zeros or n > 30 else "exact"
            expected = wilcoxon(d, zero_method="wilcox", correction=False, method=method).pvalue
            self.assertAlmostEqual(stats.signed_rank(d), expected, delta=1e-9 * max(1.0, expected))

    def test_hodges_lehmann_and_robust_sd(self):
        d = [0.3, -0.1, 0.25, 0.05, 0.4, 0.12, -0.02]
        walsh = [(a + b) / 2 for a, b in itertools.combinations_with_replacement(d, 2)]
        self.assertAlmostEqual(stats.hodges_lehmann(d), statistics.median(walsh), places=15)
        rng = random.Random(13)
        normal = [rng.gauss(0, 0.2) for _ in range(20000)]
        self.assertAlmostEqual(stats.robust_sd(normal), 0.2, delta=0.005)  # 3 standard errors: 3 sqrt(1.36 / n) 0.2


class CasePlan(Folders):
    """The per-case plan of a paired run: three repetitions of a case up to 0.1 s an iteration, one
    iteration of a case above 0.2 s, a warm-up up to 0.3 s an iteration."""

    def test_repetitions_and_warmup_by_iteration_time(self):
        for seconds, repetitions, warmup in ((1e-7, 3, 0.05), (0.09, 3, 0.05), (0.15, 2, 0.05), (0.18, 2, 0.05),
                                             (0.25, 1, 0.05), (0.3, 1, 0.05), (0.31, 1, 0.0), (5.7, 1, 0.0)):
            self.assertEqual(case_plan.plan(seconds), (repetitions, 0.03, warmup), seconds)
        self.assertEqual(case_plan.plan(5.7, repetitions=4), (4, 0.03, 0.0))

    def test_pilot_iteration_time(self):
        path = self.path("pilot.json")
        write_json(path, {"benchmarks": [{"name": "BM_X", "run_type": "iteration", "real_time": 250.0,
                                          "cpu_time": 240.0, "time_unit": "ms", "iterations": 1}]})
        self.assertAlmostEqual(case_plan.iteration_seconds(path), 0.25, places=15)
        write_json(path, {"benchmarks": []})
        with self.assertRaises(gate.BadInput):
            case_plan.iteration_seconds(path)


class BadInput(Folders):
    def assert_bad(self, *args, mentions):
        code, out, err = run_gate(*args)
        self.assertEqual(code, 2, out + err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertIn(mentions, err)
        self.assertEqual(out, "")

    def test_missing_folder(self):
        base = bench_run(self.path("a"), 1)
        self.assert_bad(base, self.path("nowhere"), mentions="nowhere: no such folder")

    def test_mode_mismatch(self):
        base = bench_run(self.path("a"), 1)
        cur = instruction_run(self.path("b"), {"monte-carlo": 10})
        self.assert_bad(base, cur, mentions="mode differs")

    def test_case_present_in_one_run_only(self):
        base = bench_run(self.path("a"), 1)
        cur = bench_run(self.path("b"), 2)
        os.remove(os.path.join(cur, "wsd_gmm_bench.json"))
        self.assert_bad(base, cur, mentions="case 'wsd_gmm_bench/BM_AgmHomFit/4/2' is missing from " + cur)

    def test_corrupt_json(self):
        base = bench_run(self.path("a"), 1)
        cur = bench_run(self.path("b"), 2)
        with open(os.path.join(cur, "wsd_moments_bench.json"), "w") as stream:
            stream.write('{"benchmarks": [')
        self.assert_bad(base, cur, mentions="wsd_moments_bench.json: not valid JSON")

    def test_bench_run_against_results_folder(self):
        base = bench_run(self.path("a"), 1)
        cur = self.path("b")
        os.makedirs(cur)
        write_rows(cur, [{"robot": "ur10e", "err_1": 0.1, "status": "ok"}], ["robot", "err_1", "status"])
        self.assert_bad(base, cur, mentions="mismatched runs")

    def test_no_report_left_behind(self):
        base = bench_run(self.path("a"), 1)
        report = self.path("report.json")
        code, _, _ = run_gate(base, self.path("nowhere"), "--report", report)
        self.assertEqual(code, 2)
        self.assertFalse(os.path.exists(report))


class InstructionMode(Folders):
    def test_increase_beyond_two_percent_fails(self):
        base = instruction_run(self.path("a"), {"monte-carlo": 1000000, "em": 500})
        cur = instruction_run(self.path("b"), {"monte-carlo": 1021000, "em": 509})
        code, report, out = self.report(base, cur)
        self.assertEqual(code, 1, out)
        self.assertEqual(self.verdicts(report), {"monte-carlo": "REGRESSION", "em": "ok"})

    def test_counts_of_different_flags_are_refused(self):
        base = instruction_run(self.path("a"), {"monte-carlo": 1000})
        cur = instruction_run(self.path("b"), {"monte-carlo": 1000}, toolchain_flags=("-O3", "-march=native"))
        code, out, err = run_gate(base, cur)
        self.assertEqual(code, 2)
        self.assertIn("different toolchains are not comparable: flags differs", err)


class FileRule(Folders):
    """Inputs must be regular files (opened without following a symlink, never blocking); the report
    must be new or a regular file that is no input."""

    def assert_bad(self, *args, mentions):
        code, out, err = run_gate(*args)
        self.assertEqual(code, 2, out + err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        for fragment in mentions:
            self.assertIn(fragment, err)

    def accuracy_pair(self):
        base, cur = self.path("a"), self.path("b")
        write_rows(base, MOMENT_ROWS, MOMENT_COLUMNS)
        write_rows(cur, MOMENT_ROWS, MOMENT_COLUMNS)
        return base, cur

    def test_a_report_over_a_device_fifo_symlink_folder_or_input_is_refused_and_left_as_it_was(self):
        base, cur = self.accuracy_pair()
        fifo = self.path("fifo")
        os.mkfifo(fifo)
        target = self.path("target.json")
        with open(target, "w") as stream:
            stream.write("keep")
        link = self.path("link.json")
        os.symlink(target, link)
        folder = self.path("folder")
        os.makedirs(folder)
        for report, kind in (("/dev/full", "a device"), (fifo, "a FIFO"), (link, "a symlink"), (folder, "a folder"),
                             (os.path.join(base, "rows.csv"), "one of the gate's inputs")):
            self.assert_bad(base, cur, "--report", report, mentions=["--report", kind])
        self.assertTrue(os.path.exists("/dev/full") and not os.path.isfile("/dev/full"))
        self.assertTrue(os.path.exists(fifo) and not os.path.isfile(fifo))
        self.assertTrue(os.path.islink(link))
        with open(target) as stream:
            self.assertEqual(stream.read(), "keep")
        self.assertEqual(os.listdir(folder), [])
        self.assertFalse([f for f in os.listdir(self.path("")) if ".tmp." in f])
        self.assertEqual(run_gate(base, cur, "--report", self.path("new.json"))[0], 0)

    def test_inputs_that_are_fifos_or_symlinks_are_refused_without_blocking(self):
        base, cur = self.accuracy_pair()
        os.rename(os.path.join(cur, "rows.csv"), self.path("real.csv"))
        os.symlink(self.path("real.csv"), os.path.join(cur, "rows.csv"))
        self.assert_bad(base, cur, mentions=["rows.csv", "a symlink"])
        os.remove(os.path.join(cur, "rows.csv"))
        os.mkfifo(os.path.join(cur, "rows.csv"))
        self.assert_bad(base, cur, mentions=["rows.csv", "a FIFO"])
        run = bench_run(self.path("bench"), 1)
        os.remove(os.path.join(run, "meta.json"))
        os.mkfifo(os.path.join(run, "meta.json"))
        self.assert_bad(run, run, mentions=["meta.json", "a FIFO"])


class Command(Folders):
    """scripts/gate.sh itself: exit codes, one line on stderr for bad input."""

    def test_exit_codes_and_one_line_errors(self):
        base = bench_run(self.path("a"), 1)
        slow = bench_run(self.path("b"), 2, slowdown={"BM_Exact/ur10e/8": 1.2})
        for args, code in (((base, base), 0), ((base, slow), 1), ((base, self.path("nowhere")), 2),
                           ((base, base, "--threshold", "x"), 2)):
            result = subprocess.run([GATE] + list(args), capture_output=True, text=True)
            self.assertEqual(result.returncode, code, result.stdout + result.stderr)
            if code == 2:
                self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
                self.assertTrue(result.stderr.startswith("gate: "), result.stderr)


class BenchUsage(Folders):
    """scripts/bench.sh refuses bad arguments before building or writing anything."""

    def test_bad_arguments_exit_2_with_one_line(self):
        bench = os.path.join(ROOT, "scripts", "bench.sh")
        taken = self.path("taken")
        os.makedirs(taken)
        open(os.path.join(taken, "notes.txt"), "w").close()
        for args, mentions in (([], "--out DIR is required"), (["--out", self.path("o"), "--mode", "wall"], "--mode"),
                               (["--out", self.path("o"), "--repetitions", "0"], "--repetitions"),
                               (["--out", self.path("o"), "--sessions", "x"], "--sessions"),
                               (["--out", self.path("o"), "--filter", "("], "--filter"),
                               (["--out", taken], "not a bench run"), (["--bogus"], "unknown argument"),
                               (["--out", self.path("o"), "--pairs", "8"], "only a paired run"),
                               (["--out", self.path("o"), "--baseline-build", taken], "not a build folder"),
                               (["--out", self.path("o"), "--baseline-build", taken, "--mode", "instructions"],
                                "time-mode run"),
                               (["--out", self.path("o"), "--baseline-build", taken, "--sessions", "3"], "--pairs")):
            result = subprocess.run(["bash", bench] + args, capture_output=True, text=True)
            self.assertEqual(result.returncode, 2, result.stderr)
            self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
            self.assertIn(mentions, result.stderr)
        self.assertFalse(os.path.exists(self.path("o")))


class MannWhitney(unittest.TestCase):
    def exact_p(self, x, y):
        """Two-sided exact p of U by enumerating every split of the pooled sample (no ties)."""
        pooled = x + y
        u = sum(a > b for a in x for b in y)
        n, m = len(x), len(y)
        mean = n * m / 2.0
        splits = list(itertools.combinations(range(n + m), n))
        extreme = 0
        for split in splits:
            xs = [pooled[i] for i in split]
            ys = [pooled[i] for i in range(n + m) if i not in split]
            extreme += abs(sum(a > b for a in xs for b in ys) - mean) >= abs(u - mean)
        return extreme / len(splits)

    def test_against_enumeration(self):
        rng = random.Random(5)
        for _ in range(5):
            x = [rng.gauss(0, 1) for _ in range(4)]
            y = [rng.gauss(0.8, 1) for _ in range(5)]
            self.assertAlmostEqual(stats.mann_whitney(x, y), self.exact_p(x, y), places=12)
        self.assertAlmostEqual(stats.mann_whitney([1, 2, 3], [4, 5, 6]), 0.1, places=12)

    def test_against_scipy(self):
        from scipy.stats import mannwhitneyu
        rng = random.Random(6)
        for n, m, ties in ((10, 10, False), (12, 9, True), (30, 25, False), (10, 10, True)):
            x = [rng.gauss(0, 1) for _ in range(n)]
            y = [rng.gauss(0.7, 1) for _ in range(m)]
            if ties:
                x, y = [round(v, 1) for v in x], [round(v, 1) for v in y]
            method = "exact" if not ties and n + m <= 40 else "asymptotic"
            expected = mannwhitneyu(x, y, alternative="two-sided", method=method).pvalue
            self.assertAlmostEqual(stats.mann_whitney(x, y), expected, delta=1e-9 * max(1.0, expected))


if __name__ == "__main__":
    unittest.main()
