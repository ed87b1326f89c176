"""The paper's Fig. 4a: the normalised workspace density p~ on the task plane z0 (density_plane.csv
of a `wsd plan` run), with the obstacles, start and goal of its summary/config.
Usage: /usr/bin/python3 plotting/pass_density.py RESULTS_DIR [--out DIR]   -> DIR/pass_density.png"""

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from pass_common import draw_scene
from results_folder import arguments, read_json, read_rows, save

args = arguments(__doc__)
rows = read_rows(args.results, "density_plane.csv")
x = np.array([float(r["x"]) for r in rows])
y = np.array([float(r["y"]) for r in rows])
p = np.array([float(r["density"]) for r in rows])
xs, ys = np.unique(x), np.unique(y)
grid = p.reshape(len(ys), len(xs))
summary = read_json(args.results)
fig, ax = plt.subplots(figsize=(6, 5))
mesh = ax.pcolormesh(xs, ys, grid, shading="auto", cmap="viridis")
fig.colorbar(mesh, ax=ax, label="normalised density p~ = p / p_max")
draw_scene(ax, summary)
ax.set_title(f"density on the plane z0 = {summary['task_plane']['plane_z']} m ({summary['density']['method']})")
fig.tight_layout()
save(fig, args.out, "pass_density.png", 150)
