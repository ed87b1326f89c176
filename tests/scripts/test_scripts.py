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

    def test_a_sweep_onto_a_folder_that_is_not_empty_starts_nothing(self):
        out = os.path.join(self.dir, "target")
        os.makedirs(out)
        self.write("target/thesis.tex", "precious\n")
        for script in (SWEEP, SUBMIT):
            self.assert_refused(script, self.config, "2", out, mentions="not empty")
        self.assertEqual(self.leftovers(), [])
        self.assertEqual(os.listdir(out), ["thesis.tex"])


BENCH = os.path.join(ROOT, "scripts", "bench.sh")


class Bench(unittest.TestCase):
    """scripts/bench.sh --out replaces only an earlier bench run (the .wsd-owned marker
    "wsd-owned: bench", docs/limits.md): a folder with a meta.json of any other origin — every wsd
    results folder has one — is refused before anything is built or run, and left as it was."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def refused(self, *args, mentions):
        result = subprocess.run(["bash", BENCH, *args], capture_output=True, text=True, cwd=self.dir, timeout=60)
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn(mentions, result.stderr)

    def test_out_is_replaced_only_when_it_is_a_marked_bench_run(self):
        results = os.path.join(self.dir, "results")
        os.makedirs(os.path.join(results, "sub"))
        files = {"meta.json": "{}\n", "thesis.tex": "precious\n", "sub/figure.pdf": "figure\n"}
        for name, text in files.items():
            with open(os.path.join(results, name), "w") as stream:
                stream.write(text)
        self.refused("--out", results, mentions="not a bench run")
        with open(os.path.join(results, ".wsd-owned"), "w") as stream:
            stream.write("wsd-owned: results\n")
        self.refused("--out", results, mentions="not a bench run")
        os.remove(os.path.join(results, ".wsd-owned"))
        os.symlink(os.path.join(self.dir, "elsewhere"), os.path.join(results, ".wsd-owned"))
        with open(os.path.join(self.dir, "elsewhere"), "w") as stream:
            stream.write("wsd-owned: bench\n")
        self.refused("--out", results, mentions="not a bench run")
        for name, text in files.items():
            with open(os.path.join(results, name)) as stream:
                self.assertEqual(stream.read(), text)
        self.assertEqual(sorted(f for f in os.listdir(self.dir)), ["elsewhere", "results"])

    def test_each_option_is_given_once(self):
        self.refused("--out", "a", "--out", "b", mentions="--out: given twice")
        self.refused("--out", "a", "--mode", "time", "--mode", "instructions", mentions="--mode: given twice")
        self.assertEqual(os.listdir(self.dir), [])


if __name__ == "__main__":
    unittest.main()
