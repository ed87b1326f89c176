#!/usr/bin/python3
"""Moment accuracy: error against time, one marker style per back end, one panel per order.
Writes moment_accuracy.png (every robot) and moment_accuracy_<robot>.png (one robot each).
Usage: /usr/bin/python3 plotting/moment_accuracy.py RESULTS_DIR   (reads rows.csv, writes PNGs there)"""
import csv
import re
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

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
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print(f"wrote {out}")


def main(results_dir):
    results = Path(results_dir)
    rows = [r for r in csv.DictReader(open(results / "rows.csv")) if r["status"] == "ok" and r["backend"] != "exact"]
    if not rows:
        sys.exit(f"{results}/rows.csv has no successful rows")
    orders = sorted({int(r["order"]) for r in rows})
    figure(rows, orders, "moment error against time, every robot", results / "moment_accuracy.png")
    for robot in sorted({r["robot"] for r in rows}):
        slug = re.sub(r"[^A-Za-z0-9]+", "_", robot.replace("±", "pm")).strip("_")
        figure([r for r in rows if r["robot"] == robot], orders, f"moment error against time, {robot}",
               results / f"moment_accuracy_{slug}.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
