"""Writes the runs of a `kind: plan` results folder in OMPL's benchmark log format (the text that
ompl::tools::Benchmark::saveResultsToStream writes), one log per scene, so that Debian's
`ompl_benchmark_statistics` (package ompl-demos) builds the SQLite database Planner Arena
(ompl-plannerarena) reads (docs/planning.md, "Planner Arena"):

  /usr/bin/python3 tools/planner_arena/ompl_log.py RESULTS_DIR --out DIR
  ompl_benchmark_statistics DIR/*.log -d DIR/benchmark.db

A log's experiment is the scene (one word: the reader keeps a line's last word); its planners are
the runs' OMPL planners plus their objectives, "<planner> (<objective>)" (with " [T s]" for runs of
another budget than the shortest); each planner's runs are its seeds, with the properties
time, memory, solved, approximate solution, status, best cost, iterations and time to first
solution, and the anytime curve as the progress properties time and best cost. Unsupported runs are
left out (the log has no such status) and listed in the experiment's setup text. Reads rows.csv and
meta.json only; a folder without them is one line on stderr, exit 2."""
import argparse
import csv
import json
import os
import re
import sys

# ompl::base::PlannerStatus::StatusType in OMPL 1.5, in order, as PlannerStatus::asString spells them.
STATUS = ["Unknown status", "Invalid start", "Invalid goal", "Unrecognized goal type", "Timeout",
          "Approximate solution", "Exact solution", "Crash", "Abort", "Infeasible"]
PROPERTIES = ["time REAL", "memory REAL", "solved BOOLEAN", "approximate solution BOOLEAN", "status ENUM",
              "best cost REAL", "iterations INTEGER", "time to first solution REAL"]


def fail(path, why):
    print(f"ompl_log.py: {path}: {why}", file=sys.stderr)
    sys.exit(2)


def read(folder):
    try:
        with open(os.path.join(folder, "rows.csv"), encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        with open(os.path.join(folder, "meta.json"), encoding="utf-8") as f:
            meta = json.load(f)
    except (OSError, ValueError) as error:
        fail(folder, f"is not a results folder with rows.csv and meta.json ({error})")
    if not rows or "anytime" not in rows[0]:
        fail(os.path.join(folder, "rows.csv"), "has no plan rows with an anytime column")
    return rows, meta


def budget_of(row):
    return float(row.get("sweep.budget.time_s") or "nan")


def values(row):
    status = row["ompl_status"] if row["ompl_status"] in STATUS else "Unknown status"
    solved = row["reached"] == "1"
    return [row["planning_time_s"], row["memory_mb"], "1" if solved else "0",
            "1" if status == "Approximate solution" else "0", str(STATUS.index(status)),
            row["cost"] if solved else "", row["iterations"], row["first_solution_time_s"]]


def progress(row):
    points = [item.split(":") for item in filter(None, row["anytime"].split(";"))]
    return "".join(f"{t},{c},;" for t, c in points)


def write_log(path, experiment, runs, meta, config_budget):
    planners = {}
    skipped = []
    budgets = [b for b in (budget_of(r) for r in runs) if b == b]
    shortest = min(budgets) if budgets else config_budget
    for row in runs:
        if row["status"] == "unsupported":
            skipped.append(f"{row['planner']} ({row['objective']}) seed {row['seed']}: {row['error']}")
            continue
        name = f"{row['planner']} ({row['objective']})"
        if budget_of(row) == budget_of(row) and budget_of(row) != shortest:
            name += f" [{budget_of(row):g} s]"
        planners.setdefault(name, []).append(row)
    total = sum(float(r["planning_time_s"] or 0) for rs in planners.values() for r in rs)
    lines = ["OMPL version 1.5.2", f"Experiment {experiment}", "0 experiment properties",
             "Running on " + re.sub(r"\s+", "_", meta.get("cpu") or "unknown"), f"Starting at {meta.get('date_utc', '')}",
             "<<<|", f"wsd {meta.get('build', {}).get('git_commit', '')}: {meta.get('config_file', '')}, "
             f"experiment {experiment}"] + [f"unsupported: {s}" for s in skipped] + ["|>>>",
             "<<<|", f"{meta.get('cpu', '')}, {meta.get('hardware_threads', '')} hardware threads", "|>>>",
             "0 is the random seed", f"{shortest:g} seconds per run", "0 MB per run",
             f"{max((len(r) for r in planners.values()), default=0)} runs per planner",
             f"{total:g} seconds spent to collect the data", "1 enum types", "status|" + "|".join(STATUS),
             f"{len(planners)} planners"]
    for name, rows in planners.items():
        lines += [name, "0 common properties", f"{len(PROPERTIES)} properties for each run"] + PROPERTIES
        lines.append(f"{len(rows)} runs")
        lines += ["".join(f"{v}; " for v in values(row)) for row in rows]
        lines += ["2 progress properties for each run", "time REAL", "best cost REAL", f"{len(rows)} runs"]
        lines += [progress(row) for row in rows]
        lines.append(".")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    print(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", help="a results folder of a plan experiment")
    parser.add_argument("--out", help="folder for the logs (default: RESULTS_DIR/ompl_logs)")
    args = parser.parse_args()
    rows, meta = read(args.results)
    out = args.out or os.path.join(args.results, "ompl_logs")
    os.makedirs(out, exist_ok=True)
    config_budget = float(meta.get("config", {}).get("budget", {}).get("time_s", 300))
    groups = {}
    for row in rows:
        groups.setdefault(row["scene"] or "scene", []).append(row)
    for scene, runs in groups.items():
        stem = re.sub(r"[^A-Za-z0-9_.-]", "_", scene)
        write_log(os.path.join(out, stem + ".log"), stem, runs, meta, config_budget)


main()
