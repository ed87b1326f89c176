#!/usr/bin/python3
"""Moment accuracy: error against time, one marker style per back end, one panel per order.
Usage: /usr/bin/python3 plotting/moment_accuracy.py RESULTS_DIR   (reads rows.csv, writes PNGs there)"""
import csv
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

MARKERS = "osD^v<>pP*hX"


def main(results_dir):
    rows = [r for r in csv.DictReader(open(Path(results_dir) / "rows.csv")) if r["status"] == "ok"]
    if not rows:
        sys.exit(f"{results_dir}/rows.csv has no successful rows")
    orders = sorted({int(r["order"]) for r in rows})
    robots = sorted({r["robot"] for r in rows})

    def label(r):
        return r["backend"] + (f" ({r['sampler']})" if r["sampler"] else "")

    labels = sorted({label(r) for r in rows if r["backend"] != "exact"})
    marker = {name: MARKERS[i % len(MARKERS)] for i, name in enumerate(labels)}
    colour = {robot: f"C{i}" for i, robot in enumerate(robots)}
    for robot_set, suffix in [(robots, "")]:
        columns = min(4, len(orders))
        rows_n = (len(orders) + columns - 1) // columns
        fig, axes = plt.subplots(rows_n, columns, figsize=(4.2 * columns, 3.6 * rows_n), squeeze=False)
        for panel, order in zip(axes.flat, orders):
            points = defaultdict(list)
            for r in rows:
                if int(r["order"]) != order or r["backend"] == "exact" or r["robot"] not in robot_set:
                    continue
                error = float(r[f"err_{order}"])
                points[(label(r), r["robot"])].append((float(r["time_s"]), max(error, 1e-17)))
            for (name, robot), values in sorted(points.items()):
                values.sort()
                panel.loglog(*zip(*values), marker=marker[name], color=colour[robot], linestyle="-", linewidth=0.6,
                             markersize=4)
            panel.axhline(1e-3, color="grey", linewidth=0.5, linestyle=":")
            panel.set_title(f"order {order}")
            panel.set_xlabel("time [s]")
            panel.set_ylabel(f"max relative error, order {order}")
        for panel in list(axes.flat)[len(orders):]:
            panel.axis("off")
        handles = [plt.Line2D([], [], color="k", marker=marker[n], linestyle="", label=n) for n in labels]
        handles += [plt.Line2D([], [], color=colour[r], label=r) for r in robots]
        fig.legend(handles=handles, loc="lower center", ncol=min(6, len(handles)), fontsize=8)
        fig.tight_layout(rect=(0, 0.08, 1, 1))
        out = Path(results_dir) / f"moment_accuracy{suffix}.png"
        fig.savefig(out, dpi=120)
        print(f"wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
