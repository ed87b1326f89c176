"""Tests of the reproduction verdict (tools/gate/verdict.py, scripts/reproduce.sh) on a repository
made here: the committed density_fig2 and density_accuracy references as the references, copies
of them (altered where a test says so) as the fresh runs. What each verdict must be follows from
the alteration and the tolerances of tools/gate/roles.json."""

import csv
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
VERDICT = os.path.join(ROOT, "tools", "gate", "verdict.py")
REPRODUCE = os.path.join(ROOT, "scripts", "reproduce.sh")
STAMP = "20261224T000000Z"


def read_rows(path):
    with open(path, newline="") as stream:
        reader = csv.DictReader(stream)
        return reader.fieldnames, list(reader)


def write_rows(path, header, rows):
    with open(path, "w", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=header, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)


class Verdict(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix="wsd-verdict.")
        self.addCleanup(shutil.rmtree, self.root, True)
        for experiment in ("density_fig2", "density_accuracy"):
            os.makedirs(os.path.join(self.root, "experiments", experiment))
            open(os.path.join(self.root, "experiments", experiment, "experiment.yaml"), "w").close()
            reference = os.path.join(self.root, "results", experiment, "reference")
            os.makedirs(reference)
            for name in ("rows.csv", "meta.json"):
                shutil.copy(os.path.join(ROOT, "results", experiment, "reference", name), reference)
            shutil.copytree(reference, os.path.join(self.root, "results", experiment, STAMP))

    def verdict(self, *args):
        return subprocess.run([sys.executable, VERDICT, "--root", self.root] + list(args), capture_output=True,
                              text=True)

    def alter(self, experiment, column, factor, folder="reference", row=0):
        """Multiplies one value of a run by factor; returns its run_key."""
        path = os.path.join(self.root, "results", experiment, folder, "rows.csv")
        header, rows = read_rows(path)
        rows[row][column] = repr(float(rows[row][column]) * factor)
        write_rows(path, header, rows)
        return rows[row]["run_key"]

    def test_an_identical_run_reproduces_with_its_expected_failures(self):
        result = self.verdict("compare", STAMP, "density_fig2", "density_accuracy")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        header, rows = read_rows(os.path.join(ROOT, "results", "density_accuracy", "reference", "rows.csv"))
        failed = sum(r["status"] != "ok" for r in rows)
        self.assertEqual(result.stdout.splitlines(), [
            "verdict: density_fig2: reproduced (1 runs, 0 expected failures)",
            "verdict: density_accuracy: reproduced (%d runs, %d expected failures)" % (len(rows), failed),
            "verdict: all reproduced"])
        with open(os.path.join(self.root, "results", STAMP + "-verdict.md")) as stream:
            table = stream.read()
        self.assertIn("| density_accuracy | reproduced | %d | %d | 0 | - |" % (len(rows), failed), table)
        self.assertIn("**all reproduced**", table)

    def test_a_reference_value_altered_by_5_percent_differs_naming_run_and_column(self):
        key = self.alter("density_fig2", "log_likelihood", 1.05)  # -1.477 -> -1.551: 0.074 nats > 0.01
        result = self.verdict("compare", STAMP, "density_fig2")
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        line = result.stdout.splitlines()[0]
        self.assertTrue(line.startswith("verdict: density_fig2: differs (1 of 1 runs; first: %s log_likelihood -1.55"
                                        % key), line)
        self.assertTrue(line.endswith("-> -1.477014669)"), line)
        self.assertEqual(result.stdout.splitlines()[-1], "verdict: 1 of 1 experiments differ")

    def test_a_better_value_beyond_tolerance_differs_too_and_one_within_reproduces(self):
        self.alter("density_fig2", "log_likelihood", 0.95, folder=STAMP)  # higher: better, still not reproduced
        self.assertEqual(self.verdict("compare", STAMP, "density_fig2").returncode, 1)
        self.alter("density_fig2", "log_likelihood", 1 / 0.95, folder=STAMP)
        self.alter("density_fig2", "hellinger", 1.05, folder=STAMP)  # within its 25 %
        result = self.verdict("compare", STAMP, "density_fig2")
        self.assertEqual(result.returncode, 0, result.stdout)

    def test_a_failure_that_changes_its_reason_differs(self):
        path = os.path.join(self.root, "results", "density_accuracy", STAMP, "rows.csv")
        header, rows = read_rows(path)
        failed = [r for r in rows if r["status"] != "ok"][0]
        failed["error"] = "maxent not-converged: Newton stopped after 2 steps"
        write_rows(path, header, rows)
        result = self.verdict("compare", STAMP, "density_accuracy")
        self.assertEqual(result.returncode, 1)
        self.assertIn("error maxent ", result.stdout)
        self.assertIn("-> maxent not-converged)", result.stdout.splitlines()[0])

    def assert_bad(self, result, fragment):
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn(fragment, result.stderr)

    def test_bad_references(self):
        self.assert_bad(self.verdict("check", "nowhere"), "no experiments/nowhere/experiment.yaml")
        shutil.rmtree(os.path.join(self.root, "results", "density_fig2", "reference"))
        self.assert_bad(self.verdict("check", "density_fig2"), "no reference folder results/density_fig2/reference")
        with open(os.path.join(self.root, "results", "density_accuracy", "reference", "rows.csv"), "a") as stream:
            stream.write("7,torn\n")
        self.assert_bad(self.verdict("check", "density_accuracy"), "rows.csv:%d: 2 fields" % (
            len(read_rows(os.path.join(ROOT, "results", "density_accuracy", "reference", "rows.csv"))[1]) + 2))


class ReproduceArguments(unittest.TestCase):
    """scripts/reproduce.sh refuses bad input with one line, exit 2, before it builds or runs anything."""

    def test_unknown_experiment_and_too_many_arguments(self):
        before = set(os.listdir(os.path.join(ROOT, "results")))
        for args, fragment in ((["no_such_experiment"], "unknown experiment 'no_such_experiment' (known: "),
                               (["density_fig2", "pass_ur10e"], "too many arguments")):
            result = subprocess.run(["bash", REPRODUCE] + args, capture_output=True, text=True)
            self.assertEqual(result.returncode, 2, result.stderr)
            self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
            self.assertIn(fragment, result.stderr)
        self.assertEqual(set(os.listdir(os.path.join(ROOT, "results"))), before)


if __name__ == "__main__":
    unittest.main()
