"""Tests of the accuracy gate (tools/gate/accuracy.py, roles.py) on results folders made here: the
expected verdict of every case follows from the values written and the tolerances of
tools/gate/roles.json (restated here where a test depends on them)."""

import csv
import json
import os
import sys
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools", "gate"))
import gate_harness  # noqa: E402
from gate_harness import run_gate  # noqa: E402


def write_rows(folder, rows, columns, kind="moments", table="rows.csv"):
    """A results folder as wsd run writes it: meta.json naming the kind, and the table."""
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, table), "w", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)
    with open(os.path.join(folder, "meta.json"), "w") as stream:
        json.dump({"kind": kind, "config_hash": "0"}, stream)


MOMENT_COLUMNS = ["experiment", "robot", "order", "backend", "samples", "time_s", "err_1", "err_2", "status", "error"]
MOMENT_ROWS = [
    {"experiment": "m", "robot": "ur10e", "order": 4, "backend": "exact", "samples": "", "time_s": 1e-5,
     "err_1": 0, "err_2": 0, "status": "ok", "error": ""},
    {"experiment": "m", "robot": "ur10e", "order": 4, "backend": "monte-carlo", "samples": 100000, "time_s": 0.01,
     "err_1": 0.0048, "err_2": 0.0063, "status": "ok", "error": ""},
    {"experiment": "m", "robot": "ur10e", "order": 4, "backend": "monte-carlo", "samples": 1000, "time_s": 0.001,
     "err_1": 0.05, "err_2": 0.07, "status": "ok", "error": ""},
]
DENSITY_COLUMNS = ["run", "run_key", "method", "time_s", "iterations", "converged", "termination", "initial_residual",
                   "final_residual", "log_likelihood", "status", "error"]
CERES_FIT = {"run": 0, "run_key": "agm", "method": "agm-hom", "time_s": 0.01, "iterations": 31, "converged": 1,
             "termination": "CONVERGENCE", "initial_residual": 2.6e-5, "final_residual": 3.4e-31,
             "log_likelihood": -2.079, "status": "ok", "error": ""}
PATH_COLUMNS = ["run", "run_key", "scene", "objective", "planner", "seed", "reached", "J1", "J2", "length_m",
                "planning_time_s", "ompl_status", "status", "error"]
PATH = {"run": 0, "run_key": "p1", "scene": "pass", "objective": "j1", "planner": "rrt-star", "seed": 1, "reached": 1,
        "J1": 6.5, "J2": 46.9, "length_m": 3.7, "planning_time_s": 0.4, "ompl_status": "Exact solution",
        "status": "ok", "error": ""}


class Folders(gate_harness.Folders):
    def gate(self, base_rows, cur_rows, columns, kind, table="rows.csv", expect=None):
        """(exit code, report, stdout) of the gate between two folders of one table."""
        base, cur = self.path("a"), self.path("b")
        write_rows(base, base_rows, columns, kind, table)
        write_rows(cur, cur_rows, columns, kind, table)
        report = self.path("report.json")
        code, out, err = run_gate(base, cur, "--report", report)
        if expect is not None:
            self.assertEqual(code, expect, out + err)
        with open(report, encoding="utf-8") as stream:
            return code, json.load(stream), out

    def failing(self, report):
        return sorted((c["run"], c["column"], c["baseline"], c["current"]) for c in report["cases"]
                      if c["verdict"] == "REGRESSION")

    def assert_bad(self, fragments):
        code, out, err = run_gate(self.path("a"), self.path("b"))
        self.assertEqual(code, 2, out + err)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        for fragment in fragments:
            self.assertIn(fragment, err)


class Results(Folders):
    def test_identical_and_reordered_rows_pass_and_times_are_not_compared(self):
        shuffled = [dict(r, time_s=2 * r["time_s"]) for r in reversed(MOMENT_ROWS)]
        code, report, out = self.gate(MOMENT_ROWS, shuffled, MOMENT_COLUMNS, "moments", expect=0)
        self.assertEqual(report["summary"]["ok"], 6 + 3)  # 3 runs x 2 errors, and 3 statuses
        self.assertEqual(report["counts"]["compared"], 6)

    def test_one_error_doubled_fails_naming_the_run(self):
        changed = [dict(r) for r in MOMENT_ROWS]
        changed[1]["err_2"] = 2 * changed[1]["err_2"]  # +100 % against the 50 % tolerance
        code, report, out = self.gate(MOMENT_ROWS, changed, MOMENT_COLUMNS, "moments", expect=1)
        run = "experiment=m, robot=ur10e, order=4, backend=monte-carlo, samples=100000"
        self.assertEqual(self.failing(report), [(run, "err_2", 0.0063, 0.0126)])
        self.assertIn(run + " err_2", out)

    def test_an_error_within_its_tolerance_passes_and_a_smaller_one_improves(self):
        changed = [dict(r) for r in MOMENT_ROWS]
        changed[1]["err_2"] = 1.4 * changed[1]["err_2"]
        changed[2]["err_1"] = 0.2 * changed[2]["err_1"]
        code, report, out = self.gate(MOMENT_ROWS, changed, MOMENT_COLUMNS, "moments", expect=0)
        self.assertEqual([c["column"] for c in report["cases"] if c["verdict"] == "improvement"], ["err_1"])

    def test_a_fit_that_stops_converging_fails_although_its_score_improves(self):
        capped = dict(CERES_FIT, iterations=3, converged=0, termination="NO_CONVERGENCE", final_residual=5.1e-5,
                      log_likelihood=-2.064)
        code, report, out = self.gate([CERES_FIT], [capped], DENSITY_COLUMNS, "density", expect=1)
        self.assertEqual(self.failing(report), [("agm", "converged", 1, 0), ("agm", "final_residual", 3.4e-31, 5.1e-5),
                                                ("agm", "termination", "CONVERGENCE", "NO_CONVERGENCE")])
        self.assertEqual([c["column"] for c in report["cases"] if c["verdict"] == "improvement"], ["log_likelihood"])
        line = [line for line in out.splitlines() if " converged " in line][0]
        self.assertRegex(line, r"agm converged +1 +0 .*REGRESSION")

    def test_a_fit_that_starts_converging_fails_too(self):
        loose = dict(CERES_FIT, converged=0, termination="NO_CONVERGENCE")
        code, report, out = self.gate([loose], [CERES_FIT], DENSITY_COLUMNS, "density", expect=1)
        self.assertEqual([c[1] for c in self.failing(report)], ["converged", "termination"])

    def test_final_residual_by_class(self):
        # floor 1e-10, factor 10 (roles.json): round-off residuals are one class, others within 10x.
        for before, after, same in ((3e-31, 4e-28, True), (1e-6, 9e-6, True), (1e-6, 1.1e-5, False),
                                    (2e-5, 1.9e-6, False), (5e-11, 9e-10, True), (5e-11, 1.1e-9, False)):
            code, report, out = self.gate([dict(CERES_FIT, final_residual=before)],
                                          [dict(CERES_FIT, final_residual=after)], DENSITY_COLUMNS, "density")
            self.assertEqual(code, 0 if same else 1, (before, after, out))

    def test_status_changes_fail_in_either_direction_and_failures_alike_pass(self):
        failed = dict(CERES_FIT, status="failed", log_likelihood="", converged="", termination="", final_residual="",
                      error="maxent under-resolved: log Z by 6.08e-10")
        code, report, out = self.gate([CERES_FIT], [failed], DENSITY_COLUMNS, "density", expect=1)
        self.assertEqual(self.failing(report), [("agm", "status", "ok", "failed")])
        self.assertEqual(self.gate([failed], [CERES_FIT], DENSITY_COLUMNS, "density")[0], 1)
        again = dict(failed, error="maxent under-resolved: log Z by 7.1e-10")
        code, report, out = self.gate([failed], [again], DENSITY_COLUMNS, "density", expect=1)  # only a status
        self.assertIn("nothing was compared", out)
        code, report, out = self.gate([failed, dict(CERES_FIT, run_key="b")], [again, dict(CERES_FIT, run_key="b")],
                                      DENSITY_COLUMNS, "density", expect=0)
        self.assertEqual(report["counts"]["expected_failures"], 1)
        other = dict(failed, error="maxent hessian-not-positive: the Hessian is not positive definite")
        code, report, out = self.gate([failed], [other], DENSITY_COLUMNS, "density", expect=1)
        self.assertEqual(self.failing(report), [("agm", "error", "maxent under-resolved", "maxent hessian-not-positive")])

    def test_paths_whose_costs_grow_100x_and_that_stop_reaching_fail(self):
        broken = dict(PATH, J1=650.0, J2=4690.0, length_m=370.0, reached=0)
        code, report, out = self.gate([PATH], [broken], PATH_COLUMNS, "dexterity-paths", expect=1)
        self.assertEqual([c[1] for c in self.failing(report)], ["J1", "J2", "length_m", "reached"])

    def test_a_gate_that_compares_nothing_is_inconclusive(self):
        columns = ["run", "run_key", "experiment", "group", "first_row", "rows", "measures", "time_s", "points",
                   "threads", "status", "error"]
        row = {"run": 0, "run_key": "k", "experiment": "maps", "group": "reachability", "first_row": 0, "rows": 7,
               "measures": "reachability", "time_s": 0.1, "points": 49, "threads": 2, "status": "ok", "error": ""}
        code, report, out = self.gate([row], [dict(row, time_s=9.0)], columns, "dexterity-maps", expect=1)
        self.assertIn("INCONCLUSIVE (nothing was compared", out.splitlines()[-1])

    def test_maps_and_correlations_of_dexterity_maps_are_compared(self):
        maps = ["x", "y", "density", "branches"]
        base = [{"x": -1.2, "y": -1.2, "density": 0.25, "branches": 2}, {"x": 0, "y": -1.2, "density": 0.5, "branches": 4}]
        code, report, out = self.gate(base, [dict(base[0]), dict(base[1], density=0.5000001)], maps, "dexterity-maps",
                                      table="maps.csv", expect=0)
        code, report, out = self.gate(base, [dict(base[0], density=0.26), dict(base[1], branches=2)], maps,
                                      "dexterity-maps", table="maps.csv", expect=1)
        self.assertEqual(self.failing(report), [("x=-1.2, y=-1.2", "density", 0.25, 0.26), ("x=0, y=-1.2", "branches", 4, 2)])


class Roles(Folders):
    def test_a_column_without_a_role_is_bad_input(self):
        write_rows(self.path("a"), MOMENT_ROWS, MOMENT_COLUMNS)
        write_rows(self.path("b"), [dict(r, novel=1) for r in MOMENT_ROWS], MOMENT_COLUMNS + ["novel"])
        self.assert_bad(["b/rows.csv", "column 'novel' has no role for kind 'moments'", "roles.json"])

    def test_an_unknown_kind_is_bad_input(self):
        write_rows(self.path("a"), MOMENT_ROWS, MOMENT_COLUMNS, kind="no-such-kind")
        write_rows(self.path("b"), MOMENT_ROWS, MOMENT_COLUMNS, kind="no-such-kind")
        self.assert_bad(["a/meta.json", "kind 'no-such-kind' has no column roles"])

    def test_a_reference_may_say_otherwise_and_its_roles_are_checked(self):
        changed = [dict(r) for r in MOMENT_ROWS]
        changed[1]["err_2"] = 2 * changed[1]["err_2"]
        write_rows(self.path("a"), MOMENT_ROWS, MOMENT_COLUMNS)
        write_rows(self.path("b"), changed, MOMENT_COLUMNS)
        own = os.path.join(self.path("a"), "roles.json")
        with open(own, "w") as stream:
            json.dump({"rows.csv": {"result": {"err_2": {"worse": "higher", "relative": 1.5}}}}, stream)
        self.assertEqual(run_gate(self.path("a"), self.path("b"))[0], 0)
        for spec, fragments in (({"rows.csv": {"result": {"err_9": {"worse": "higher"}}}}, ["err_9", "not a column"]),
                                ({"rows.csv": {"tolerated": ["err_2"]}}, ["unknown role 'tolerated'"]),
                                ({"rows.csv": {"result": {"err_2": {"worse": "up"}}}}, ["err_2.worse", "'up'"]),
                                ({"rows.csv": {"result": {"err_2": {"worse": "higher", "relative": -1}}}},
                                 ["err_2.relative", "-1"]),
                                ({"rows.csv": {"contract": {"err_2": {"floor": 1}}}}, ["floor and factor"]),
                                ({"maps.csv": {"parameter": ["x"]}}, ["table 'maps.csv' is not in this folder"]),
                                ({"rows.csv": {"result": {"(": {"worse": "higher"}}}}, ["not a regular expression"])):
            with open(own, "w") as stream:
                json.dump(spec, stream)
            self.assert_bad(["a/roles.json"] + fragments)

    def test_malformed_tables_are_bad_input(self):
        write_rows(self.path("a"), MOMENT_ROWS, MOMENT_COLUMNS)
        write_rows(self.path("b"), MOMENT_ROWS, MOMENT_COLUMNS)
        with open(os.path.join(self.path("b"), "rows.csv"), "a") as stream:
            stream.write("m,ur10e,4\n")
        self.assert_bad(["b/rows.csv:5", "3 fields, the header has 10"])
        os.remove(os.path.join(self.path("b"), "meta.json"))
        self.assert_bad(["rows.csv without a meta.json"])

    def test_different_runs_are_bad_input(self):
        write_rows(self.path("a"), MOMENT_ROWS, MOMENT_COLUMNS)
        write_rows(self.path("b"), MOMENT_ROWS[:2], MOMENT_COLUMNS)
        self.assert_bad(["no run experiment=m, robot=ur10e, order=4, backend=monte-carlo, samples=1000 "])


if __name__ == "__main__":
    unittest.main()
