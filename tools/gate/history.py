"""The performance history (docs/gate.md, "Performance history"): records what the fixed
workloads count at each commit of main, into the store (store.py).

  history.py record [REV | A..B] [--store DIR] [--work DIR] [--filter REGEX] [--repo DIR]
  history.py status [--store DIR] [--repo DIR]
  history.py import RUN [--store DIR]
  history.py check [--store DIR]

record builds every commit (REV alone, the first-parent commits of A..B oldest first, or without
either every first-parent commit of HEAD after the newest recorded one) in a git worktree of its
own under WORK (default build-history/ of this tree), only the wsd_workloads target of the
instruction build's configuration (ccache shared between worktrees), counts it with this tree's
scripts/bench.sh, keeps its profiles in WORK/profiles/COMMIT/ and adds the records. Commits
already in the store are skipped (so a killed record resumes); a commit that does not build is
reported (WORK/logs/COMMIT.log) and gets no record. It refuses (exit 2, nothing written) a
detached HEAD or a tree with changes outside results/history.
status prints "history: N commits behind HEAD": the first-parent commits after the newest
recorded one that change what the workloads are built from (CODE_PATHS), and the cases with
fewer than MIN_POINTS records.
Exit 0 done, 1 a commit did not build, 2 bad input.
"""

import argparse
import datetime
import fcntl
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import callgrind  # noqa: E402
import store  # noqa: E402
from benchrun import load_run  # noqa: E402
from common import BadInput, load_json, run_tool  # noqa: E402
from limits import RESOLUTION  # noqa: E402
from record_schema import MAX_COUNT, MAX_TEXT, shown  # noqa: E402
from stats import median  # noqa: E402

ROOT = store.ROOT
# What wsd_workloads is built from (a commit touching none of these leaves every count as it was).
CODE_PATHS = ("src/", "bench/", "cmake/", "CMakeLists.txt", "configs/")
MIN_POINTS = 5


def fail(message):
    raise BadInput(message)


# ---------------------------------------------------------------------------------------- git


def git(*args, cwd=ROOT, check=True):
    result = subprocess.run(["git", "-C", cwd] + list(args), capture_output=True, text=True,
                            env=dict(os.environ, TZ="UTC"))  # format-local dates are UTC, as a record's "Z" says
    if check and result.returncode != 0:
        fail("git %s: %s" % (" ".join(args), (result.stderr.strip().splitlines() or ["failed"])[-1]))
    return result.stdout


def commits_of(spec, cwd=ROOT):
    """The commits of REV or A..B (first parents, oldest first), full ids."""
    if ".." in spec:
        listed = git("rev-list", "--first-parent", "--reverse", spec, "--", cwd=cwd).split()
        if not listed:
            fail("%s: no commits in this range" % spec)
        return listed
    found = git("rev-parse", "--verify", "--quiet", spec + "^{commit}", cwd=cwd, check=False).strip()
    if not found:
        fail("%s: not a commit of %s" % (spec, cwd))
    return [found]


def changes_code(commit, parent, cwd=ROOT):
    """Whether the commit changed what the workloads are built from (CODE_PATHS)."""
    if parent:
        changed = git("diff", "--name-only", parent, commit, cwd=cwd).split()
    else:
        changed = git("ls-tree", "-r", "--name-only", commit, cwd=cwd).split()
    return any(path.startswith(CODE_PATHS) for path in changed)


def commit_info(commit, cwd=ROOT):
    """The record fields of a commit: commit, parent (first), date (committer, UTC), code_changed."""
    out = git("show", "-s", "--format=%H%n%P%n%cd", "--date=format-local:%Y-%m-%dT%H:%M:%SZ", commit, cwd=cwd)
    full, parents, date = (out.split("\n") + ["", "", ""])[:3]
    parent = parents.split()[0] if parents.split() else ""
    return {"commit": full, "parent": parent, "date": date, "code_changed": changes_code(full, parent, cwd)}


def subjects(cwd=ROOT):
    """{commit: subject} of every commit reachable from a ref: git holds them, the records do not."""
    out = git("log", "--all", "--format=%H%x09%s", cwd=cwd, check=False)
    return dict(line.split("\t", 1) for line in out.splitlines() if "\t" in line)


def subject(commit, cwd=ROOT):
    return git("show", "-s", "--format=%s", commit, cwd=cwd, check=False).strip()


def newest_recorded(done, cwd=ROOT):
    """(index, line): HEAD's first-parent commits, newest first, and the index of the newest one
    in `done` (None when none is)."""
    line = git("rev-list", "--first-parent", "HEAD", cwd=cwd).split()
    for index, commit in enumerate(line):
        if commit in done:
            return index, line
    return None, line


def require_branch_and_clean(cwd):
    """Bad input for a detached HEAD or tracked changes outside results/history."""
    if git("symbolic-ref", "-q", "HEAD", cwd=cwd, check=False).strip() == "":
        fail("%s: HEAD is detached; record the history from a branch (git switch main)" % cwd)
    dirty = git("status", "--porcelain", "--untracked-files=no", "--", ".", ":(exclude)results/history",
                cwd=cwd).splitlines()
    if dirty:
        fail("%s: the tree has uncommitted changes (%s%s); commit or stash them before recording"
             % (cwd, dirty[0][3:], " and %d more" % (len(dirty) - 1) if len(dirty) > 1 else ""))


def lag(folder, repo=ROOT):
    """(commits behind, the newest recorded commit or None, [(toolchain, mode, case, points)] of
    the cases with fewer than MIN_POINTS commits): the history against HEAD."""
    stores = store.load_store(folder)
    done = {r["commit"] for records in stores.values() for r in records if r["mode"] == "instructions"}
    index, line = newest_recorded(done, cwd=repo)
    pending = line if index is None else line[:index]
    parents = line[1:len(pending) + 1] + [""] * (len(pending) + 1 - len(line))
    behind = sum(changes_code(commit, parent, repo) for commit, parent in zip(pending, parents))
    sparse = []
    for toolchain, records in sorted(stores.items()):
        points = {}
        for r in records:
            points.setdefault((r["mode"], r["case"]), set()).add(r["commit"])
        sparse += [(toolchain, mode, case, len(c)) for (mode, case), c in sorted(points.items()) if len(c) < MIN_POINTS]
    return behind, (line[index] if index is not None else None), sparse


# ---------------------------------------------------------------------------------------- record


def configure_args(source, build):
    """The instruction build's configuration (scripts/bench.sh's: portable, no tests, -g)."""
    return ["cmake", "-S", source, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release", "-DWSD_NATIVE=OFF",
            "-DWSD_BUILD_TESTS=OFF", "-DCMAKE_CXX_FLAGS=-g"]


def log(message):
    print("history: %s" % message, file=sys.stderr, flush=True)


def run_logged(command, log_path, cwd, env):
    with open(log_path, "a", encoding="utf-8") as stream:
        stream.write("$ %s\n" % " ".join(command))
        stream.flush()
        return subprocess.run(command, cwd=cwd, env=env, stdout=stream, stderr=subprocess.STDOUT).returncode


def recorded_commits(folder):
    done = {}
    for toolchain, records in store.load_store(folder).items():
        for r in records:
            if r["mode"] == "instructions":
                done.setdefault(r["commit"], set()).add(toolchain)
    return done


def worktree(work, commit, repo):
    tree = os.path.join(work, "trees", commit[:12])
    if os.path.isdir(tree):
        head = git("rev-parse", "HEAD", cwd=tree, check=False).strip()
        if head == commit:
            return tree  # left by a killed record: its build folder is reused
        git("worktree", "remove", "--force", "--force", tree, cwd=repo, check=False)
        shutil.rmtree(tree, ignore_errors=True)
    git("worktree", "prune", cwd=repo)
    # Twice --force: a record killed inside `git worktree add` leaves this path registered and locked.
    git("worktree", "add", "--detach", "--force", "--force", tree, commit, cwd=repo)
    return tree


def record_commit(commit, args, repo, done):
    """Builds, counts and records one commit; 'recorded', 'skipped' or 'unbuildable'."""
    info = commit_info(commit, cwd=repo)
    label = "%s %s" % (commit[:12], subject(commit, cwd=repo)[:60])
    if commit in done:
        log("%s: already recorded (%s), skipped" % (label, ", ".join(sorted(done[commit]))))
        return "skipped"
    work = args.work
    for sub in ("trees", "logs", "profiles", "runs"):
        os.makedirs(os.path.join(work, sub), exist_ok=True)
    log_path = os.path.join(work, "logs", commit[:12] + ".log")
    open(log_path, "w").close()
    tree = worktree(work, commit, repo)
    build = os.path.join(tree, "build-instructions")
    env = dict(os.environ, CCACHE_BASEDIR=tree, CCACHE_NOHASHDIR="1")
    started = datetime.datetime.now()
    log("%s: building wsd_workloads in %s" % (label, os.path.relpath(tree, ROOT)))
    if (run_logged(configure_args(tree, build), log_path, tree, env) != 0 or
            run_logged(["cmake", "--build", build, "--target", "wsd_workloads", "--", "-j%d" % (os.cpu_count() or 1)],
                       log_path, tree, env) != 0):
        log("%s: does not build: no record (log: %s)" % (label, log_path))
        return "unbuildable"
    run = os.path.join(work, "runs", commit[:12])
    bench = ["bash", os.path.join(ROOT, "scripts", "bench.sh"), "--mode", "instructions", "--out", run]
    if args.filter:
        bench += ["--filter", args.filter]
    env = dict(os.environ, WSD_INSTRUCTIONS_BUILD_DIR=build)
    if run_logged(bench, log_path, ROOT, env) != 0:
        log("%s: the workloads failed under callgrind: no record (log: %s)" % (label, log_path))
        return "unbuildable"
    meta = load_json(os.path.join(run, "meta.json"))
    if meta.get("commit") != commit or meta.get("dirty"):
        fail("%s: bench.sh measured %s (dirty %s), not the commit's clean tree" % (run, meta.get("commit"), meta.get("dirty")))
    toolchain = store.check_toolchain(meta.get("toolchain"), os.path.join(run, "meta.json"))
    profiles = os.path.join(work, "profiles", commit)
    os.makedirs(profiles, exist_ok=True)
    parent_profiles = os.path.join(work, "profiles", info["parent"]) if info["parent"] else None
    records = []
    for row in load_json(os.path.join(run, "workloads.json"))["benchmarks"]:
        name = row["name"]
        profile = os.path.join(profiles, name + ".callgrind.gz")
        os.replace(os.path.join(run, "%s.%d.callgrind.gz" % (name, row["repetition_index"])), profile)
        record = dict(info, case="workloads/" + name, mode="instructions", toolchain=toolchain,
                      instructions=whole_count(row.get("instructions"), "%s: case %s" % (run, name)))
        parent_profile = os.path.join(parent_profiles, name + ".callgrind.gz") if parent_profiles else None
        if parent_profile and os.path.isfile(parent_profile):
            moved = callgrind.attribute(parent_profile, profile, top=3)
            if abs(moved["current_total"] / moved["baseline_total"] - 1.0) >= RESOLUTION:
                record["functions"] = [{"function": e["function"][:MAX_TEXT], "where": callgrind.where(e)[:MAX_TEXT],
                                        "change": e["change"]} for e in moved["self"]]
        records.append(record)
    added = store.add_records(args.store, toolchain, records, run)
    shutil.rmtree(run, ignore_errors=True)
    git("worktree", "remove", "--force", tree, cwd=repo, check=False)
    seconds = (datetime.datetime.now() - started).total_seconds()
    log("%s: recorded %d cases in %s/%s (%.0f s, load %s)" % (
        label, added, os.path.relpath(args.store, ROOT), toolchain, seconds,
        " ".join("%.2f" % x for x in os.getloadavg())))
    done.setdefault(commit, set()).add(toolchain)
    return "recorded"


def commits_to_record(args, repo, done):
    """REV or A..B, else every first-parent commit of HEAD after the newest recorded one."""
    if args.revisions:
        return commits_of(args.revisions, cwd=repo)
    index, line = newest_recorded(done, cwd=repo)
    if index is None:
        fail("%s: no first-parent commit of HEAD is recorded in %s; name a range (A..B) to start from"
             % (repo, args.store))
    return list(reversed(line[:index]))


def record(args):
    repo = os.path.abspath(args.repo)
    require_branch_and_clean(repo)
    commits = commits_to_record(args, repo, recorded_commits(args.store))
    args.work = os.path.abspath(args.work)
    os.makedirs(args.work, exist_ok=True)
    lock = open(os.path.join(args.work, "lock"), "w")
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        fail("%s: another history.sh record is running (lock held)" % args.work)
    if not commits:
        log("nothing to record: HEAD's first-parent commits are recorded")
        return 0
    done = recorded_commits(args.store)
    outcome = {"recorded": 0, "skipped": 0, "unbuildable": 0}
    for commit in commits:
        outcome[record_commit(commit, args, repo, done)] += 1
    log("%d commits: %d recorded, %d already recorded, %d did not build" % (
        len(commits), outcome["recorded"], outcome["skipped"], outcome["unbuildable"]))
    return 1 if outcome["unbuildable"] else 0


# ---------------------------------------------------------------------------------------- import


def whole_count(value, where):
    """An instruction count as an int: only a whole number is one (int(0.5) would store 0)."""
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not 0 < value < float(MAX_COUNT) \
            or value != int(value):
        fail("%s: instruction count %s is not a whole positive number; refusing to record it" % (where, shown(value)))
    return int(value)


def time_fields(run, meta):
    """The time-mode record fields of a paired run's meta.json: pairing, machine and load."""
    where = os.path.join(run, "meta.json")
    pairing = meta.get("pairing")
    if not isinstance(pairing, dict):
        fail("%s: an unpaired time-mode run; only paired runs' medians go into the history" % run)
    loads = meta.get("load_samples") or (meta.get("load_average") or [])[:1]
    if not isinstance(loads, list) or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in loads):
        fail("%s: key 'load_samples' (or 'load_average') is %s, expected a list of numbers" % (where, shown(loads)))
    return {"pairing": pairing.get("id"), "machine": "%s, %s cores" % (meta.get("cpu", "unknown"), meta.get("cores", "?")),
            "load": [min(loads), max(loads)] if loads else []}


def import_run(args):
    """Adds a bench run's values: a paired run's medians (both commits) or an instruction run's
    counts."""
    folder = args.run.rstrip("/")
    roles = [os.path.join(folder, "baseline"), os.path.join(folder, "current")]
    if all(os.path.isfile(os.path.join(r, "meta.json")) for r in roles):
        runs = roles
    elif os.path.isfile(os.path.join(folder, "meta.json")):
        runs = [folder]
    else:
        fail("%s: not a bench run (no meta.json, nor baseline/ and current/ of a paired run)" % folder)
    added = 0
    for run in runs:
        meta, cases, _, _ = load_run(run)
        commit = meta.get("commit", "")
        if meta.get("dirty") or not store.HEX.fullmatch(str(commit)):
            fail("%s: measured a dirty or unknown tree (commit %s, dirty %s): not a commit's record" % (
                run, commit, meta.get("dirty")))
        toolchain = store.check_toolchain(meta.get("toolchain"), os.path.join(run, "meta.json"))
        info = commit_info(commit)
        records = []
        if meta["mode"] == "instructions":
            for case, counts in sorted(cases.items()):
                where = "%s: case %s" % (run, case)
                whole = sorted(whole_count(c, where) for c in counts)  # the lower median: a measured count
                records.append(dict(info, case=case, mode="instructions", toolchain=toolchain,
                                    instructions=whole[(len(whole) - 1) // 2]))
        else:
            fields = time_fields(run, meta)
            for case, rounds in sorted(cases.items()):
                records.append(dict(info, case=case, mode="time", toolchain=toolchain, rounds=len(rounds),
                                    seconds=median([median(v) for v in rounds.values()]), **fields))
        added += store.add_records(args.store, toolchain, records, run)
    log("added %d records from %s" % (added, folder))
    return 0


def require_store(folder):
    if not os.path.isdir(folder):
        fail("--store %s: %s" % (folder, "is not a folder" if os.path.lexists(folder) else "no such folder"))


def check(args):
    """Reads every record; prints per toolchain the records, commits and cases and a digest of
    every (commit, case, mode, pairing, value), so that a migration shows it lost nothing."""
    require_store(args.store)
    for toolchain, records in store.load_store(args.store).items():
        print("%s: %d records, %d commits, %d cases, values %s" % (
            toolchain, len(records), len({r["commit"] for r in records}), len({r["case"] for r in records}),
            store.digest(records)))
    return 0


def status(args):  # a store not yet made is a history with nothing recorded
    behind, newest, sparse = lag(args.store, os.path.abspath(args.repo))
    print("history: %d commits behind HEAD (newest recorded: %s)" % (behind, newest[:12] if newest else "none"))
    for toolchain, mode, case, points in sparse:
        print("history: %s %s (%s) has %d points, fewer than %d" % (toolchain, case, mode, points, MIN_POINTS))
    return 0


def main():
    usage = "scripts/history.sh record [REV | A..B] | status | import RUN | publish OUT | check"
    parser = argparse.ArgumentParser(prog="history.sh", description=__doc__.split("\n\n")[0])
    parser.error = lambda message: fail("%s (usage: %s)" % (message, usage))
    commands = parser.add_subparsers(dest="command")
    for name in ("record", "status", "import", "check"):
        sub = commands.add_parser(name)
        sub.error = parser.error
        sub.add_argument("--store", default=store.STORE, help="the history folder (default results/history)")
        if name == "record":
            sub.add_argument("revisions", nargs="?", help="a commit or a range A..B (default: the first-parent "
                             "commits of HEAD after the newest recorded one)")
            sub.add_argument("--work", default=os.path.join(ROOT, "build-history"),
                             help="worktrees, logs and profiles (default build-history/)")
            sub.add_argument("--filter", help="record only the workloads matching this regular expression")
        if name in ("record", "status"):
            sub.add_argument("--repo", default=ROOT, help="the repository whose commits to record (default this tree's)")
        elif name == "import":
            sub.add_argument("run")
    args = parser.parse_args()
    if args.command is None:
        fail("a command is required (usage: %s)" % usage)
    args.store = os.path.abspath(args.store)
    return {"record": record, "status": status, "import": import_run, "check": check}[args.command](args)


if __name__ == "__main__":
    run_tool("history", main)
