"""The sweep scripts validate every argument and the config before anything runs or is queued
(docs/limits.md, "Scripts"): bad input is exit 2 with one line and leaves no folder behind.

Run by ctest with WSD the `wsd` command. scripts/slurm/submit.sh is checked up to the point where it
would call sbatch (its arguments and the config are checked before that); the Slurm recipe itself is
scripts/test-slurm.sh.
"""

import os
import subprocess
import tempfile
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SWEEP = os.path.join(ROOT, "scripts", "sweep-parallel.sh")
SUBMIT = os.path.join(ROOT, "scripts", "slurm", "submit.sh")
CONFIG = "kind: moments\nname: s\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\nrepetitions: 4\n"


class Scripts(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        self.config = self.write("sweep.yaml", CONFIG)

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w") as stream:
            stream.write(text)
        return path

    def run_script(self, script, *args, cwd=None):
        return subprocess.run(["bash", script, *args], capture_output=True, text=True, cwd=cwd or self.dir,
                              timeout=120, env=dict(os.environ, WSD=os.environ["WSD"]))

    def assert_refused(self, script, *args, mentions, cwd=None):
        result = self.run_script(script, *args, cwd=cwd)
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        lines = result.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertIn(mentions, lines[0])
        return result

    def leftovers(self):
        return sorted(f for f in os.listdir(self.dir) if f not in ("sweep.yaml", "bad.yaml", "target", "link"))

    def test_bad_arguments_and_configs_start_nothing(self):
        bad = self.write("bad.yaml", CONFIG.replace("exact", "cut-magic"))
        out = os.path.join(self.dir, "out")
        for script in (SWEEP, SUBMIT):
            self.assert_refused(script, self.config, "99999999999999999999", out, mentions="N")
            self.assert_refused(script, self.config, "0", out, mentions="N")
            self.assert_refused(script, self.config, "5", out, mentions="N: 5 shards for 4 runs")
            self.assert_refused(script, bad, "2", out, mentions="cut-magic")
            self.assert_refused(script, os.path.join(self.dir, "absent.yaml"), "2", out, mentions="absent.yaml")
            self.assert_refused(script, self.config, "2", "", mentions="empty")
            self.assert_refused(script, "-x", "2", out, mentions="usage")
        os.makedirs(os.path.join(self.dir, "target"))
        os.symlink(os.path.join(self.dir, "target"), os.path.join(self.dir, "link"))
        for script in (SWEEP, SUBMIT):
            self.assert_refused(script, self.config, "2", os.path.join(self.dir, "link"), mentions="symlink")
        self.assert_refused(SUBMIT, self.config, "2", out, "--time", mentions="--time: needs a value")
        self.assert_refused(SUBMIT, self.config, "2", out, "--cpus", "0", mentions="--cpus")
        self.assert_refused(SUBMIT, self.config, "2", out, "--bogus", mentions="unknown argument")
        self.assertEqual(self.leftovers(), [])
        self.assertEqual(os.listdir(os.path.join(self.dir, "target")), [])

    def test_a_sweep_into_a_folder_named_with_a_leading_dash_from_outside_the_repository(self):
        result = self.run_script(SWEEP, "--", self.config, "2", "-out")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(self.dir, "-out", "rows.csv")) as stream:
            self.assertEqual(len(stream.read().splitlines()), 5)
        # Without WSD, from a folder outside the repository, the repository's build is found.
        env = {k: v for k, v in os.environ.items() if k != "WSD"}
        default = os.path.join(ROOT, "build", "bin", "wsd")
        if os.path.realpath(os.environ["WSD"]) == os.path.realpath(default):
            result = subprocess.run(["bash", SWEEP, self.config, "2", os.path.join(self.dir, "again")],
                                    capture_output=True, text=True, cwd=self.dir, timeout=120, env=env)
            self.assertEqual(result.returncode, 0, result.stderr)


if __name__ == "__main__":
    unittest.main()
