"""The dexterity study's figure (a `wsd run experiments/dexterity_paths/experiment.yaml` folder):
the paths of every planner and seed on the task plane, and for each measure the per-seed path mean
(dots) and median (bar) by planner, from rows.csv, path_*.csv and summary.json.
Usage: /usr/bin/python3 plotting/dexterity_paths.py RESULTS_DIR [--out DIR]   -> DIR/dexterity_paths.png"""

import matplotlib
matplotlib.use("Agg")
import matplotlib.patches as patches
import matplotlib.pyplot as plt
import numpy as np

from pass_common import draw_obstacles
from results_folder import arguments, read_json, read_rows, save

MEASURES = [("mean_density", "mean p~"), ("mean_reachability", "mean R"),
            ("mean_manipulability", "mean w (path branch)"), ("min_manipulability", "min w"),
            ("mean_inverse_condition", "mean 1/k"), ("J1", "J1 [rad]")]
COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]


def main():
    args = arguments(__doc__)
    folder = args.results
    summary = read_json(folder)
    rows = read_rows(folder)
    planners = list(summary["planners"])
    fig, axes = plt.subplots(1, len(MEASURES) + 1, figsize=(3.0 * (len(MEASURES) + 1) + 2, 4.2),
                             gridspec_kw={"width_ratios": [2.2] + [1] * len(MEASURES)})
    ax = axes[0]
    draw_obstacles(ax, summary["scene"], facecolor="0.6", alpha=1.0, zorder=1)
    goal = summary["goal"]
    ax.add_patch(patches.Circle(goal["center"], goal["radius"], fill=False, edgecolor="r", lw=1.5))
    ax.plot(summary["start_flange"][0], summary["start_flange"][1], "r*", ms=10)
    for k, planner in enumerate(planners):
        for seed in summary["seeds"]:
            points = read_rows(folder, f"path_{planner}_{seed}.csv")
            if points:
                ax.plot([float(p["x"]) for p in points], [float(p["y"]) for p in points], "-", lw=0.8,
                        color=COLOURS[k % len(COLOURS)], alpha=0.6, label=planner if seed == summary["seeds"][0] else None)
    ax.set_aspect("equal")
    ax.set_xlim(-1.5, 1.5)
    ax.set_ylim(-1.5, 1.5)
    ax.legend(fontsize=7, loc="lower left")
    ax.set_title("paths, every seed")
    for ax, (column, label) in zip(axes[1:], MEASURES):
        for k, planner in enumerate(planners):
            values = [float(r[column]) for r in rows if r["planner"] == planner and r["reached"] == "1"]
            if values:
                ax.bar(k, np.median(values), color=COLOURS[k % len(COLOURS)], alpha=0.35)
                ax.plot(np.full(len(values), k) + np.linspace(-0.2, 0.2, len(values)), values, ".",
                        color=COLOURS[k % len(COLOURS)])
        ax.set_xticks(range(len(planners)))
        ax.set_xticklabels(planners, rotation=45, fontsize=8)
        ax.set_title(label, fontsize=10)
    fig.suptitle(f"UR10e / PASS: paths scored by every dexterity measure (resampled every "
                 f"{summary['scoring']['spacing_m']} m, R over {summary['scoring']['orientations']} orientations)")
    fig.tight_layout()
    save(fig, args.out, "dexterity_paths.png", 120)


main()
