"""The reproduction verdict (scripts/reproduce.sh; docs/gate.md, "Reproduction verdict"): does a
fresh run of each experiment reproduce its committed reference?

  verdict.py [--root DIR] check EXPERIMENT...
      Bad input (one line, exit 2) unless every experiment has experiments/E/experiment.yaml and a
      well-formed results/E/reference (a meta.json naming its kind, every table readable, every
      column with a role, distinct run keys). reproduce.sh runs it before anything else.
  verdict.py [--root DIR] compare STAMP EXPERIMENT...
      Compares results/E/STAMP with results/E/reference run by run under the column roles
      (accuracy.py, roles.json): an experiment reproduces when no result moved beyond its
      tolerance, in either direction, and no contract changed — a run that failed in the
      reference and fails again for the same reason counts as reproduced (an expected failure).
      Prints one line per experiment and a final line:
        verdict: E: reproduced (N runs, K expected failures)
        verdict: E: differs (N of M runs; first: RUN COLUMN REFERENCE -> NEW)
        verdict: all reproduced | verdict: K of N experiments differ
      and writes the same as a Markdown table to results/STAMP-verdict.md. Exit 0 all reproduced,
      1 some differ, 2 bad input.
--root DIR: the repository whose experiments/ and results/ to use (default this one).
"""

import datetime
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import accuracy  # noqa: E402
import roles  # noqa: E402
from common import BadInput, load_json  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
NAME = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$")


def reference_of(root, experiment):
    return os.path.join(root, "results", experiment, "reference")


def check(root, experiments):
    """Bad input unless every experiment can be run and has a well-formed reference."""
    role_tables = roles.Roles()
    for experiment in experiments:
        if not NAME.match(experiment):
            raise BadInput("experiment '%s': not a folder name of experiments/" % experiment[:60])
        config = os.path.join(root, "experiments", experiment, "experiment.yaml")
        if not os.path.isfile(config):
            raise BadInput("experiment '%s': no %s" % (experiment, os.path.relpath(config, root)))
        reference = reference_of(root, experiment)
        if not os.path.isdir(reference):
            raise BadInput("experiment '%s': no reference folder %s (nothing to compare a fresh run with)"
                           % (experiment, os.path.relpath(reference, root)))
        accuracy.check_reference(reference, role_tables)


def value_text(value):
    if isinstance(value, float):
        return "%.10g" % value
    return str(value) if value != "" else "(empty)"


def experiment_verdict(root, experiment, stamp, role_tables):
    """{experiment, reproduced, text, runs, expected_failures, differing, first}."""
    reference, fresh = reference_of(root, experiment), os.path.join(root, "results", experiment, stamp)
    if not os.path.isdir(fresh):
        raise BadInput("experiment '%s': no fresh results folder %s" % (experiment, os.path.relpath(fresh, root)))
    result = {"experiment": experiment, "fresh": os.path.relpath(fresh, root)}
    try:
        cases, counts = accuracy.compare(reference, fresh, None, None, role_tables)
    except BadInput as error:  # the fresh folder holds other runs or tables than the reference
        result.update(reproduced=False, runs=0, expected_failures=0, differing=None,
                      first=str(error), text="differs (%s)" % error)
        return result
    meta = load_json(os.path.join(reference, "meta.json"))
    runs = counts["rows_by_table"].get("rows.csv", meta.get("runs_total", 0))
    others = ", ".join("%d rows of %s" % (n, table) for table, n in sorted(counts["rows_by_table"].items())
                       if table != "rows.csv")
    result.update(runs=runs, expected_failures=counts["expected_failures"])
    if not cases:
        result.update(reproduced=True, differing=0, first="",
                      text="reproduced (%d runs, %d expected failures%s%s)" % (
                          runs, counts["expected_failures"],
                          ", %d unsupported" % counts["unsupported"] if counts["unsupported"] else "",
                          "; " + others if others else ""))
        return result
    differing = len({(c["table"], c["run"]) for c in cases})
    total = counts["runs"]
    unit = "runs" if set(counts["rows_by_table"]) <= {"rows.csv"} else "rows"
    first = cases[0]
    where = "%s %s" % (first["run"], first["column"]) if first["run"] else "column %s" % first["column"]
    if not first["table"].endswith("rows.csv") or "/" in first["table"]:
        where = "%s: %s" % (first["table"], where)
    result.update(reproduced=False, differing=differing,
                  first="%s %s -> %s" % (where, value_text(first["baseline"]), value_text(first["current"])),
                  text="differs (%d of %d %s; first: %s %s -> %s)" % (
                      differing, total, unit, where, value_text(first["baseline"]), value_text(first["current"])))
    return result


def markdown(root, stamp, verdicts, final):
    """The verdict as a Markdown table."""
    lines = ["# Reproduction verdict %s" % stamp, "",
             "`scripts/reproduce.sh` at %s, compared with `results/<experiment>/reference` under the column roles "
             "of `tools/gate/roles.json` (docs/gate.md, \"Reproduction verdict\"); written %s." % (
                 commit_text(root), datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")), "",
             "| experiment | verdict | runs | expected failures | differing | first difference |",
             "|---|---|---|---|---|---|"]
    for v in verdicts:
        cell = v["first"].replace("|", "\\|")
        lines.append("| %s | %s | %d | %d | %s | %s |" % (
            v["experiment"], "reproduced" if v["reproduced"] else "**differs**", v["runs"], v["expected_failures"],
            "-" if v["differing"] is None else v["differing"], cell or "-"))
    lines += ["", "**%s**" % final, ""]
    return "\n".join(lines)


def commit_text(root):
    out = subprocess.run(["git", "-C", root, "describe", "--always", "--dirty"], capture_output=True, text=True)
    return "commit %s" % out.stdout.strip() if out.returncode == 0 else "an unknown commit (no git)"


def compare(root, stamp, experiments):
    if not NAME.match(stamp):
        raise BadInput("stamp '%s': not a folder name" % stamp[:60])
    role_tables = roles.Roles()
    verdicts = [experiment_verdict(root, e, stamp, role_tables) for e in experiments]
    for v in verdicts:
        print("verdict: %s: %s" % (v["experiment"], v["text"]))
    differ = sum(not v["reproduced"] for v in verdicts)
    final = "all reproduced" if not differ else "%d of %d experiments differ" % (differ, len(verdicts))
    path = os.path.join(root, "results", "%s-verdict.md" % stamp)
    temporary = path + ".tmp.%d" % os.getpid()
    with open(temporary, "w", encoding="utf-8") as stream:
        stream.write(markdown(root, stamp, verdicts, final))
    os.replace(temporary, path)
    print("verdict: %s" % final)
    print("verdict: the table is in %s" % os.path.relpath(path, root), file=sys.stderr)
    return 1 if differ else 0


def main(argv):
    usage = "usage: verdict.py [--root DIR] check EXPERIMENT... | compare STAMP EXPERIMENT..."
    root = ROOT
    if argv[:1] == ["--root"]:
        if len(argv) < 2 or not os.path.isdir(argv[1]):
            raise BadInput("--root: %s is not a folder (%s)" % (argv[1] if len(argv) > 1 else "(missing)", usage))
        root, argv = os.path.abspath(argv[1]), argv[2:]
    if len(argv) >= 2 and argv[0] == "check":
        check(root, argv[1:])
        return 0
    if len(argv) >= 3 and argv[0] == "compare":
        return compare(root, argv[1], argv[2:])
    raise BadInput(usage)


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except BadInput as error:
        print("verdict: %s" % error, file=sys.stderr)
        sys.exit(2)
