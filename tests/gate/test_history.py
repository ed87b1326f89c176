"""Tests of the history store, the adaptive instruction limits, the callgrind reader and the
gate's attribution (tools/gate/history.py, callgrind.py, gate.py) on inputs made here.

The limits are recomputed here from their definition (docs/gate.md, "Adaptive limits"): the root
mean square of the relative changes between consecutive records of commits that changed no code,
times 3, never below the threshold; 0.5 % when those changes are all zero; the threshold below 3
such pairs. The callgrind profiles are written by hand in the format's compressed form, so their
self and inclusive costs are known by construction.
"""

import gzip
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools", "gate"))
import callgrind  # noqa: E402
import gate  # noqa: E402
import limits as history_limits  # noqa: E402
import store as history_store  # noqa: E402

HISTORY = os.path.join(ROOT, "scripts", "history.sh")
GATE = os.path.join(ROOT, "scripts", "gate.sh")
TOOLCHAIN = "gnu-0.0.0-test"


def commit_id(i):
    return "%040x" % (0x1234567 * (i + 1))


def records_for(counts, code_changed, case="workloads/a"):
    out = []
    for i, (count, code) in enumerate(zip(counts, code_changed)):
        out.append({"commit": commit_id(i), "parent": commit_id(i - 1) if i else "", "date": "2026-12-01T00:%02d:00Z" % i,
                    "case": case, "mode": "instructions", "toolchain": TOOLCHAIN,
                    "code_changed": code, "instructions": count})
    return out


def write_store(store, records, toolchain=TOOLCHAIN):
    os.makedirs(os.path.join(store, toolchain), exist_ok=True)
    with open(os.path.join(store, toolchain, "records.jsonl"), "w", encoding="utf-8") as stream:
        for r in records:
            stream.write(json.dumps(r) + "\n")


class AdaptiveLimit(unittest.TestCase):
    def expected(self, counts, code_changed, threshold=0.02):
        changes = [counts[i] / counts[i - 1] - 1 for i in range(1, len(counts)) if not code_changed[i]]
        changes = [c if abs(c) >= 1e-5 else 0.0 for c in changes]  # below the counts' resolution
        if len(changes) < 3:
            return threshold, "fixed"
        rms = math.sqrt(sum(c * c for c in changes) / len(changes))
        if rms == 0:
            return 0.005, "stable"
        return (3 * rms, "history") if 3 * rms > threshold else (threshold, "threshold")

    def test_the_limit_moves_with_the_noise(self):
        rng = random.Random(7)
        limits = []
        for amplitude in (0.0, 2e-6, 0.001, 0.004, 0.01, 0.03):
            counts = [int(1e8 * (1 + amplitude * rng.uniform(-1, 1))) for _ in range(16)]
            code = [i % 4 == 0 for i in range(16)]
            counts[8:] = [int(c * 1.5) for c in counts[8:]]  # a code change of +50 % does not count as noise
            code[8] = True
            limit, source = history_limits.case_limit(records_for(counts, code), "workloads/a", 0.02)[:2]
            want = self.expected(counts, code)
            self.assertAlmostEqual(limit, want[0], places=12)
            self.assertEqual(source, want[1])
            limits.append(limit)
        self.assertEqual(limits[0], 0.005)  # exactly stable: the small floor
        self.assertEqual(limits[1], 0.005)  # jitter below the resolution: stable too
        self.assertEqual(limits[2], 0.02)  # small noise: the threshold
        self.assertGreater(limits[4], 0.02)  # noisy: 3 x noise, and more noise, a higher limit
        self.assertGreater(limits[5], limits[4])

    def test_too_little_history_keeps_the_threshold(self):
        counts, code = [100, 100, 100, 100], [True, False, False, True]
        self.assertEqual(history_limits.case_limit(records_for(counts, code), "workloads/a", 0.02)[:2], (0.02, "fixed"))
        # Records that are not parent and child are no consecutive pair.
        records = records_for([100] * 6, [False] * 6)
        for r in records:
            r["parent"] = commit_id(99)
        self.assertEqual(history_limits.case_limit(records, "workloads/a", 0.02)[1], "fixed")


def instruction_run(folder, counts, toolchain=TOOLCHAIN, profiles=None):
    os.makedirs(folder)
    rows = [{"name": name, "run_name": name, "run_type": "iteration", "repetition_index": 0, "instructions": count}
            for name, count in counts.items()]
    with open(os.path.join(folder, "workloads.json"), "w", encoding="utf-8") as stream:
        json.dump({"benchmarks": rows}, stream)
    with open(os.path.join(folder, "meta.json"), "w", encoding="utf-8") as stream:
        json.dump({"mode": "instructions", "commit": "x", "toolchain": toolchain, "compiler": {"id": "GNU"},
                   "flags": [], "libraries": {}}, stream)
    for name, text in (profiles or {}).items():
        with gzip.open(os.path.join(folder, name + ".0.callgrind.gz"), "wt", encoding="utf-8") as stream:
            stream.write(text)
    return folder


def profile(kernel, helper, other=1000):
    """A callgrind profile of main -> kernel -> helper and main -> other, in compressed form:
    main costs 10 itself, kernel `kernel`, helper `helper` (inlined from helper.h), other `other`."""
    total = 10 + kernel + helper + other
    return """# callgrind format
version: 1
positions: line
events: Ir
summary: %d

fl=(1) /work/x/src/wsd/main.cc
fn=(1) main
5 4
+1 6
cfl=(2) /tmp/wt/build-instructions/../src/wsd/kernels/kernel.cc
cfn=(2) wsd::Kernel(int)
calls=1 20
* %d
cfn=(3) wsd::Other()
calls=1 40
+2 %d

fl=(2)
fn=(2)
20 %d
fi=(3) /work/x/src/wsd/helper.h
7 %d
fe=(2)
+15 0

fl=(1)
fn=(3)
40 %d

totals: %d
""" % (total, kernel + helper, other, kernel, helper, other, total)


class Callgrind(unittest.TestCase):
    def write(self, text):
        handle, path = tempfile.mkstemp(suffix=".callgrind")
        with os.fdopen(handle, "w") as stream:
            stream.write(text)
        self.addCleanup(os.remove, path)
        return path

    def test_self_and_inclusive_costs(self):
        p = callgrind.Profile(self.write(profile(300, 50)))
        self.assertEqual(p.total, 1360)
        self.assertEqual(p.self_cost, {"main": 10, "wsd::Kernel(int)": 350, "wsd::Other()": 1000})
        self.assertEqual(p.inclusive, {"main": 1360, "wsd::Kernel(int)": 350, "wsd::Other()": 1000})
        self.assertEqual(p.file["wsd::Kernel(int)"], "src/wsd/kernels/kernel.cc")
        self.assertEqual(p.lines["wsd::Kernel(int)"], {("/tmp/wt/build-instructions/../src/wsd/kernels/kernel.cc", 20): 300,
                                                       ("/work/x/src/wsd/helper.h", 7): 50,
                                                       ("/tmp/wt/build-instructions/../src/wsd/kernels/kernel.cc", 22): 0})

    def test_attribution_ranks_by_change(self):
        before = self.write(profile(300, 50, 1000))
        after = self.write(profile(300, 90, 1010))
        moved = callgrind.attribute(before, after)
        self.assertEqual([(e["function"], e["change"]) for e in moved["self"]],
                         [("wsd::Kernel(int)", 40), ("wsd::Other()", 10)])
        self.assertEqual(callgrind.where(moved["self"][0]), "src/wsd/helper.h:7")  # the line that changed
        self.assertAlmostEqual(moved["self"][0]["share"], 0.8)
        self.assertEqual([(e["function"], e["change"]) for e in moved["inclusive"]],
                         [("main", 50), ("wsd::Kernel(int)", 40), ("wsd::Other()", 10)])

    def test_not_a_profile(self):
        with self.assertRaises(gate.BadInput):
            callgrind.Profile(self.write("hello\n"))


class GateWithHistory(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)
        self.dir = self.tmp.name

    def gate(self, *args):
        report = os.path.join(self.dir, "report-%d.json" % len(os.listdir(self.dir)))
        result = subprocess.run(["bash", GATE] + list(args) + ["--report", report], capture_output=True, text=True)
        if not os.path.exists(report):
            return result, None
        with open(report, encoding="utf-8") as stream:
            return result, json.load(stream)

    def test_stable_history_tightens_the_limit_and_attribution_names_the_function(self):
        store = os.path.join(self.dir, "history")
        write_store(store, records_for([1360] * 8, [True, False] * 4, case="workloads/k")
                    + records_for([5000 + (i % 2) * 100 for i in range(8)], [False] * 8, case="workloads/noisy"))
        base = instruction_run(os.path.join(self.dir, "base"), {"k": 1360, "noisy": 5000},
                               profiles={"k": profile(300, 50)})
        cur = instruction_run(os.path.join(self.dir, "cur"), {"k": 1374, "noisy": 5080},
                              profiles={"k": profile(300, 64)})  # +1.0 %: +14 in the inlined helper
        result, report = self.gate(base, cur, "--history", os.path.join(store, TOOLCHAIN))
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        rows = {r["case"]: r for r in report["cases"]}
        self.assertEqual((rows["workloads/k"]["verdict"], rows["workloads/k"]["limit_source"]), ("REGRESSION", "stable"))
        self.assertEqual(rows["workloads/k"]["limit"], 0.005)
        noise = math.sqrt(sum((x / y - 1) ** 2 for x, y in [(5100, 5000), (5000, 5100)] * 3 + [(5100, 5000)]) / 7)
        self.assertAlmostEqual(rows["workloads/noisy"]["limit"], 3 * noise)
        self.assertEqual(rows["workloads/noisy"]["verdict"], "ok")  # +1.6 % within 3 x its noise
        self.assertEqual(rows["workloads/k"]["functions"]["self"][0]["function"], "wsd::Kernel(int)")
        self.assertEqual(rows["workloads/k"]["functions"]["self"][0]["change"], 14)
        lines = result.stdout.splitlines()
        row = next(i for i, line in enumerate(lines) if line.startswith("workloads/k "))
        self.assertIn("wsd::Kernel(int)", lines[row + 1])
        self.assertIn("src/wsd/helper.h:7", lines[row + 1])
        self.assertIn("0.5% stable", lines[row])
        self.assertIn("limits from %s" % os.path.join(store, TOOLCHAIN), lines[-1])
        # Without the history the fixed 2 % threshold passes both.
        result, report = self.gate(base, cur, "--history", "none")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertEqual({r["limit_source"] for r in report["cases"]}, {"fixed"})

    def test_missing_profile_is_said(self):
        base = instruction_run(os.path.join(self.dir, "base"), {"k": 1000})
        cur = instruction_run(os.path.join(self.dir, "cur"), {"k": 1100}, profiles={"k": profile(300, 50)})
        result, report = self.gate(base, cur, "--history", "none")
        self.assertEqual(result.returncode, 1)
        self.assertIn("no callgrind profile of workloads/k in %s" % base, report["cases"][0]["functions_missing"])

    def test_bad_history_folder(self):
        base = instruction_run(os.path.join(self.dir, "base"), {"k": 1000})
        result, _ = self.gate(base, base, "--history", os.path.join(self.dir, "nowhere"))
        self.assertEqual(result.returncode, 2)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1)


class Store(unittest.TestCase):
    def check(self, lines, message):
        with tempfile.TemporaryDirectory() as store:
            os.makedirs(os.path.join(store, TOOLCHAIN))
            with open(os.path.join(store, TOOLCHAIN, "records.jsonl"), "w", encoding="utf-8") as stream:
                stream.write("".join(line + "\n" for line in lines))
            result = subprocess.run(["bash", HISTORY, "check", "--store", store], capture_output=True, text=True)
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn(message, result.stderr)

    def test_bad_records_are_one_line_exit_2(self):
        good = records_for([100, 101], [True, True])
        line = [json.dumps(r) for r in good]
        self.check(line + ["{not json"], "records.jsonl:3: not a JSON record")
        self.check(line + [line[0]], "records.jsonl:3: a second record of commit")
        self.check([json.dumps(dict(good[0], instructions="100"))], "key 'instructions' is \"100\"")
        self.check([json.dumps(dict(good[0], mode="cycles"))], "key 'mode' is \"cycles\"")
        self.check([json.dumps(dict(good[0], commit="abc"))], "40-digit hexadecimal")
        self.check([json.dumps(dict(good[0], toolchain="other"))], "a record of toolchain other")
        self.check([json.dumps({k: v for k, v in good[0].items() if k != "parent"})], "key 'parent' is null")
        self.check([json.dumps(dict(good[0], subject="Fix the kernel"))], "records.jsonl:1: unknown key 'subject'")

    def test_history_order_follows_the_parents_not_the_dates(self):
        records = records_for([100, 101, 102, 103, 104], [True] * 5)
        records[1]["date"], records[3]["date"] = "2026-12-09T00:00:00Z", "2026-11-01T00:00:00Z"  # rebased
        unrelated = dict(records_for([7], [True])[0], commit=commit_id(50), parent=commit_id(49),
                         date="2026-12-01T00:01:30Z")  # a second chain, between the first's dates
        places = history_store.commit_places(records + [unrelated])
        self.assertEqual(sorted(places, key=places.get), [commit_id(i) for i in range(5)] + [commit_id(50)])
        self.assertEqual([r["instructions"] for r in history_store.chain(list(reversed(records)), "workloads/a")],
                         [100, 101, 102, 103, 104])

    def test_good_records_are_counted_and_written_sorted(self):
        with tempfile.TemporaryDirectory() as store:
            records = records_for([100, 101, 102], [True] * 3)
            self.assertEqual(history_store.add_records(store, TOOLCHAIN, list(reversed(records))), 3)
            self.assertEqual(history_store.add_records(store, TOOLCHAIN, records[:1]), 0)  # no duplicate
            path = os.path.join(store, TOOLCHAIN, "records.jsonl")
            self.assertEqual([r["commit"] for r in history_store.read_records(path)], [r["commit"] for r in records])
            result = subprocess.run(["bash", HISTORY, "check", "--store", store], capture_output=True, text=True)
            self.assertEqual(result.returncode, 0)
            self.assertIn("3 records, 3 commits", result.stdout)


class Import(unittest.TestCase):
    """history.sh import of a paired time run: the median over rounds of each process's median
    repetition, per case and role, with the machine and the load range."""

    def paired(self, folder, dirty=False):
        head = subprocess.run(["git", "-C", ROOT, "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
        values = {}
        for role, scale in (("baseline", 1.0), ("current", 1.1)):
            os.makedirs(os.path.join(folder, role))
            with open(os.path.join(folder, role, "meta.json"), "w", encoding="utf-8") as stream:
                json.dump({"mode": "time", "commit": head, "dirty": dirty, "toolchain": TOOLCHAIN, "cpu": "Test CPU",
                           "cores": 2, "load_samples": [1.5, 3.25, 2.0], "pairing": {"id": "p-1", "role": role}}, stream)
            for k in range(4):
                for j, name in enumerate(("BM_A", "BM_B")):
                    times = [scale * (1 + j) * (1 + 0.01 * k) * t for t in (1.0, 1.2, 0.9)]  # median 1.0
                    values.setdefault((role, name), []).append(scale * (1 + j) * (1 + 0.01 * k))
                    rows = [{"name": name, "run_name": name, "run_type": "iteration", "cpu_time": t, "time_unit": "ms"}
                            for t in times]
                    with open(os.path.join(folder, role, "wsd_x_bench.session-%d.case-%d.json" % (k + 1, j)), "w") as out:
                        json.dump({"benchmarks": rows}, out)
        return head, values

    def test_paired_run_medians(self):
        with tempfile.TemporaryDirectory() as tmp:
            head, values = self.paired(os.path.join(tmp, "pair"))
            store = os.path.join(tmp, "store")
            result = subprocess.run(["bash", HISTORY, "import", os.path.join(tmp, "pair"), "--store", store],
                                    capture_output=True, text=True)
            self.assertEqual(result.returncode, 0, result.stderr)
            records = history_store.read_records(os.path.join(store, TOOLCHAIN, "records.jsonl"))
            # Both roles measured the same commit in one paired run: one record per case (the first role's).
            self.assertEqual(sorted(r["case"] for r in records), ["wsd_x_bench/BM_A", "wsd_x_bench/BM_B"])
            for r in records:
                rounds = sorted(values[("baseline", r["case"].split("/")[1])])
                self.assertAlmostEqual(r["seconds"], 1e-3 * (rounds[1] + rounds[2]) / 2, places=15)
                self.assertEqual((r["mode"], r["rounds"], r["pairing"], r["commit"]), ("time", 4, "p-1", head))
                self.assertEqual((r["machine"], r["load"]), ("Test CPU, 2 cores", [1.5, 3.25]))

    def test_a_dirty_tree_is_refused(self):
        with tempfile.TemporaryDirectory() as tmp:
            self.paired(os.path.join(tmp, "pair"), dirty=True)
            result = subprocess.run(["bash", HISTORY, "import", os.path.join(tmp, "pair"), "--store",
                                     os.path.join(tmp, "store")], capture_output=True, text=True)
            self.assertEqual(result.returncode, 2)
            self.assertEqual(len(result.stderr.strip().splitlines()), 1)
            self.assertIn("dirty", result.stderr)


if __name__ == "__main__":
    unittest.main()
