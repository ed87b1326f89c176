"""The paper's Fig. 2 on a planar chain: Monte Carlo samples of the workspace, the initial split of
the moment Gaussian (docs/mathematics.md, "Gaussian mixtures from moments") and the AGM-HOM depth-1
fit, as 2σ ellipses — from the first successful agm-hom row of rows.csv and its mixture_<run>.json,
split_<run>.json and samples_<run>.csv (the density kind's `artifacts: {mixtures: true, samples: N}`).
Usage: /usr/bin/python3 plotting/density_fig2.py RESULTS_DIR [--out DIR]   -> DIR/fig2_planar.png
(RESULTS_DIR: a `wsd run experiments/density_fig2/experiment.yaml` folder)"""
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from results_folder import arguments, fail, read_json, read_rows, save

args = arguments(__doc__)
row = next((r for r in read_rows(args.results) if r["method"] == "agm-hom" and r["status"] == "ok"), None)
if row is None:
    fail(args.results + "/rows.csv", "has no successful agm-hom row")
run = row["run"]
fitted = read_json(args.results, f"mixture_{run}.json")["components"]
split = read_json(args.results, f"split_{run}.json")["components"]
samples = read_rows(args.results, f"samples_{run}.csv")

fig, ax = plt.subplots(figsize=(5.5, 5.5))
ax.scatter([float(s["x"]) for s in samples], [float(s["y"]) for s in samples], s=0.5, alpha=0.2, color="grey",
           label=f"Monte Carlo samples ({len(samples)})")
t = np.linspace(0, 2 * np.pi, 100)
circle = np.stack([np.cos(t), np.sin(t)])
for components, style, colour, label in ((split, "--", "C0", "initial split"),
                                         (fitted, "-", "C3", f"fitted (order {row['order']})")):
    for i, c in enumerate(components):
        ellipse = np.array(c["mean"])[:, None] + 2 * np.linalg.cholesky(np.array(c["covariance"])) @ circle
        ax.plot(ellipse[0], ellipse[1], style, color=colour, label=label if i == 0 else None)
ax.set_aspect("equal")
ax.set_xlabel("x [m]")
ax.set_ylabel("y [m]")
ax.set_title(f"{row['robot']}: AGM-HOM depth {row['depth']}, {row['fitter']} (2σ ellipses)")
ax.legend(loc="upper right", fontsize=8)
fig.tight_layout()
save(fig, args.out, "fig2_planar.png", 150)
