"""What the gate's unit tests share: the gate run in this process, and a test case with a fresh
temporary folder."""
import contextlib
import io
import os
import sys
import tempfile
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools", "gate"))
import gate  # noqa: E402


def run_gate(*args):
    """The gate's exit code, stdout and stderr, run in this process (see Command for scripts/gate.sh)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = gate.run(list(args))
        except gate.BadInput as error:
            print("gate: %s" % error, file=sys.stderr)
            code = 2
    return code, out.getvalue(), err.getvalue()


class Folders(unittest.TestCase):
    """A test case with a temporary folder of its own, removed after the test."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)

    def path(self, name):
        return os.path.join(self.tmp.name, name)
