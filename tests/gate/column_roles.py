"""The column roles of tools/gate/roles.json against what wsd writes (ctest gate.column_roles).

Runs the smallest experiment of every kind (tests/gate/kinds/*.yaml) with the wsd binary (WSD_BIN)
and checks, for every table the roles declare:
  - every column wsd wrote has exactly one role (a new column with no role fails here);
  - every name of the role table matches a column wsd wrote (no stale entry);
  - the roles this test states below: the parameters, contracts and timings of each kind.
The kinds of roles.json are the kinds wsd knows (its error for an unknown kind lists them).
"""

import csv
import os
import re
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
KINDS_DIR = os.path.join(ROOT, "tests", "gate", "kinds")
sys.path.insert(0, os.path.join(ROOT, "tools", "gate"))
import roles  # noqa: E402

WSD = os.path.abspath(os.environ.get("WSD_BIN", os.path.join(ROOT, "build", "bin", "wsd")))
CONFIGS = {"moments": "moments.yaml", "density": "density.yaml", "plan": "plan.yaml",
           "dexterity-maps": "dexterity_maps.yaml", "dexterity-paths": "dexterity_paths.yaml",
           "reach-maps": "reach_maps.yaml", "reach-accuracy": "reach_accuracy.yaml"}
ENGINE = {"parameter": {"run_key"}, "contract": {"status"}, "informational": {"run", "error"}}
# What this test states: the columns of each role that are not results or informational.
STATED = {
    ("moments", "rows.csv"): {
        "parameter": {"experiment", "robot", "joints", "order", "backend", "samples", "sampler", "cells",
                      "angular_nodes", "repetition", "seed"},
        "contract": set(), "timing": {"time_s", "exact_time_s"}},
    ("density", "rows.csv"): {
        "parameter": {"experiment", "robot", "method", "fitter", "order", "depth", "beta", "batches", "samples",
                      "cells", "moments", "solver", "components"},
        "contract": {"converged", "termination", "final_residual"}, "timing": {"time_s"}},
    ("plan", "rows.csv"): {
        "parameter": {"sweep.seeds", "objective", "gamma", "form", "planner", "seed"},
        "contract": {"reached", "stopped_by", "ompl_status", "trajectory_finished"},
        "timing": {"planning_time_s", "setup_time_s", "first_solution_time_s"}},
    ("dexterity-paths", "rows.csv"): {
        "parameter": {"scene", "objective", "planner", "seed"}, "contract": {"reached", "ompl_status"},
        "timing": {"planning_time_s"}},
    ("dexterity-maps", "rows.csv"): {
        "parameter": {"experiment", "group", "first_row", "rows", "measures"}, "contract": set(),
        "timing": {"time_s"}},
    ("dexterity-maps", "maps.csv"): {"parameter": {"x", "y"}, "contract": {"branches"}, "timing": set()},
    ("reach-maps", "rows.csv"): {
        "parameter": {"experiment", "robot", "cell", "samples", "weight", "orientation_cells", "sampler", "seed"},
        "contract": {"cells_hit"}, "timing": {"time_s", "samples_per_s"}},
    ("reach-accuracy", "rows.csv"): {
        "parameter": {"experiment", "robot", "method", "cell", "samples", "orientation_cells", "orientations", "order",
                      "threshold"},
        "contract": set(), "timing": {"time_s"}},
    ("dexterity-maps", "correlations.csv"): {
        "parameter": {"measure_a", "measure_b"}, "contract": {"points"}, "timing": set()},
}


def header(path):
    with open(path, newline="") as stream:
        return next(csv.reader(stream))


class ColumnRoles(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.roles = roles.Roles()
        cls.written = {}
        for kind, config in CONFIGS.items():
            out = os.path.join(cls.tmp.name, kind)
            result = subprocess.run([WSD, "run", os.path.join(KINDS_DIR, config), "--out", out],
                                    capture_output=True, text=True, cwd=KINDS_DIR)
            if result.returncode != 0:
                raise AssertionError("wsd run %s: exit %d: %s" % (config, result.returncode, result.stderr[-400:]))
            for table in cls.roles.kinds.get(kind, {}):
                path = os.path.join(out, table)
                if os.path.isfile(path):
                    cls.written[(kind, table)] = header(path)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_the_kinds_with_roles_are_the_kinds_wsd_knows(self):
        with tempfile.NamedTemporaryFile("w", suffix=".yaml") as config:
            config.write("kind: no-such-kind\n")
            config.flush()
            result = subprocess.run([WSD, "run", config.name, "--list"], capture_output=True, text=True)
        self.assertEqual(result.returncode, 2, result.stderr)
        known = re.search(r"\(valid: ([^)]*)\)", result.stderr)
        self.assertIsNotNone(known, result.stderr)
        self.assertEqual(set(self.roles.kinds), set(known.group(1).split(", ")))
        self.assertEqual(set(CONFIGS), set(self.roles.kinds))

    def test_every_declared_table_is_written(self):
        for kind, tables in self.roles.kinds.items():
            for table in tables:
                self.assertIn((kind, table), self.written, "%s does not write %s" % (kind, table))

    def test_every_written_column_has_exactly_one_role(self):
        for (kind, table), columns in self.written.items():
            rules = self.roles.tables(kind, kind)[table]
            for column in columns:
                matching = {r.role for r in rules if r.matches(column)}
                self.assertEqual(len(matching), 1, "%s %s: column %s has roles %s" % (kind, table, column, matching))

    def test_every_name_of_the_role_table_matches_a_written_column(self):
        for (kind, table), columns in self.written.items():
            for rule in self.roles.kinds[kind][table]:
                self.assertTrue(any(rule.matches(c) for c in columns), "%s: no column of %s" % (rule.where, table))
        every_rows = [c for (kind, table), columns in self.written.items() if table == "rows.csv" for c in columns]
        for rule in self.roles.every_rows:
            self.assertTrue(any(rule.matches(c) for c in every_rows), "%s: no column of any rows.csv" % rule.where)

    def test_the_stated_roles(self):
        for (kind, table), stated in STATED.items():
            columns = self.written[(kind, table)]
            rules = self.roles.tables(kind, kind)[table]
            for role, expected in stated.items():
                engine = ENGINE.get(role, set()) if table == "rows.csv" else set()
                actual = {c for c in columns if roles.role_of(c, rules).role == role}
                self.assertEqual(actual, expected | engine, "%s %s %s" % (kind, table, role))


if __name__ == "__main__":
    unittest.main()
