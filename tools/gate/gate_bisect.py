"""Finds the commit whose instruction count rose (scripts/gate-bisect.sh; docs/gate.md, "Bisect").

  gate_bisect.py GOOD BAD [--case NAME] [--threshold PCT] [--repo DIR] [--work DIR]

Counts GOOD and BAD as history.py record does (a worktree per commit, this tree's bench.sh,
kept profiles; the counts go to WORK/store, not to results/history; a commit already in
results/history or WORK/store is not counted again). The case is NAME (a
workload, with or without "workloads/"), else the one that rose most from GOOD to BAD. Its limit
is the gate's: the threshold (default 2 %), or what the case's history in results/history/
<toolchain> gives (limits.case_limit). Then `git bisect run` on the first-parent commits between
them, in a worktree of its own, with this script's `step`: a commit is bad when its count is above
GOOD's by more than the limit, skipped (125) when it does not build. Prints the first bad commit,
its count against its parent's and the functions behind the change (callgrind.py). Exit 0 found,
1 BAD is not above GOOD by more than the limit, 2 bad input.
"""

import argparse
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import callgrind  # noqa: E402
import history  # noqa: E402
import limits  # noqa: E402
import store  # noqa: E402
from common import BadInput  # noqa: E402


def options(parser):
    parser.add_argument("--repo", default=history.ROOT, help="the repository (default this tree's)")
    parser.add_argument("--work", default=os.path.join(history.ROOT, "build-history"),
                        help="worktrees, logs, profiles (default build-history/)")
    parser.add_argument("--history-store", default=store.STORE,
                        help="counts already recorded are read from here (default results/history)")


def recorded(commit, folder):
    for toolchain, records in store.load_store(folder).items():
        found = {r["case"]: r["instructions"] for r in records if r["commit"] == commit and r["mode"] == "instructions"}
        if found:
            return found, toolchain
    return None, None


def counts(commit, args):
    """({case: count}, toolchain) of a commit: from the committed history (--history-store) or
    WORK/store when either has it, else recorded into WORK/store; (None, None) when it does not
    build."""
    own_store = os.path.join(args.work, "store")
    for folder in (args.history_store, own_store):
        found, toolchain = recorded(commit, folder)
        if found:
            return found, toolchain
    rec = argparse.Namespace(work=args.work, store=own_store, filter=None)
    if history.record_commit(commit, rec, args.repo, history.recorded_commits(own_store)) == "unbuildable":
        return None, None
    found, toolchain = recorded(commit, own_store)
    if not found:
        raise BadInput("%s: recorded but not in %s" % (commit, own_store))
    return found, toolchain


def percent(text):
    """--threshold: a finite percentage above 0 and at most 100."""
    try:
        value = float(text)
    except ValueError:
        value = None
    if value is None or not 0 < value <= 100:  # NaN compares false
        raise BadInput("--threshold: %r is not a percentage above 0 and at most 100" % text)
    return value


def full_case(name):
    return name if name.startswith("workloads/") else "workloads/" + name


def step(args):
    commit = history.git("rev-parse", "HEAD", cwd=os.getcwd()).strip()
    found, _ = counts(commit, args)
    if found is None or args.case not in found:
        history.log("%s: no count of %s (does not build or has no such workload): skipped" % (commit[:12], args.case))
        return 125
    change = found[args.case] / args.good_count - 1.0
    bad = change > args.limit
    history.log("%s: %s %s (%+.2f %% against GOOD): %s" % (commit[:12], args.case, "{:,}".format(found[args.case]),
                                                             100 * change, "bad" if bad else "good"))
    return 1 if bad else 0


def bisect(args):
    repo = args.repo = os.path.abspath(args.repo)
    args.work = os.path.abspath(args.work)
    good = history.commits_of(args.good, cwd=repo)[0]
    bad = history.commits_of(args.bad, cwd=repo)[0]
    if subprocess.run(["git", "-C", repo, "merge-base", "--is-ancestor", good, bad]).returncode != 0:
        raise BadInput("%s is not an ancestor of %s" % (args.good, args.bad))
    good_counts, toolchain = counts(good, args)
    bad_counts, _ = counts(bad, args)
    if good_counts is None or bad_counts is None:
        raise BadInput("%s does not build: nothing to bisect from" % (args.good if good_counts is None else args.bad))
    threshold = (2.0 if args.threshold is None else args.threshold) / 100.0
    path = os.path.join(args.history_store, toolchain, store.RECORDS)
    records = store.read_records(path) if os.path.isfile(path) else []
    common = sorted(set(good_counts) & set(bad_counts))
    if args.case is not None:
        case = full_case(args.case)
        if case not in common:
            raise BadInput("--case: %s is not a workload of both %s and %s (%s)" % (
                args.case, args.good, args.bad, ", ".join(common)))
    else:
        case = max(common, key=lambda c: bad_counts[c] / good_counts[c])
    limit, source = limits.case_limit(records, case, threshold)[:2]
    change = bad_counts[case] / good_counts[case] - 1.0
    print("bisect: %s %s: %s at %s, %s at %s (%+.2f %%); limit %.2g %% (%s)" % (
        "case" if args.case is not None else "the case that rose most,", case, "{:,}".format(good_counts[case]), good[:12],
        "{:,}".format(bad_counts[case]), bad[:12], 100 * change, 100 * limit, source))
    if change <= limit:
        print("bisect: %s did not rise beyond the limit from %s to %s: nothing to bisect" % (case, args.good, args.bad))
        return 1
    tree = os.path.join(args.work, "bisect-tree")
    if os.path.isdir(tree):
        history.git("worktree", "remove", "--force", "--force", tree, cwd=repo, check=False)
        shutil.rmtree(tree, ignore_errors=True)
    history.git("worktree", "prune", cwd=repo)
    # Twice --force, as history.py's worktrees: a bisect killed inside `git worktree add` leaves
    # this path registered and locked.
    history.git("worktree", "add", "--detach", "--force", "--force", tree, bad, cwd=repo)
    try:
        history.git("bisect", "start", "--first-parent", bad, good, cwd=tree)
        command = [sys.executable, os.path.abspath(__file__), "step", "--case", case, "--good-count",
                   str(good_counts[case]), "--limit", repr(limit), "--repo", repo, "--work", args.work,
                   "--history-store", args.history_store]
        run = subprocess.run(["git", "-C", tree, "bisect", "run"] + command, capture_output=True, text=True)
        first = subprocess.run(["git", "-C", tree, "rev-parse", "--verify", "--quiet", "refs/bisect/bad"],
                               capture_output=True, text=True).stdout.strip()
        if run.returncode != 0 or not first:
            raise BadInput("git bisect run failed: %s" % (run.stdout + run.stderr).strip().splitlines()[-1:])
        history.git("bisect", "reset", cwd=tree, check=False)
    finally:
        history.git("worktree", "remove", "--force", "--force", tree, cwd=repo, check=False)
    info = history.commit_info(first, cwd=repo)
    first_counts, _ = counts(first, args)
    parent_counts, _ = counts(info["parent"], args) if info["parent"] else (None, None)
    print("bisect: first bad commit %s %s" % (first[:12], history.subject(first, cwd=repo)))
    if parent_counts and case in parent_counts:
        print("bisect: %s %s -> %s (%+.2f %%) from its parent %s" % (
            case, "{:,}".format(parent_counts[case]), "{:,}".format(first_counts[case]),
            100 * (first_counts[case] / parent_counts[case] - 1.0), info["parent"][:12]))
        name = case.split("/", 1)[1] + ".callgrind.gz"
        before = os.path.join(args.work, "profiles", info["parent"], name)
        after = os.path.join(args.work, "profiles", first, name)
        if os.path.isfile(before) and os.path.isfile(after):
            moved = callgrind.attribute(before, after)
            for kind in ("self", "inclusive"):
                for entry in moved[kind][:3]:
                    print("    %-9s %14s  %s  %s" % (kind, "{:+,}".format(entry["change"]), entry["function"][:90],
                                                     callgrind.where(entry)))
    print(first)
    return 0


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "step":
        parser = argparse.ArgumentParser(prog="gate_bisect.py step")
        parser.add_argument("step")
        parser.add_argument("--case", required=True)
        parser.add_argument("--good-count", type=int, required=True)
        parser.add_argument("--limit", type=float, required=True)
        options(parser)
        args = parser.parse_args()
        try:
            return step(args)
        except BadInput as error:
            print("gate-bisect: %s" % error, file=sys.stderr)
            return 255  # git bisect run stops
    parser = argparse.ArgumentParser(prog="gate-bisect.sh", description=__doc__.split("\n\n")[0])
    def refuse(message):
        raise BadInput("%s (usage: scripts/gate-bisect.sh GOOD BAD [--case NAME] [--threshold PCT])" % message)
    parser.error = refuse
    parser.add_argument("good")
    parser.add_argument("bad")
    parser.add_argument("--case")
    parser.add_argument("--threshold", help="percent (default 2, or the case's limit from the history)")
    options(parser)
    try:
        args = parser.parse_args()
        args.threshold = None if args.threshold is None else percent(args.threshold)
        if args.case is not None and not args.case.strip():
            refuse("--case: an empty name; name a workload or leave --case out for the one that rose most")
        return bisect(args)
    except BadInput as error:
        print("gate-bisect: %s" % error, file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
