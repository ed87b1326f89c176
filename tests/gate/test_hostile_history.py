"""The history tools against hostile and careless input (publish onto folders it did not write,
injected dates and markup, toolchain paths, fractional counts, bad bisect options, a missing store;
docs/gate.md, "What a record may hold", "Dashboard"): each fixture is the input of the probe that
broke them, and each test checks the exit code, the one-line message and that the
files around are left as they were.
"""

import datetime
import json
import os
import resource
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

from test_history import HISTORY, ROOT, TOOLCHAIN, commit_id, instruction_run, records_for, write_store
import history  # noqa: E402 (tools/gate is on the path from test_history)

BISECT = os.path.join(ROOT, "scripts", "gate-bisect.sh")
HEAD = subprocess.run(["git", "-C", ROOT, "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()


def snapshot(folder):
    """{path: content} of everything under folder (a symlink as its target, a folder as None)."""
    found = {}
    for top, folders, files in os.walk(folder):
        for name in folders + files:
            path = os.path.join(top, name)
            key = os.path.relpath(path, folder)
            if os.path.islink(path):
                found[key] = "-> " + os.readlink(path)
            elif os.path.isdir(path):
                found[key] = None
            else:
                with open(path, "rb") as stream:
                    found[key] = stream.read()
    return found


def time_record(**changes):
    record = {"commit": commit_id(0), "parent": "", "date": "2026-12-01T00:00:00Z", "case": "wsd_x_bench/BM_A",
              "mode": "time", "toolchain": TOOLCHAIN, "code_changed": True, "seconds": 0.002, "rounds": 4,
              "pairing": "p-1", "machine": "Test CPU, 2 cores", "load": [1.0, 2.0]}
    record.update(changes)
    return record


class Hostile(unittest.TestCase):
    def setUp(self):
        tmp = tempfile.TemporaryDirectory()
        self.addCleanup(tmp.cleanup)
        self.dir = tmp.name
        self.store = os.path.join(self.dir, "store")

    def run_tool(self, *args, script=HISTORY, cwd=None, **options):
        return subprocess.run(["bash", script] + list(args), capture_output=True, text=True, cwd=cwd, **options)

    def assert_refused(self, result, fragment):
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertNotIn("Traceback", result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn(fragment, result.stderr)

    def publish(self, out, *extra, **options):
        return self.run_tool("publish", out, "--no-gallery", "--store", self.store, *extra, **options)

    def good_store(self):
        write_store(self.store, records_for([1000, 1010, 1005], [True, True, True]))

    def write_lines(self, lines):
        os.makedirs(os.path.join(self.store, TOOLCHAIN), exist_ok=True)
        with open(os.path.join(self.store, TOOLCHAIN, "records.jsonl"), "w", encoding="utf-8") as stream:
            stream.write("".join(line + "\n" for line in lines))

    def others(self):
        """What lies beside the site besides the fixtures: staging or old folders left behind."""
        return sorted(n for n in os.listdir(self.dir) if ".tmp." in n or ".old." in n)


class Publish(Hostile):
    """Item 1: publish replaces only a site it wrote; item 7: OUT a file or a symlink, a full disk."""

    def folder_of_other_things(self, name):
        folder = os.path.join(self.dir, name)
        os.makedirs(os.path.join(folder, "sub"))
        for path, text in (("index.html", "<p>my page</p>"), ("thesis.tex", "\\chapter{One}"), ("sub/notes", "x")):
            with open(os.path.join(folder, path), "w", encoding="utf-8") as stream:
                stream.write(text)
        return folder

    def test_a_folder_with_an_index_html_is_not_a_site(self):
        self.good_store()
        folder = self.folder_of_other_things("thesis")
        before = snapshot(folder)
        self.assert_refused(self.publish(folder), "no .wsd-owned marker")
        self.assertEqual(snapshot(folder), before)
        self.assertEqual(self.others(), [])
        # A marker that is a symlink to a real marker counts as none.
        with open(os.path.join(self.dir, "marker"), "w", encoding="utf-8") as stream:
            stream.write("wsd-owned: site\n")
        os.symlink(os.path.join(self.dir, "marker"), os.path.join(folder, ".wsd-owned"))
        before = snapshot(folder)
        self.assert_refused(self.publish(folder), "no .wsd-owned marker")
        self.assertEqual(snapshot(folder), before)

    def test_an_empty_out_is_refused_not_the_current_folder(self):
        self.good_store()
        folder = self.folder_of_other_things("here")
        before = snapshot(folder)
        self.assert_refused(self.publish("", cwd=folder), "OUT is empty")
        self.assertEqual(snapshot(folder), before)

    def test_out_a_file_or_a_symlink(self):
        self.good_store()
        path = os.path.join(self.dir, "notes.txt")
        with open(path, "w", encoding="utf-8") as stream:
            stream.write("keep")
        self.assert_refused(self.publish(path), "is a file, not a site's folder")
        target = self.folder_of_other_things("target")
        link = os.path.join(self.dir, "link")
        os.symlink(target, link)
        before = snapshot(self.dir)
        self.assert_refused(self.publish(link), "is a symlink")
        self.assertEqual(snapshot(self.dir), before)

    def test_a_site_is_replaced_and_nothing_else_is_touched(self):
        self.good_store()
        site = os.path.join(self.dir, "site")
        bystander = self.folder_of_other_things("site.tmp.site")  # the old fixed staging name
        before = snapshot(bystander)
        result = self.publish(site)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(site, ".wsd-owned"), encoding="utf-8") as stream:
            self.assertEqual(stream.readline(), "wsd-owned: site\n")
        with open(os.path.join(site, "stale.html"), "w", encoding="utf-8") as stream:
            stream.write("from an older publish")
        result = self.publish(site)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertFalse(os.path.exists(os.path.join(site, "stale.html")))  # replaced whole
        self.assertTrue(os.path.isfile(os.path.join(site, "index.html")))
        self.assertEqual(snapshot(bystander), before)
        self.assertEqual(self.others(), ["site.tmp.site"])
        # An empty folder may be published into.
        os.makedirs(os.path.join(self.dir, "empty"))
        self.assertEqual(self.publish(os.path.join(self.dir, "empty")).returncode, 0)

    def test_a_full_disk_leaves_the_old_site(self):
        self.good_store()
        site = os.path.join(self.dir, "site")
        self.assertEqual(self.publish(site).returncode, 0)
        before = snapshot(site)

        def small_files():  # a write beyond 16 KB fails with EFBIG, as on a full disk (Python ignores SIGXFSZ)
            resource.setrlimit(resource.RLIMIT_FSIZE, (16384, 16384))
        self.assert_refused(self.publish(site, preexec_fn=small_files), "cannot write the site (File too large)")
        self.assertEqual(snapshot(site), before)
        self.assertEqual(self.others(), [])

    def test_sigterm_removes_the_staging_folder(self):
        write_store(self.store, records_for([1000 + i for i in range(6)], [True] * 6)
                    + records_for([2000 + i for i in range(6)], [True] * 6, case="workloads/b"))
        site = os.path.join(self.dir, "site")
        process = subprocess.Popen(["bash", HISTORY, "publish", site, "--no-gallery", "--store", self.store],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 60
        while not self.others() and process.poll() is None and time.time() < deadline:
            time.sleep(0.005)
        self.assertIsNone(process.poll(), "publish ended before its staging folder was seen")
        process.send_signal(signal.SIGTERM)  # bash exec'd python: the signal reaches dashboard.py
        _, error = process.communicate(timeout=60)
        self.assertEqual(process.returncode, 128 + signal.SIGTERM, error)
        self.assertNotIn("Traceback", error)
        self.assertEqual(self.others(), [])
        self.assertFalse(os.path.exists(site))


class Records(Hostile):
    """Items 3 and 7: what check refuses, publish refuses the same way; what both accept, publish
    shows escaped."""

    def refused_by_check_and_publish(self, lines, fragment):
        self.write_lines(lines)
        self.assert_refused(self.run_tool("check", "--store", self.store), fragment)
        site = os.path.join(self.dir, "site")
        self.assert_refused(self.publish(site), fragment)
        self.assertFalse(os.path.exists(site))
        self.assertEqual(self.others(), [])

    def test_hostile_values(self):
        good = records_for([1000], [True])[0]
        line = json.dumps
        cases = [
            (line(dict(good, date="<script>alert(1)</script>")), "key 'date'"),
            (line(dict(good, date="2026-13-01T00:00:00Z")), "key 'date'"),
            (line(dict(good, date="2026-12-01T00:00:00Z\n")), "key 'date'"),
            (line(dict(good, date="2026-12-01")), "key 'date'"),
            (line(dict(good, functions="kernel")), "key 'functions'"),
            (line(dict(good, functions=[{"function": 1}])), "key 'functions'"),
            (line(dict(good, functions=[{"function": "f", "where": "a.cc:1", "change": "12"}])), "key 'functions'"),
            (line(dict(good))[:-1] + ', "instructions": 1' + "0" * 400 + "}", "key 'instructions'"),
            (line(dict(good, instructions=1.5)), "key 'instructions'"),
            (line(dict(good, toolchain="../../x")), "key 'toolchain'"),
            (line(dict(good, case="workloads/a\u0000b")), "key 'case'"),
            (line(dict(good, commit=commit_id(0) + "\n")), "key 'commit'"),
            (line(time_record(seconds=1e308)), "key 'seconds'"),
            (line(time_record(seconds=0.001))[:-1] + ', "seconds": NaN}', "not a JSON record"),
            (line(time_record(load=["a", "b"])), "key 'load'"),
            (line(time_record(load=[1.0])), "key 'load'"),
            (line(time_record(load=[3.0, 1.0])), "key 'load'"),
            (line(time_record(rounds=True)), "key 'rounds'"),
            (line(time_record(pairing="../p")), "key 'pairing'"),
            ("[" * 100000 + "]" * 100000, "nested deeper than"),
            ('{"a": ' * 100000 + "1" + "}" * 100000, "nested deeper than"),
        ]
        for text, fragment in cases:
            with self.subTest(fragment=fragment, text=text[:80]):
                self.refused_by_check_and_publish([text], "records.jsonl:1: " + fragment)

    def test_record_strings_are_escaped_on_the_way_out(self):
        case = "workloads/<img src=x onerror=alert(1)>&$\\notacommand{$"  # also mathtext that does not parse
        machine = "<script>alert(2)</script> CPU"
        records = records_for([1000, 1100], [True, True], case=case)
        records[1]["functions"] = [{"function": "operator<<(</script><script>alert(3))", "where": "x.h:1", "change": 100}]
        records.append(time_record(case=case, machine=machine))
        write_store(self.store, records)
        self.assertEqual(self.run_tool("check", "--store", self.store).returncode, 0)
        site = os.path.join(self.dir, "site")
        result = self.publish(site)
        self.assertEqual(result.returncode, 0, result.stderr)
        pages = [n for n in os.listdir(site) if n.endswith(".html")]
        self.assertEqual(sorted(pages), ["case-1.html", "index.html"])
        for name in pages:
            with open(os.path.join(site, name), encoding="utf-8") as stream:
                text = stream.read()
            self.assertNotIn("<img", text, name)
            self.assertNotIn("alert(2)</script>", text, name)
            self.assertNotIn("<script>alert", text, name)
            self.assertIn("workloads/&lt;img src=x onerror=alert(1)&gt;&amp;$\\notacommand{$", text, name)
        with open(os.path.join(site, "case-1.html"), encoding="utf-8") as stream:
            text = stream.read()
        self.assertEqual(text.count("<script"), 2)  # the JSON island and site.js, nothing from a record
        start = text.index('id="case-data">') + len('id="case-data">')
        island = text[start:text.index("</script>", start)]
        self.assertEqual(json.loads(island)["time"][0]["extra"].split(", ")[2], "<script>alert(2)</script> CPU")


class Import(Hostile):
    """Items 4 and 8: the toolchain names a folder; an instruction count is a whole number."""

    def instruction_run(self, counts, toolchain=TOOLCHAIN):
        run = instruction_run(os.path.join(self.dir, "run-%d" % len(os.listdir(self.dir))), counts, toolchain)
        with open(os.path.join(run, "meta.json"), encoding="utf-8") as stream:
            meta = json.load(stream)
        with open(os.path.join(run, "meta.json"), "w", encoding="utf-8") as stream:
            json.dump(dict(meta, commit=HEAD, dirty=False), stream)
        return run

    def test_a_toolchain_is_a_name_not_a_path(self):
        store = os.path.join(self.dir, "a", "b", "store")
        os.makedirs(store)
        for toolchain in ("../../x", "..", ".", os.path.join(self.dir, "abs"), "a/b", "", "gnu 12"):
            with self.subTest(toolchain=toolchain):
                run = self.instruction_run({"k": 1000}, toolchain)
                before = snapshot(self.dir)
                result = self.run_tool("import", run, "--store", store)
                self.assert_refused(result, "meta.json: toolchain")
                self.assertEqual(snapshot(self.dir), before)

    def test_a_fractional_count_is_refused_a_whole_float_kept(self):
        write_store(self.store, records_for([1000], [True]))
        before = snapshot(self.store)
        run = self.instruction_run({"k": 0.5})
        self.assert_refused(self.run_tool("import", run, "--store", self.store), "instruction count 0.5 is not a whole")
        self.assertEqual(snapshot(self.store), before)
        self.assertEqual(self.run_tool("check", "--store", self.store).returncode, 0)  # not poisoned
        run = self.instruction_run({"k": 1234.0})
        result = self.run_tool("import", run, "--store", self.store)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(self.store, TOOLCHAIN, "records.jsonl"), encoding="utf-8") as stream:
            stored = [json.loads(line) for line in stream]
        self.assertIn(("workloads/k", 1234), [(r["case"], r["instructions"]) for r in stored])
        self.assertEqual(self.run_tool("check", "--store", self.store).returncode, 0)


class Dates(unittest.TestCase):
    def test_a_commit_date_is_utc_whatever_the_timezone(self):
        seconds = int(subprocess.run(["git", "-C", ROOT, "show", "-s", "--format=%ct", HEAD], capture_output=True,
                                     text=True).stdout)
        want = datetime.datetime.fromtimestamp(seconds, datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
        saved = os.environ.get("TZ")
        os.environ["TZ"] = "Asia/Kathmandu"  # UTC+05:45: no whole-hour mistake passes
        try:
            self.assertEqual(history.commit_info(HEAD)["date"], want)
        finally:
            if saved is None:
                del os.environ["TZ"]
            else:
                os.environ["TZ"] = saved


class Resume(Hostile):
    def test_a_worktree_left_locked_by_a_kill_is_replaced(self):
        """A record killed inside `git worktree add` leaves the path registered, locked, half made."""
        repo = os.path.join(self.dir, "repo")
        for command in (["init", "-q", repo], ["-C", repo, "commit", "-q", "--allow-empty", "-m", "one"]):
            subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t"] + command, check=True)
        commit = subprocess.run(["git", "-C", repo, "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
        work = os.path.join(self.dir, "work")
        tree = os.path.join(work, "trees", commit[:12])
        subprocess.run(["git", "-C", repo, "worktree", "add", "-q", "--detach", "--lock", tree, commit], check=True)
        shutil.rmtree(tree)
        self.assertEqual(history.worktree(work, commit, repo), tree)
        head = subprocess.run(["git", "-C", tree, "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
        self.assertEqual(head, commit)


class Messages(Hostile):
    def test_bisect_options(self):
        not_a_repo = os.path.join(self.dir, "empty")
        os.makedirs(not_a_repo)
        common = ["--repo", not_a_repo, "--work", os.path.join(self.dir, "work"), "--history-store", self.store]
        for threshold in ("nan", "inf", "-inf", "-5", "0", "101", "2%"):
            with self.subTest(threshold=threshold):
                result = self.run_tool("A", "B", "--threshold=" + threshold, *common, script=BISECT)
                self.assert_refused(result, "--threshold: '%s' is not a percentage" % threshold)
        for case in ("", " "):
            self.assert_refused(self.run_tool("A", "B", "--case", case, *common, script=BISECT), "--case: an empty name")
        self.assertEqual(os.listdir(self.dir), ["empty"])  # nothing counted, nothing written

    def test_check_of_a_missing_store(self):
        self.assert_refused(self.run_tool("check", "--store", os.path.join(self.dir, "nonexistent")), "no such folder")


if __name__ == "__main__":
    unittest.main()
