"""The planner benchmark from a results folder of experiments/planner_benchmark (docs/planning.md,
"The planner benchmark"): rows.csv only.

The reference cost of a scene and objective is the best final cost of any run of the folder that reached
the goal (the long-budget reference runs included). A run's cost at time t is the last point of its
anytime curve at or before t (none before its first solution); it is normalised by the reference.
Figures: planner_cost.png, per objective the median normalised cost against time per planner over every
scene and seed of the benchmark budget, with the interquartile band (drawn where more than half of
the runs have a solution); planner_success.png, the fraction of runs with a solution against time.
Table planner_table.csv (and on stdout): per planner x objective x scene the median time to within 5 %
of the reference (over seeds; a run that never gets there counts as infinite, so the median is
empty when half the runs miss) and the success rate at 1 s and 5 s; unsupported combinations say so.
Usage: /usr/bin/python3 plotting/planner_benchmark.py RESULTS_DIR [--out DIR]"""
import csv
import math
import os

from results_folder import arguments, fail, read_rows, save

args = arguments(__doc__)
rows = read_rows(args.results)
need = {"scene", "objective", "planner", "status", "cost", "anytime", "sweep.budget.time_s"}
if not rows or not need <= set(rows[0]):
    fail(os.path.join(args.results, "rows.csv"), "has no planner benchmark rows (columns %s)" % ", ".join(sorted(need)))

import matplotlib  # noqa: E402  (after the folder checks, so a bad folder fails fast)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

for r in rows:  # a run that failed before wsd recorded its planner: the swept planner name
    r["planner"] = r["planner"] or r.get("sweep.planners", "")
    r["scene"] = r["scene"] or (r.get("sweep.scene", "").split("name: ")[-1].split(",")[0].strip("{} "))
budgets = sorted({float(r["sweep.budget.time_s"]) for r in rows})
budget = budgets[0]  # the benchmark budget; longer ones are the reference runs
objectives = list(dict.fromkeys(r["objective"] for r in rows))
scenes = list(dict.fromkeys(r["scene"] for r in rows))


def curve(row):
    points = []
    for item in filter(None, row["anytime"].split(";")):
        t, c = item.split(":")
        points.append((float(t), float(c)))
    return points


def cost_at(points, t):
    best = math.inf
    for time, cost in points:
        if time <= t:
            best = cost
    return best


reference = {}
for r in rows:
    if r["status"] == "ok" and r["cost"]:
        key = (r["scene"], r["objective"])
        reference[key] = min(reference.get(key, math.inf), float(r["cost"]))
bench = [r for r in rows if float(r["sweep.budget.time_s"]) == budget]
planners = list(dict.fromkeys(r["planner"] for r in bench))


def quantile(values, q):
    values = sorted(values)
    if not values:
        return math.nan
    position = q * (len(values) - 1)
    low, high = math.floor(position), math.ceil(position)
    a, b = values[low], values[high]
    if math.isinf(a) or math.isinf(b):
        return a if position == low else (b if math.isinf(b) else a)
    return a + (b - a) * (position - low)


times = [budget * 10 ** (-3 + 3 * k / 60) for k in range(61)]
fig_cost, axes_cost = plt.subplots(1, len(objectives), figsize=(5 * len(objectives), 4), squeeze=False)
fig_success, axes_success = plt.subplots(1, len(objectives), figsize=(5 * len(objectives), 4), squeeze=False)
for column, objective in enumerate(objectives):
    ax_c, ax_s = axes_cost[0][column], axes_success[0][column]
    for planner in planners:
        runs = [r for r in bench if r["objective"] == objective and r["planner"] == planner and r["status"] != "unsupported"]
        if not runs:
            continue
        curves = [(curve(r), reference.get((r["scene"], objective), math.nan)) for r in runs]
        median, low, high, success = [], [], [], []
        for t in times:
            values = [cost_at(points, t) / ref for points, ref in curves]
            solved = sum(math.isfinite(v) for v in values) / len(values)
            success.append(solved)
            m = quantile(values, 0.5)
            median.append(m if math.isfinite(m) else math.nan)
            low.append(quantile(values, 0.25) if math.isfinite(m) else math.nan)
            q3 = quantile(values, 0.75)
            high.append(q3 if math.isfinite(q3) else math.nan)
        color = "C%d" % (planners.index(planner) % 10)  # one colour per planner in every panel
        ax_c.plot(times, median, label=planner, color=color)
        ax_c.fill_between(times, low, high, color=color, alpha=0.15)
        ax_s.plot(times, success, label=planner, color=color)
    for ax, label in ((ax_c, "cost / reference (median, IQR)"), (ax_s, "runs with a solution")):
        ax.set_xscale("log")
        ax.set_xlabel("planning time [s]")
        ax.set_ylabel(label)
        ax.set_title(objective)
        ax.grid(True, which="both", alpha=0.3)
    ax_c.set_yscale("log")
    ax_c.set_ylim(0.98, 10.0)
    ax_s.set_ylim(-0.02, 1.02)
axes_cost[0][-1].legend(fontsize=7)
axes_success[0][-1].legend(fontsize=7)
fig_cost.tight_layout()
fig_success.tight_layout()
save(fig_cost, args.out, "planner_cost.png", 110)
save(fig_success, args.out, "planner_success.png", 110)


def time_to_within(points, ref, factor=1.05):
    for time, cost in points:
        if cost <= factor * ref:
            return time
    return math.inf


table = []
for planner in planners:
    for objective in objectives:
        for scene in scenes:
            runs = [r for r in bench if r["planner"] == planner and r["objective"] == objective and r["scene"] == scene]
            if not runs:
                continue
            entry = {"planner": planner, "objective": objective, "scene": scene, "runs": len(runs)}
            if all(r["status"] == "unsupported" for r in runs):
                entry.update(time_to_5pct_s="unsupported", success_1s="unsupported", success_5s="unsupported")
            else:
                ref = reference.get((scene, objective), math.nan)
                reach = [time_to_within(curve(r), ref) for r in runs]
                median = quantile(reach, 0.5)
                first = [cost_at(curve(r), 1.0) for r in runs], [cost_at(curve(r), 5.0) for r in runs]
                entry.update(time_to_5pct_s="%.3g" % median if math.isfinite(median) else "",
                             success_1s="%.2f" % (sum(map(math.isfinite, first[0])) / len(runs)),
                             success_5s="%.2f" % (sum(map(math.isfinite, first[1])) / len(runs)))
            table.append(entry)
columns = ["planner", "objective", "scene", "runs", "time_to_5pct_s", "success_1s", "success_5s"]
path = os.path.join(args.out, "planner_table.csv")
with open(path, "w", newline="", encoding="utf-8") as f:
    writer = csv.DictWriter(f, fieldnames=columns)
    writer.writeheader()
    writer.writerows(table)
print(path)
print("reference costs (best final cost of any run):")
for (scene, objective), value in sorted(reference.items()):
    print(f"  {scene:<10} {objective:<12} {value:.4f}")
print(f"{'planner':<36}{'objective':<13}{'scene':<10}{'t5% [s]':>9}{'ok@1s':>7}{'ok@5s':>7}")
for e in table:
    t = e["time_to_5pct_s"] or "-"
    print(f"{e['planner']:<36}{e['objective']:<13}{e['scene']:<10}{t:>9}{e['success_1s'][:5]:>7}{e['success_5s'][:5]:>7}")
