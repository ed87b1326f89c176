"""Dexterity maps of the PASS task plane side by side, one panel per measure (maps.csv of a
`wsd run experiments/dexterity_maps/experiment.yaml` folder), with the scene and the start from its
summary.json and, optionally, the planned paths of a pass_ur10e (or dexterity_paths) results folder:
every path_<objective>_<seed>.csv of its summary's objectives (dexterity_paths: path_<scene>_<objective>_<seed>.csv of
its first scene, the plan's own), for one seed.
Usage: /usr/bin/python3 plotting/dexterity_maps.py MAPS_DIR [PATHS_DIR [SEED]] [--out DIR]  -> DIR/dexterity_maps.png"""
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.patches as patches
import matplotlib.pyplot as plt
import numpy as np

from pass_common import draw_obstacles
from results_folder import arguments, read_json, read_rows, save

LABELS = {
    "density": "AGM-HOM density p~",
    "density_mc": "Monte Carlo density p~ (slab)",
    "reachability": "reachability index R",
    "branches": "IK branches at the task orientation",
    "manipulability": "manipulability w (best branch)",
    "inverse_condition": "inverse condition 1/k (best branch)",
    "manipulability_branch": "manipulability w (planner's branch)",
    "inverse_condition_branch": "inverse condition 1/k (planner's branch)",
    "solution_count_mc": "mean IK solution count S (weighted slab)",
    "reach_density": "reachability density (weighted maxent)",
}
PATH_COLOURS = ["w", "m", "c", "orange", "lime", "r"]


def draw_scene(ax, summary):
    draw_obstacles(ax, summary["scene"])
    start = summary["start_flange"]
    ax.plot(start[0], start[1], "r*", ms=10, zorder=5)


def read_paths(folder, seed):
    if folder is None:
        return [], None
    summary = read_json(folder)
    paths = []
    prefix = summary["scenes"][0]["name"] + "_" if "scenes" in summary else ""
    for name in summary["objectives"]:
        file = f"path_{prefix}{name}_{seed}.csv"
        if os.path.exists(os.path.join(folder, file)):
            rows = read_rows(folder, file)
            paths.append((name, [float(r["x"]) for r in rows], [float(r["y"]) for r in rows]))
    return paths, summary.get("goal")


def main():
    args = arguments(__doc__, ("paths", None, "a pass_ur10e or dexterity_paths results folder whose paths to overlay"),
                     ("seed", "1", "the seed of the overlaid paths (default 1)"))
    folder, paths_folder, seed = args.results, args.paths, args.seed
    rows = read_rows(folder, "maps.csv")
    summary = read_json(folder)
    measures = [name for name in rows[0] if name not in ("x", "y")]
    x = np.array([float(r["x"]) for r in rows])
    y = np.array([float(r["y"]) for r in rows])
    xs, ys = np.unique(x), np.unique(y)
    paths, goal = read_paths(paths_folder, seed)
    columns = min(4, len(measures))
    lines = (len(measures) + columns - 1) // columns
    fig, axes = plt.subplots(lines, columns, figsize=(4.2 * columns, 3.9 * lines), squeeze=False)
    for ax, name in zip(axes.flat, measures):
        values = np.array([float(r[name]) for r in rows]).reshape(len(ys), len(xs))
        mesh = ax.pcolormesh(xs, ys, values, shading="auto", cmap="viridis")
        fig.colorbar(mesh, ax=ax, shrink=0.85)
        draw_scene(ax, summary)
        for k, (planner, px, py) in enumerate(paths):
            ax.plot(px, py, "-", color=PATH_COLOURS[k % len(PATH_COLOURS)], lw=1.5, zorder=6, label=planner)
        if goal:
            ax.add_patch(patches.Circle(goal["center"], goal["radius"], fill=False, edgecolor="r", lw=1.5, zorder=4))
        ax.set_title(LABELS.get(name, name), fontsize=10)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
    for ax in list(axes.flat)[len(measures):]:
        ax.axis("off")
    if paths:
        axes.flat[0].legend(loc="lower left", fontsize=7)
    grid = summary["grid"]
    fig.suptitle(f"UR10e dexterity on the plane z0 = {grid['plane_z']} m, {grid['step']} m grid, "
                 f"R over {summary['orientations']} orientations" + (f"; paths: seed {seed}" if paths else ""))
    fig.tight_layout()
    save(fig, args.out, "dexterity_maps.png", 120)


main()
