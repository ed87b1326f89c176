"""The paper's Fig. 5: RRT* trees and best paths of the J1 and J2 planners over the obstacles, on
the density, for one seed of a `wsd plan` run.
Usage: /usr/bin/python3 plotting/pass_trees.py RESULTS_DIR [SEED] [--out DIR]   -> DIR/pass_trees_<seed>.png"""

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection
import numpy as np

from pass_common import draw_scene
from results_folder import arguments, read_json, read_rows, save

args = arguments(__doc__, ("seed", "1", "the seed to draw (default 1)"))
folder, seed = args.results, args.seed
summary = read_json(folder)
names = list(summary["objectives"])
runs = read_rows(folder)
rows = read_rows(folder, "density_plane.csv")
xs = np.unique([float(r["x"]) for r in rows])
ys = np.unique([float(r["y"]) for r in rows])
grid = np.array([float(r["density"]) for r in rows]).reshape(len(ys), len(xs))
fig, axes = plt.subplots(1, len(names), figsize=(6 * len(names), 5.5), squeeze=False)
for ax, name in zip(axes[0], names):
    ax.pcolormesh(xs, ys, grid, shading="auto", cmap="Greys", alpha=0.5, vmin=0, vmax=1.5)
    edges = [((float(e["x1"]), float(e["y1"])), (float(e["x2"]), float(e["y2"])))
             for e in read_rows(folder, f"tree_{name}_{seed}.csv")]
    ax.add_collection(LineCollection(edges, colors="tab:blue", linewidths=0.3, alpha=0.5))
    path = read_rows(folder, f"path_{name}_{seed}.csv")
    ax.plot([float(p["x"]) for p in path], [float(p["y"]) for p in path], "-o", color="tab:orange", ms=2.5, lw=2,
            zorder=6)
    draw_scene(ax, summary)
    run = next(r for r in runs if r["objective"] == name and r["seed"] == seed)
    ax.set_title(f"{name}: J1 = {float(run['J1']):.2f}, J2 = {float(run['J2']):.2f}, "
                 f"mean p~ = {float(run['mean_density']):.2f}")
    ax.set_xlim(xs[0], xs[-1])
    ax.set_ylim(ys[0], ys[-1])
fig.tight_layout()
save(fig, args.out, f"pass_trees_{seed}.png", 150)
