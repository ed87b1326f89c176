"""scripts/history.sh record and scripts/gate-bisect.sh on a synthetic repository built here.

The repository mimics what the recorder builds of wsd: a CMake project whose wsd_workloads
(bench/, src/wsd/) answers --list and --case NAME and counts only the workload
(CALLGRIND_TOGGLE_COLLECT). Its one workload, spin, runs Spin(ITERATIONS): a loop whose
instruction count is linear in ITERATIONS (src/wsd/spin.h). The history has 7 commits:
ITERATIONS is 200 000 until commit JUMP, where it becomes 260 000 (+30 % of the loop's
instructions), the other commits change a comment, the README or an unrelated function. So:

- every count of a commit before JUMP equals the first commit's, every later one equals JUMP's,
  and JUMP's is about 1.3 times the first (the loop dominates);
- recording is deterministic (a second recording of a commit gives the same count);
- a record killed while it works resumes without a duplicate record or a lost commit;
- a commit that does not build is reported and gets no record (exit 1);
- the bisect between the first and the last commit names JUMP, and its attribution names Spin.
"""

import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
HISTORY = os.path.join(ROOT, "scripts", "history.sh")
BISECT = os.path.join(ROOT, "scripts", "gate-bisect.sh")
JUMP = 3

CMAKE = """cmake_minimum_required(VERSION 3.16)
project(synthetic CXX)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_executable(wsd_workloads bench/workloads.cc src/wsd/spin.cc)
target_include_directories(wsd_workloads PRIVATE src)
set_target_properties(wsd_workloads PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
"""
WORKLOADS = """#include <valgrind/callgrind.h>
#include <cstdio>
#include <cstring>
#include "wsd/spin.h"
int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "--list") == 0) { std::puts("spin"); return 0; }
  if (argc != 3 || std::strcmp(argv[1], "--case") != 0 || std::strcmp(argv[2], "spin") != 0) return 2;
  CALLGRIND_TOGGLE_COLLECT;
  const double result = wsd::Spin(ITERATIONS) + wsd::Other();
  CALLGRIND_TOGGLE_COLLECT;
  std::printf("%g\\n", result);
  return 0;
}
"""
SPIN = """#include "wsd/spin.h"
namespace wsd {
double Spin(long n) {
  volatile double sum = 0.0;
  for (long i = 0; i < n; ++i) sum = sum + 1.0 / (1.0 + i);
  return sum;
}
double Other() { return %s; }
}  // namespace wsd
"""


def git(repo, *args):
    return subprocess.run(["git", "-C", repo] + list(args), check=True, capture_output=True, text=True).stdout.strip()


def make_repository(repo):
    """The 7 commits; returns their ids, oldest first."""
    os.makedirs(os.path.join(repo, "src", "wsd"))
    os.makedirs(os.path.join(repo, "bench"))
    git(repo, "init", "-q", "-b", "main")
    git(repo, "config", "user.email", "test@example.invalid")
    git(repo, "config", "user.name", "synthetic")
    versions = [  # (ITERATIONS, Other's expression, README line, subject)
        (200000, "1.0", "one", "first"),
        (200000, "1.0", "two", "README only"),
        (200000, "2.0", "two", "Other returns 2"),
        (260000, "2.0", "two", "Spin runs 30 % longer"),
        (260000, "2.0", "three", "README again"),
        (260000, "3.0", "three", "Other returns 3"),
        (260000, "3.0", "four", "last"),
    ]
    commits = []
    for i, (iterations, other, readme, subject) in enumerate(versions):
        files = {"CMakeLists.txt": CMAKE, "bench/workloads.cc": WORKLOADS, "src/wsd/spin.cc": SPIN % other,
                 "src/wsd/spin.h": "#define ITERATIONS %d\nnamespace wsd {\ndouble Spin(long n);\ndouble Other();\n}\n"
                 % iterations, "README": readme + "\n"}
        for name, text in files.items():
            with open(os.path.join(repo, name), "w", encoding="utf-8") as stream:
                stream.write(text)
        git(repo, "add", "-A")
        subprocess.run(["git", "-C", repo, "commit", "-q", "-m", subject],
                       env=dict(os.environ, GIT_COMMITTER_DATE="2026-12-0%dT12:00:00Z" % (i + 1),
                                GIT_AUTHOR_DATE="2026-12-0%dT12:00:00Z" % (i + 1)), check=True)
        commits.append(git(repo, "rev-parse", "HEAD"))
    return commits


def records_of(store):
    found = []
    for name in sorted(os.listdir(store)):
        path = os.path.join(store, name, "records.jsonl")
        if os.path.isfile(path):
            with open(path, encoding="utf-8") as stream:
                found += [json.loads(line) for line in stream]
    return found


class SyntheticHistory(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.scratch = tempfile.mkdtemp(prefix="wsd-synthetic-history.")
        cls.repo = os.path.join(cls.scratch, "repo")
        cls.commits = make_repository(cls.repo)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.scratch, ignore_errors=True)

    def history(self, *args, store, work, check=True):
        result = subprocess.run(["bash", HISTORY] + list(args) + ["--store", store, "--work", work, "--repo", self.repo],
                                capture_output=True, text=True)
        if check and result.returncode != 0:
            self.fail("history.sh %s: exit %d\n%s" % (" ".join(args), result.returncode, result.stderr))
        return result

    def test_record_resume_and_bisect(self):
        # The bisect's own store (WORK/store): it finds every commit counted already.
        work = os.path.join(self.scratch, "work")
        store = os.path.join(work, "store")
        everything = "%s..%s" % (self.commits[0], self.commits[-1])  # commits 1 .. 6
        # A record killed while it counts its second commit.
        process = subprocess.Popen(["bash", HISTORY, "record", everything, "--store", store, "--work", work,
                                    "--repo", self.repo], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                   start_new_session=True)
        try:
            deadline = time.time() + 120
            while time.time() < deadline and not (os.path.isdir(store) and len(records_of(store)) >= 1):
                time.sleep(0.2)
        finally:
            os.killpg(process.pid, signal.SIGKILL)
            process.communicate()
        before = records_of(store)
        self.assertGreaterEqual(len(before), 1)
        self.assertLess(len(before), 6, "the record was not killed while it worked")
        # It resumes: every commit once, the one recorded before the kill skipped.
        result = self.history("record", everything, store=store, work=work)
        self.assertIn("already recorded", result.stderr)
        self.history("record", self.commits[0], store=store, work=work)
        records = records_of(store)
        self.assertEqual(sorted(r["commit"] for r in records), sorted(self.commits))
        self.assertEqual(len({(r["commit"], r["case"]) for r in records}), len(records))
        self.assertEqual(subprocess.run(["bash", HISTORY, "check", "--store", store], capture_output=True).returncode, 0)
        by_commit = {r["commit"]: r for r in records}
        counts = [by_commit[c]["instructions"] for c in self.commits]
        self.assertEqual(len(set(counts[:JUMP])), 1, counts)
        self.assertEqual(len(set(counts[JUMP:])), 1, counts)
        self.assertTrue(1.2 < counts[JUMP] / counts[0] < 1.31, counts)
        self.assertEqual([by_commit[c]["code_changed"] for c in self.commits],
                         [True, False, True, True, False, True, False])
        self.assertNotIn("subject", by_commit[self.commits[0]])  # git holds it
        self.assertEqual(git(self.repo, "show", "-s", "--format=%s", self.commits[0]), "first")
        self.assertEqual(by_commit[self.commits[JUMP]]["parent"], self.commits[JUMP - 1])
        # The jump's record names the loop's function first.
        self.assertIn("wsd::Spin(long)", by_commit[self.commits[JUMP]]["functions"][0]["function"])
        self.assertTrue(by_commit[self.commits[JUMP]]["functions"][0]["where"].startswith("src/wsd/spin.cc:"))
        # Deterministic: the same commit recorded again into another store gives the same count.
        again = os.path.join(self.scratch, "again")
        self.history("record", self.commits[JUMP], store=again, work=work)
        self.assertEqual(records_of(again)[0]["instructions"], counts[JUMP])
        # A bisect killed inside `git worktree add` left its tree registered and locked: replaced.
        killed = os.path.join(work, "bisect-tree")
        git(self.repo, "worktree", "add", "-q", "--detach", "--lock", killed, self.commits[0])
        shutil.rmtree(killed)
        # Bisect from the first to the last commit finds JUMP, with the function behind it
        # (git bisect run over the 5 commits between them, counts read back from the store).
        result = subprocess.run(["bash", BISECT, self.commits[0], self.commits[-1], "--case", "spin", "--work", work,
                                 "--history-store", os.path.join(self.scratch, "no-history"),
                                 "--repo", self.repo], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertEqual(result.stdout.strip().splitlines()[-1], self.commits[JUMP], result.stdout)
        self.assertIn("Spin runs 30 % longer", result.stdout)
        self.assertIn("wsd::Spin(long)", result.stdout)
        # Nothing rose between two commits after the jump: exit 1.
        result = subprocess.run(["bash", BISECT, self.commits[JUMP], self.commits[-1], "--work", work,
                                 "--history-store", os.path.join(self.scratch, "no-history"),
                                 "--repo", self.repo], capture_output=True, text=True)
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)

    def test_a_commit_that_does_not_build(self):
        store, work = os.path.join(self.scratch, "broken-store"), os.path.join(self.scratch, "broken-work")
        broken = os.path.join(self.scratch, "broken")
        subprocess.run(["git", "clone", "-q", self.repo, broken], check=True)
        with open(os.path.join(broken, "src", "wsd", "spin.cc"), "a", encoding="utf-8") as stream:
            stream.write("this is not C++\n")
        git(broken, "commit", "-q", "-am", "broken")
        result = subprocess.run(["bash", HISTORY, "record", "HEAD~1..HEAD", "--store", store, "--work", work,
                                 "--repo", broken], capture_output=True, text=True)
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertIn("does not build", result.stderr)
        self.assertFalse(os.path.exists(os.path.join(store)) and records_of(store))


class KeepingCurrent(unittest.TestCase):
    """record without a range, status, and the refusals, on a clone of the synthetic repository."""

    def setUp(self):
        self.scratch = tempfile.mkdtemp(prefix="wsd-history-current.")
        self.addCleanup(shutil.rmtree, self.scratch, True)
        self.commits = make_repository(os.path.join(self.scratch, "repo"))
        self.repo = os.path.join(self.scratch, "repo")
        self.store, self.work = os.path.join(self.scratch, "store"), os.path.join(self.scratch, "work")

    def run_history(self, *args):
        extra = ["--work", self.work] if args[0] == "record" else []
        return subprocess.run(["bash", HISTORY] + list(args) + ["--store", self.store, "--repo", self.repo] + extra,
                              capture_output=True, text=True)

    def status(self):
        result = self.run_history("status")
        self.assertEqual(result.returncode, 0, result.stderr)
        return result.stdout.splitlines()

    def published_index(self):
        """The index page of history.sh publish (no gallery) of the store, subjects from the repository."""
        site = os.path.join(self.scratch, "site")
        result = subprocess.run(["bash", HISTORY, "publish", site, "--no-gallery", "--store", self.store, "--repo",
                                 self.repo], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(site, "index.html"), encoding="utf-8") as stream:
            return stream.read()

    def assert_refused(self, fragment):
        before = records_of(self.store) if os.path.isdir(self.store) else []
        result = self.run_history("record")
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn(fragment, result.stderr)
        self.assertEqual(records_of(self.store) if os.path.isdir(self.store) else [], before)

    def test_status_and_record_without_a_range(self):
        # Commits 0, 2, 3 and 5 change the code (1, 4 and 6 only the README).
        self.assertEqual(self.status()[0], "history: 4 commits behind HEAD (newest recorded: none)")
        self.assert_refused("no first-parent commit of HEAD is recorded")
        self.assertEqual(self.run_history("record", self.commits[5]).returncode, 0)
        lines = self.status()
        self.assertEqual(lines[0], "history: 0 commits behind HEAD (newest recorded: %s)" % self.commits[5][:12])
        self.assertIn("workloads/spin (instructions) has 1 points, fewer than 5", lines[1])
        with open(os.path.join(self.repo, "src", "wsd", "spin.cc"), "a", encoding="utf-8") as stream:
            stream.write("// a comment changes the code\n")
        git(self.repo, "commit", "-q", "-am", "a comment")
        self.assertEqual(self.status()[0], "history: 1 commits behind HEAD (newest recorded: %s)" % self.commits[5][:12])
        self.assertIn('<span class="flag">stale</span> history: 1 commits behind HEAD', self.published_index())
        result = self.run_history("record")
        self.assertEqual(result.returncode, 0, result.stderr)
        head = git(self.repo, "rev-parse", "HEAD")
        self.assertEqual(sorted(r["commit"] for r in records_of(self.store)), sorted([self.commits[5], self.commits[6], head]))
        self.assertEqual(self.status()[0], "history: 0 commits behind HEAD (newest recorded: %s)" % head[:12])
        index = self.published_index()
        self.assertIn("history: 0 commits behind HEAD", index)
        self.assertNotIn("stale", index)
        with open(os.path.join(self.scratch, "site", "case-1.html"), encoding="utf-8") as stream:
            self.assertIn("a comment", stream.read())  # the subject, from git
        self.assertIn("nothing to record", self.run_history("record").stderr)
        git(self.repo, "checkout", "-q", "--detach")
        self.assert_refused("HEAD is detached")
        git(self.repo, "checkout", "-q", "main")
        with open(os.path.join(self.repo, "README"), "a", encoding="utf-8") as stream:
            stream.write("edited\n")
        self.assert_refused("uncommitted changes (README)")


if __name__ == "__main__":
    unittest.main()
