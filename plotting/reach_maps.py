#!/usr/bin/python3
"""Reach maps against IK (experiments/reach_maps): for each robot, the median |S / S_IK - 1| at the
held-out points and the balanced accuracy of the pose classification, each against the time to
build the map, one marker per method (ik-map, fk-hits, weighted-fk, maxent). Writes reach_maps.png.
Usage: /usr/bin/python3 plotting/reach_maps.py RESULTS_DIR [--out DIR]   (reads rows.csv)"""
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from results_folder import arguments, read_rows, save

STYLE = {"ik-map": ("s", "C0"), "fk-hits": ("o", "C1"), "weighted-fk": ("D", "C2"), "maxent": ("^", "C3")}


def label(row):
    """The method with its resolution: cell edge and samples, or order and samples."""
    name = row["method"]
    if name == "maxent":
        return f"maxent D{row['order']}, {float(row['samples']):.0e}"
    parts = [f"{float(row['cell']) * 100:g} cm"]
    if row["samples"]:
        parts.append(f"{float(row['samples']):.0e}")
    if row["threshold"] and float(row["threshold"]) > 0:
        parts.append(f"N>={row['threshold']}")
    return f"{name} " + ", ".join(parts)


def main():
    args = arguments(__doc__)
    rows = [r for r in read_rows(args.results) if r["status"] == "ok"]
    robots = sorted({r["robot"] for r in rows})
    fig, axes = plt.subplots(len(robots), 2, figsize=(11, 4.2 * len(robots)), squeeze=False)
    for line, robot in zip(axes, robots):
        mine = [r for r in rows if r["robot"] == robot]
        for panel, column, ylabel, log in ((line[0], "S_median_error", "median |S / S_IK - 1|", True),
                                           (line[1], "balanced_accuracy", "balanced pose accuracy", False)):
            seen = defaultdict(bool)
            for r in mine:
                if not r[column]:
                    continue
                marker, colour = STYLE.get(r["method"], ("x", "k"))
                panel.scatter(float(r["time_s"]), float(r[column]), marker=marker, color=colour,
                              label=None if seen[r["method"]] else r["method"])
                seen[r["method"]] = True
                panel.annotate(label(r), (float(r["time_s"]), float(r[column])), fontsize=6,
                               xytext=(3, 3), textcoords="offset points")
            if not seen:  # a redundant arm's IK reference says reached or not, never N
                panel.text(0.5, 0.5, "no IK solution count\n(numerical IK reference)", ha="center", va="center",
                           transform=panel.transAxes)
                panel.set_title(f"{robot}: {ylabel}")
                panel.set_axis_off()
                continue
            panel.set_xscale("log")
            if log:
                panel.set_yscale("log")
            panel.set_xlabel("time to build [s]")
            panel.set_ylabel(ylabel)
            panel.set_title(f"{robot}: {ylabel}")
            panel.grid(True, which="both", alpha=0.3)
            panel.legend(fontsize=7)
    fig.tight_layout()
    save(fig, args.out, "reach_maps.png", 150)


if __name__ == "__main__":
    main()
