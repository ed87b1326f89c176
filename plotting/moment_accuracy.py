#!/usr/bin/python3
"""Moment accuracy: error against time, one marker style per back end, one panel per order.
Writes moment_accuracy.png (every robot) and moment_accuracy_<slug>.png (one robot each; its label
with ± as pm and other runs of non-alphanumerics as _, e.g. ur10e_pm180; --robot SLUG: only those).
Usage: /usr/bin/python3 plotting/moment_accuracy.py RESULTS_DIR [--robot SLUG]... [--out DIR]   (reads rows.csv)"""
import os
import re
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from results_folder import arguments, read_rows, save

MARKERS = "osD^v<>pP*hX"


def family(row):
    """The back end without its parameter; Monte Carlo split by sampler."""
    name = row["backend"].split(":")[0]
    return f"{name} ({row['sampler']})" if row["sampler"] else name


def figure(rows, orders, title, out):
    families = sorted({family(r) for r in rows})
    style = {name: (MARKERS[i % len(MARKERS)], f"C{i % 10}") for i, name in enumerate(families)}
    columns = min(4, len(orders))
    lines = (len(orders) + columns - 1) // columns
    fig, axes = plt.subplots(lines, columns, figsize=(4.2 * columns, 3.5 * lines), squeeze=False)
    for panel, order in zip(axes.flat, orders):
        series = defaultdict(list)  # (family, robot) -> [(resolution, time, error)]
        for r in rows:
            if int(r["order"]) == order and r[f"err_{order}"]:
                resolution = float(r["evaluations"] or 0)
                series[(family(r), r["robot"])].append(
                    (resolution, float(r["time_s"]), max(float(r[f"err_{order}"]), 1e-17)))
        for (name, _), points in sorted(series.items()):
            marker, colour = style[name]
            points.sort()  # a line joins the settings of one back end in order of resolution
            panel.loglog([p[1] for p in points], [p[2] for p in points], marker=marker, color=colour,
                         linewidth=0.5, markersize=4, alpha=0.8)
        panel.axhline(1e-3, color="grey", linewidth=0.6, linestyle=":")
        panel.set_title(f"order {order}")
        panel.set_xlabel("time [s]")
        panel.set_ylabel("max relative error")
    for panel in list(axes.flat)[len(orders):]:
        panel.axis("off")
    handles = [plt.Line2D([], [], marker=m, color=c, linestyle="", label=n) for n, (m, c) in style.items()]
    fig.legend(handles=handles, loc="lower center", ncol=min(7, len(handles)), fontsize=8)
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0.07, 1, 0.96))
    save(fig, *out, 110)
    plt.close(fig)


def main():
    args = arguments(__doc__, options=lambda parser: parser.add_argument(
        "--robot", action="append", metavar="SLUG", help="draw only this robot's own figure (repeatable; default: every robot)"))
    rows = [r for r in read_rows(args.results) if r["status"] == "ok" and r["backend"] != "exact"]
    if not rows:
        sys.exit(f"{os.path.join(args.results, 'rows.csv')} has no successful rows")
    orders = sorted({int(r["order"]) for r in rows})
    figure(rows, orders, "moment error against time, every robot", (args.out, "moment_accuracy.png"))
    for robot in sorted({r["robot"] for r in rows}):
        slug = re.sub(r"[^A-Za-z0-9]+", "_", robot.replace("±", "pm")).strip("_")
        if args.robot and slug not in args.robot:
            continue
        figure([r for r in rows if r["robot"] == robot], orders, f"moment error against time, {robot}",
               (args.out, f"moment_accuracy_{slug}.png"))


if __name__ == "__main__":
    main()
