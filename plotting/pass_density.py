"""The paper's Fig. 4a: the normalised workspace density p~ on the task plane z0 (density_plane.csv
of a `wsd plan` run), with the obstacles, start and goal of its summary/config.
Usage: /usr/bin/python3 plotting/pass_density.py OUT_DIR   -> OUT_DIR/pass_density.png"""
import csv
import json
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from pass_common import draw_scene

folder = sys.argv[1]
rows = list(csv.DictReader(open(f"{folder}/density_plane.csv")))
x = np.array([float(r["x"]) for r in rows])
y = np.array([float(r["y"]) for r in rows])
p = np.array([float(r["density"]) for r in rows])
xs, ys = np.unique(x), np.unique(y)
grid = p.reshape(len(ys), len(xs))
summary = json.load(open(f"{folder}/summary.json"))
fig, ax = plt.subplots(figsize=(6, 5))
mesh = ax.pcolormesh(xs, ys, grid, shading="auto", cmap="viridis")
fig.colorbar(mesh, ax=ax, label="normalised density p~ = p / p_max")
draw_scene(ax, summary)
ax.set_title(f"density on the plane z0 = {summary['task_plane']['plane_z']} m ({summary['density']['method']})")
fig.tight_layout()
fig.savefig(f"{folder}/pass_density.png", dpi=150)
