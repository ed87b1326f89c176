"""The performance history (docs/gate.md, "Performance history"): per-commit records in
results/history/<toolchain>/records.jsonl, and what reads them.

  history.py record [REV | A..B] [--store DIR] [--work DIR] [--filter REGEX] [--repo DIR]
  history.py import RUN [--store DIR]
  history.py publish OUT [--store DIR] [--no-gallery]
  history.py check [--store DIR]

A record is one JSON object per line, one per commit x case x mode (x paired run, in time mode):
  commit, parent (first parent, "" for a root), date (committer date, UTC), subject, case
  (workloads/NAME, or SUITE/BENCHMARK in time mode), mode ("instructions" or "time"), toolchain,
  code_changed (the commit changed what the workloads are built from: CODE_PATHS);
  instructions: instructions (the count of scripts/bench.sh --mode instructions) and, where the
  first parent was recorded on this machine and the count moved by RESOLUTION or more, functions
  (the top three of the attribution against it, see callgrind.py);
  time: seconds (the median over rounds of each process's median repetition, the gate's value of
  a paired run), rounds, pairing (the paired run's id), machine (CPU model and cores) and load
  (the least and greatest load average sampled during the run).
The file is sorted in history order (along the parent links; then mode, case, pairing) and rewritten whole (a temporary file
renamed), so a killed `record` leaves it as it was before the commit it was on.

record builds every commit (REV alone, or the first-parent commits of A..B, oldest first) in a git
worktree of its own under WORK (default build-history/ of this tree), only the wsd_workloads
target of the instruction build's configuration (ccache shared between worktrees), counts it
with this tree's scripts/bench.sh, keeps its profiles in WORK/profiles/COMMIT/ and appends the
records. Commits already in the store are skipped; a commit that does not build is reported
(WORK/logs/COMMIT.log) and gets no record. Exit 0 all recorded or skipped, 1 a commit did not
build, 2 bad input.
"""

import argparse
import datetime
import fcntl
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import callgrind  # noqa: E402
from common import BadInput, load_json  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
STORE = os.path.join(ROOT, "results", "history")
RECORDS = "records.jsonl"
# What wsd_workloads is built from (a commit touching none of these leaves every count as it was).
CODE_PATHS = ("src/", "bench/", "cmake/", "CMakeLists.txt", "configs/")
HEX = re.compile(r"^[0-9a-f]{40}$")
COMMON_KEYS = {"commit": str, "parent": str, "date": str, "subject": str, "case": str, "mode": str,
               "toolchain": str, "code_changed": bool}
MODE_KEYS = {"instructions": {"instructions": int}, "time": {"seconds": float, "rounds": int, "pairing": str,
                                                              "machine": str, "load": list}}
# The adaptive threshold (gate.py): at least MIN_PAIRS consecutive records without a code change.
MIN_PAIRS = 3
NOISE_K = 3.0
STABLE_FLOOR = 0.005
# A count's resolution: relative changes below it are the process's own jitter, not a change (a
# few to a few thousand instructions of string work on paths and the environment, which differ
# between build folders; docs/gate.md, "Adaptive limits").
RESOLUTION = 1e-5


def fail(message):
    raise BadInput(message)


# ---------------------------------------------------------------------------------------- store


def validate(record, where):
    if not isinstance(record, dict):
        fail("%s: a record is a JSON object, not %s" % (where, type(record).__name__))
    mode = record.get("mode")
    if mode not in MODE_KEYS:
        fail("%s: key 'mode' is %r, expected 'instructions' or 'time'" % (where, mode))
    for key, kind in list(COMMON_KEYS.items()) + list(MODE_KEYS[mode].items()):
        value = record.get(key)
        ok = isinstance(value, kind) and not (kind is int and isinstance(value, bool))
        if kind is float:
            ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value) and value > 0
        if not ok:
            fail("%s: key '%s' is %s, expected %s" % (where, key, json.dumps(value), kind.__name__))
    if not HEX.match(record["commit"]) or not (record["parent"] == "" or HEX.match(record["parent"])):
        fail("%s: commit and parent must be 40-digit hexadecimal ids (parent may be empty)" % where)
    if mode == "instructions" and record["instructions"] <= 0:
        fail("%s: key 'instructions' is %d, expected a positive count" % (where, record["instructions"]))


def record_key(record):
    return (record["commit"], record["case"], record["mode"], record.get("pairing", ""))


def commit_places(records):
    """{commit: place} in history order: along the first-parent links the records carry (a
    child after its parent, whatever the dates say: a rebase rewrites committer dates), the
    chains that a missing commit separates ordered by their first commit's date."""
    dates, parents, children = {}, {}, {}
    for r in records:
        if r["commit"] not in dates:
            dates[r["commit"]], parents[r["commit"]] = r["date"], r["parent"]
            children.setdefault(r["parent"], []).append(r["commit"])
    places = {}
    starts = sorted((c for c in dates if parents[c] not in dates), key=lambda c: (dates[c], c))
    for start in starts:
        stack = [start]
        while stack:
            commit = stack.pop()
            if commit in places:
                continue
            places[commit] = len(places)
            stack.extend(sorted(children.get(commit, []), key=lambda c: (dates[c], c), reverse=True))
    for commit in sorted(dates, key=lambda c: (dates[c], c)):  # a cycle (bad parents): by date
        places.setdefault(commit, len(places))
    return places


def sorted_records(records):
    """The records in history order (commit_places), then mode, case and paired run."""
    places = commit_places(records)
    return sorted(records, key=lambda r: (places[r["commit"]], r["mode"], r["case"], r.get("pairing", "")))


def read_records(path):
    """The records of one records.jsonl; bad input (BadInput, one line) for a malformed or
    duplicated one."""
    records, seen = [], set()
    try:
        with open(path, encoding="utf-8") as stream:
            lines = stream.read().split("\n")
    except OSError as error:
        fail("%s: cannot read (%s)" % (path, error.strerror))
    except UnicodeDecodeError:
        fail("%s: not UTF-8 text" % path)
    if lines and lines[-1] == "":
        lines.pop()
    for number, line in enumerate(lines, 1):
        where = "%s:%d" % (path, number)
        try:
            record = json.loads(line)
        except ValueError as error:
            fail("%s: not a JSON record (%s)" % (where, error))
        validate(record, where)
        key = record_key(record)
        if key in seen:
            fail("%s: a second record of commit %s, case %s (%s mode)" % (where, key[0][:12], key[1], key[2]))
        seen.add(key)
        records.append(record)
    return records


def load_store(store):
    """{toolchain: [records]} of every STORE/<toolchain>/records.jsonl."""
    result = {}
    if not os.path.isdir(store):
        return result
    for name in sorted(os.listdir(store)):
        path = os.path.join(store, name, RECORDS)
        if os.path.isfile(path):
            records = read_records(path)
            for record in records:
                if record["toolchain"] != name:
                    fail("%s: a record of toolchain %s in the folder of %s" % (path, record["toolchain"], name))
            result[name] = records
    return result


def write_records(path, records):
    """Writes the records sorted, whole or not at all."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=os.path.dirname(path), prefix=RECORDS + ".tmp.")
    with os.fdopen(handle, "w", encoding="utf-8") as stream:
        for record in sorted_records(records):
            stream.write(json.dumps(record, sort_keys=True, separators=(",", ":")) + "\n")
        stream.flush()
        os.fsync(stream.fileno())
    os.replace(temporary, path)


def add_records(store, toolchain, new):
    path = os.path.join(store, toolchain, RECORDS)
    records = read_records(path) if os.path.isfile(path) else []
    keys = {record_key(r) for r in records}
    fresh = [r for r in new if record_key(r) not in keys]
    write_records(path, records + fresh)
    return len(fresh)


# ---------------------------------------------------------------------------------------- noise


def chain(records, case, mode="instructions"):
    """The case's records of one mode in history order (commit_places of all the records)."""
    return [r for r in sorted_records(records) if r["case"] == case and r["mode"] == mode]


def case_noise(records, case):
    """(noise, pairs) of a case's instruction counts: the root mean square of the relative change
    between consecutive records (a record whose parent is the record before it) of commits that
    changed no code, a change below RESOLUTION counted as 0, and how many such pairs there were;
    noise is None below MIN_PAIRS."""
    ordered = chain(records, case)
    changes = [cur["instructions"] / prev["instructions"] - 1.0 for prev, cur in zip(ordered, ordered[1:])
               if cur["parent"] == prev["commit"] and not cur["code_changed"]]
    changes = [c if abs(c) >= RESOLUTION else 0.0 for c in changes]
    if len(changes) < MIN_PAIRS:
        return None, len(changes)
    return math.sqrt(sum(c * c for c in changes) / len(changes)), len(changes)


def case_limit(records, case, threshold, k=NOISE_K):
    """(limit, source, noise, pairs): the instruction gate's threshold for one case from its history:
    STABLE_FLOOR when the counts never moved (beyond RESOLUTION) without a code change ("stable"), max(threshold,
    k noise) when they did ("history" when k noise is the larger, else "threshold"), the fixed
    threshold without enough history ("fixed")."""
    noise, pairs = case_noise(records, case) if records else (None, 0)
    if noise is None:
        return threshold, "fixed", None, pairs
    if noise == 0.0:
        return STABLE_FLOOR, "stable", 0.0, pairs
    if k * noise > threshold:
        return k * noise, "history", noise, pairs
    return threshold, "threshold", noise, pairs


# ---------------------------------------------------------------------------------------- git


def git(*args, cwd=ROOT, check=True):
    result = subprocess.run(["git", "-C", cwd] + list(args), capture_output=True, text=True)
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


def commit_info(commit, cwd=ROOT):
    out = git("show", "-s", "--format=%H%n%P%n%cd%n%s", "--date=format-local:%Y-%m-%dT%H:%M:%SZ", commit, cwd=cwd)
    full, parents, date, subject = (out.split("\n") + ["", "", "", ""])[:4]
    parent = parents.split()[0] if parents.split() else ""
    if parent:
        changed = git("diff", "--name-only", parent, full, cwd=cwd).split()
    else:
        changed = git("ls-tree", "-r", "--name-only", full, cwd=cwd).split()
    code = any(path.startswith(CODE_PATHS) for path in changed)
    return {"commit": full, "parent": parent, "date": date, "subject": subject, "code_changed": code}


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


def recorded_commits(store):
    done = {}
    for toolchain, records in load_store(store).items():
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
        git("worktree", "remove", "--force", tree, cwd=repo, check=False)
        shutil.rmtree(tree, ignore_errors=True)
    git("worktree", "prune", cwd=repo)
    git("worktree", "add", "--detach", "--force", tree, commit, cwd=repo)
    return tree


def record_commit(commit, args, repo, done):
    """Builds, counts and records one commit; 'recorded', 'skipped' or 'unbuildable'."""
    info = commit_info(commit, cwd=repo)
    label = "%s %s" % (commit[:12], info["subject"][:60])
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
    toolchain = meta["toolchain"]
    profiles = os.path.join(work, "profiles", commit)
    os.makedirs(profiles, exist_ok=True)
    parent_profiles = os.path.join(work, "profiles", info["parent"]) if info["parent"] else None
    records = []
    for row in load_json(os.path.join(run, "workloads.json"))["benchmarks"]:
        name = row["name"]
        profile = os.path.join(profiles, name + ".callgrind.gz")
        os.replace(os.path.join(run, "%s.%d.callgrind.gz" % (name, row["repetition_index"])), profile)
        record = dict(info, case="workloads/" + name, mode="instructions", toolchain=toolchain,
                      instructions=int(row["instructions"]))
        parent_profile = os.path.join(parent_profiles, name + ".callgrind.gz") if parent_profiles else None
        if parent_profile and os.path.isfile(parent_profile):
            moved = callgrind.attribute(parent_profile, profile, top=3)
            if abs(moved["current_total"] / moved["baseline_total"] - 1.0) >= RESOLUTION:
                record["functions"] = [{"function": e["function"], "where": callgrind.where(e), "change": e["change"]}
                                       for e in moved["self"]]
        records.append(record)
    added = add_records(args.store, toolchain, records)
    shutil.rmtree(run, ignore_errors=True)
    git("worktree", "remove", "--force", tree, cwd=repo, check=False)
    seconds = (datetime.datetime.now() - started).total_seconds()
    log("%s: recorded %d cases in %s/%s (%.0f s, load %s)" % (
        label, added, os.path.relpath(args.store, ROOT), toolchain, seconds,
        " ".join("%.2f" % x for x in os.getloadavg())))
    done.setdefault(commit, set()).add(toolchain)
    return "recorded"


def record(args):
    repo = os.path.abspath(args.repo)
    commits = commits_of(args.revisions or "HEAD", cwd=repo)
    args.work = os.path.abspath(args.work)
    os.makedirs(args.work, exist_ok=True)
    lock = open(os.path.join(args.work, "lock"), "w")
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        fail("%s: another history.sh record is running (lock held)" % args.work)
    done = recorded_commits(args.store)
    outcome = {"recorded": 0, "skipped": 0, "unbuildable": 0}
    for commit in commits:
        outcome[record_commit(commit, args, repo, done)] += 1
    log("%d commits: %d recorded, %d already recorded, %d did not build" % (
        len(commits), outcome["recorded"], outcome["skipped"], outcome["unbuildable"]))
    return 1 if outcome["unbuildable"] else 0


# ---------------------------------------------------------------------------------------- import


def import_run(args):
    """Adds a bench run's values: a paired run's medians (both commits) or an instruction run's
    counts."""
    import gate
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
        meta, cases, _, _ = gate.load_run(run)
        commit = meta.get("commit", "")
        if meta.get("dirty") or not HEX.match(str(commit)):
            fail("%s: measured a dirty or unknown tree (commit %s, dirty %s): not a commit's record" % (
                run, commit, meta.get("dirty")))
        info = commit_info(commit)
        toolchain = meta.get("toolchain") or fail("%s: meta.json has no toolchain" % run)
        records = []
        if meta["mode"] == "instructions":
            for case, counts in sorted(cases.items()):
                records.append(dict(info, case=case, mode="instructions", toolchain=toolchain,
                                    instructions=int(gate.median(counts))))
        else:
            pairing = meta.get("pairing")
            if not isinstance(pairing, dict):
                fail("%s: an unpaired time-mode run; only paired runs' medians go into the history" % run)
            loads = meta.get("load_samples") or meta.get("load_average", [])[:1]
            for case, rounds in sorted(cases.items()):
                records.append(dict(info, case=case, mode="time", toolchain=toolchain,
                                    seconds=gate.median([gate.median(v) for v in rounds.values()]),
                                    rounds=len(rounds), pairing=pairing["id"],
                                    machine="%s, %s cores" % (meta.get("cpu", "unknown"), meta.get("cores", "?")),
                                    load=[min(loads), max(loads)] if loads else []))
        added += add_records(args.store, toolchain, records)
    log("added %d records from %s" % (added, folder))
    return 0


def check(args):
    stores = load_store(args.store)
    for toolchain, records in stores.items():
        print("%s: %d records, %d commits" % (toolchain, len(records), len({r["commit"] for r in records})))
    return 0


def main():
    parser = argparse.ArgumentParser(prog="history.sh", description=__doc__.split("\n\n")[0])
    parser.error = lambda message: fail("%s (usage: scripts/history.sh record [REV | A..B] | import RUN | "
                                        "publish OUT | check)" % message)
    commands = parser.add_subparsers(dest="command")
    for name in ("record", "import", "publish", "check"):
        sub = commands.add_parser(name)
        sub.error = parser.error
        sub.add_argument("--store", default=STORE, help="the history folder (default results/history)")
        if name == "record":
            sub.add_argument("revisions", nargs="?", help="a commit or a range A..B (default HEAD)")
            sub.add_argument("--work", default=os.path.join(ROOT, "build-history"),
                             help="worktrees, logs and profiles (default build-history/)")
            sub.add_argument("--filter", help="record only the workloads matching this regular expression")
            sub.add_argument("--repo", default=ROOT, help="the repository whose commits to record (default this tree's)")
        elif name == "import":
            sub.add_argument("run")
        elif name == "publish":
            sub.add_argument("out")
            sub.add_argument("--no-gallery", action="store_true", help="leave out the figure gallery")
            sub.add_argument("--work", default=os.path.join(ROOT, "build-history"),
                             help="the profiles of recorded commits (default build-history/)")
    args = parser.parse_args()
    if args.command is None:
        fail("a command is required (usage: scripts/history.sh record [REV | A..B] | import RUN | publish OUT | check)")
    args.store = os.path.abspath(args.store)
    if args.command == "record":
        return record(args)
    if args.command == "import":
        return import_run(args)
    if args.command == "publish":
        import dashboard
        return dashboard.publish(args)
    return check(args)


if __name__ == "__main__":
    try:
        sys.exit(main())
    except BadInput as error:
        print("history: %s" % error, file=sys.stderr)
        sys.exit(2)
    except KeyboardInterrupt:
        sys.exit(130)
