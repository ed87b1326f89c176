"""The dexterity study's figure (a `wsd run experiments/dexterity_paths/experiment.yaml` folder).
Top row: every scene with the paths of every objective and seed. Bottom row: for each measure, the
median over every path of each objective (bar) and each scene's median (dots, one marker per
scene), from rows.csv, path_<scene>_<objective>_<seed>.csv and summary.json.
Usage: /usr/bin/python3 plotting/dexterity_paths.py RESULTS_DIR [--out DIR]   -> DIR/dexterity_paths.png"""

import matplotlib
matplotlib.use("Agg")
import matplotlib.patches as patches
import matplotlib.pyplot as plt
import numpy as np

from pass_common import draw_obstacles
from results_folder import arguments, read_json, read_rows, save

MEASURES = [("mean_density", "mean p~"), ("mean_reachability", "mean R"), ("min_reachability", "min R"),
            ("mean_manipulability", "mean w (path branch)"), ("min_manipulability", "min w"),
            ("mean_inverse_condition", "mean 1/k"), ("J1", "J1 [rad]")]
COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]
MARKERS = "os^vDP*X"


def main():
    args = arguments(__doc__)
    folder = args.results
    summary = read_json(folder)
    rows = [r for r in read_rows(folder) if r["reached"] == "1"]
    objectives = list(summary["objectives"])
    scenes = summary["scenes"]
    columns = max(len(scenes), len(MEASURES))
    fig, axes = plt.subplots(2, columns, figsize=(2.6 * columns, 6.2), squeeze=False)
    goal = summary["goal"]
    for ax, scene in zip(axes[0], scenes):
        draw_obstacles(ax, scene, facecolor="0.6", alpha=1.0, zorder=1)
        ax.add_patch(patches.Circle(goal["center"], goal["radius"], fill=False, edgecolor="r", lw=1.2))
        ax.plot(summary["start_flange"][0], summary["start_flange"][1], "r*", ms=8)
        for k, objective in enumerate(objectives):
            for seed in summary["seeds"]:
                if not any(r["scene"] == scene["name"] and r["objective"] == objective and r["seed"] == str(seed)
                           for r in rows):
                    continue
                points = read_rows(folder, f"path_{scene['name']}_{objective}_{seed}.csv")
                ax.plot([float(p["x"]) for p in points], [float(p["y"]) for p in points], "-", lw=0.6,
                        color=COLOURS[k % len(COLOURS)], alpha=0.5,
                        label=objective if seed == summary["seeds"][0] else None)
        ax.set_aspect("equal")
        ax.set_xlim(-1.5, 1.5)
        ax.set_ylim(-1.5, 1.5)
        ax.tick_params(labelsize=6)
        ax.set_title(scene["name"], fontsize=9)
    axes[0][0].legend(fontsize=6, loc="lower left")
    for ax in axes[0][len(scenes):]:
        ax.axis("off")
    for ax, (column, label) in zip(axes[1], MEASURES):
        for k, objective in enumerate(objectives):
            values = [float(r[column]) for r in rows if r["objective"] == objective]
            if not values:
                continue
            ax.bar(k, np.median(values), color=COLOURS[k % len(COLOURS)], alpha=0.35)
            for s, scene in enumerate(scenes):
                per_scene = [float(r[column]) for r in rows if r["objective"] == objective and r["scene"] == scene["name"]]
                if per_scene:
                    ax.plot(k - 0.3 + 0.6 * s / max(1, len(scenes) - 1), np.median(per_scene),
                            MARKERS[s % len(MARKERS)], ms=3.5, color=COLOURS[k % len(COLOURS)],
                            label=scene["name"] if k == 0 else None)
        ax.set_xticks(range(len(objectives)))
        ax.set_xticklabels(objectives, fontsize=8)
        ax.tick_params(axis="y", labelsize=7)
        ax.set_title(label, fontsize=9)
    axes[1][0].legend(fontsize=5, loc="best")
    for ax in axes[1][len(MEASURES):]:
        ax.axis("off")
    fig.suptitle(f"UR10e task plane: paths of every objective scored by every dexterity measure (medians over "
                 f"{len(scenes)} scenes x {len(summary['seeds'])} seeds; waypoints every "
                 f"{summary['scoring']['spacing_m']} m, R over {summary['scoring']['orientations']} orientations)",
                 fontsize=10)
    fig.tight_layout()
    save(fig, args.out, "dexterity_paths.png", 120)


main()
