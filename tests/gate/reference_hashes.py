"""Every committed reference is current (ctest gate.reference_hashes): for each
results/<experiment>/reference and results/accuracy/<name>,

  - meta.json's config_hash is the FNV-1a 64 hash of the canonical JSON (keys sorted, compact,
    UTF-8) of the config it holds, computed here (docs/formats.md, "Results folder");
  - it is the hash of its experiment's committed config (experiments/<experiment>/experiment.yaml,
    or the accuracy reference's own experiment.yaml) as `wsd run CONFIG --list` prints it.

STALE names the references known not to be current, each with the reason; the test fails when
one of them has become current, so the list cannot outlive its reason.
"""

import glob
import json
import os
import subprocess
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
WSD = os.path.abspath(os.environ.get("WSD_BIN", os.path.join(ROOT, "build", "bin", "wsd")))
STALE = {}  # every committed reference is current


def fnv1a64(text):
    value = 0xcbf29ce484222325
    for byte in text.encode("utf-8"):
        value = ((value ^ byte) * 0x100000001b3) & 0xffffffffffffffff
    return "%016x" % value


def references():
    found = sorted(glob.glob(os.path.join(ROOT, "results", "*", "reference", "meta.json")))
    found += sorted(glob.glob(os.path.join(ROOT, "results", "accuracy", "*", "meta.json")))
    return [os.path.dirname(path) for path in found]


def config_of(folder):
    """The committed config of a reference: the accuracy reference's own experiment.yaml, else
    experiments/<experiment>/experiment.yaml."""
    own = os.path.join(folder, "experiment.yaml")
    if os.path.isfile(own):
        return own
    return os.path.join(ROOT, "experiments", os.path.basename(os.path.dirname(folder)), "experiment.yaml")


def listed_hash(config):
    result = subprocess.run([WSD, "run", config, "--list"], cwd=ROOT, capture_output=True, text=True)
    if result.returncode != 0:
        raise AssertionError("wsd run %s --list: exit %d: %s" % (config, result.returncode, result.stderr[-300:]))
    lines = [line for line in result.stdout.splitlines() if line.startswith("# config_hash ")]
    if len(lines) != 1:
        raise AssertionError("wsd run %s --list printed no '# config_hash' line" % config)
    return lines[0].split()[-1]


class ReferenceHashes(unittest.TestCase):
    def test_there_are_references(self):
        self.assertGreaterEqual(len(references()), 10)

    def test_the_hash_is_the_hash_of_the_config_held(self):
        for folder in references():
            with open(os.path.join(folder, "meta.json"), encoding="utf-8") as stream:
                meta = json.load(stream)
            canonical = json.dumps(meta["config"], sort_keys=True, separators=(",", ":"), ensure_ascii=False)
            self.assertEqual(meta["config_hash"], fnv1a64(canonical), folder)

    def test_every_reference_was_made_by_its_committed_config(self):
        for folder in references():
            name = os.path.relpath(folder, ROOT)
            with open(os.path.join(folder, "meta.json"), encoding="utf-8") as stream:
                meta = json.load(stream)
            current = listed_hash(config_of(folder)) == meta["config_hash"]
            if name in STALE:
                self.assertFalse(current, "%s is listed as stale (%s) but is current: remove it from STALE"
                                 % (name, STALE[name]))
            else:
                self.assertTrue(current, "%s: config_hash %s is not the hash of %s" % (
                    name, meta["config_hash"], os.path.relpath(config_of(folder), ROOT)))


if __name__ == "__main__":
    unittest.main()
