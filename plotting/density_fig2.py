"""The paper's Fig. 2 on a planar chain: Monte Carlo samples, the initial split components (the
split of the moment Gaussian, docs/mathematics.md, "Gaussian mixtures from moments") and the AGM-HOM depth-1 fit, as 2σ ellipses.
Usage: /usr/bin/python3 plotting/density_fig2.py WSD_BINARY OUT.png [ROBOT]  (planar-N preset)"""
import json
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

wsd, out = sys.argv[1], sys.argv[2]
robot = sys.argv[3] if len(sys.argv) > 3 else "planar-2"
links = int(robot.split("-")[1])


def mixture(*args):
    text = subprocess.run([wsd, "density", "--robot", robot, *args], check=True, capture_output=True, text=True).stdout
    return json.loads(text)["components"]


gaussian = mixture("--method", "gaussian")[0]
fitted = mixture("--order", "4", "--depth", "1")
mean, cov = np.array(gaussian["mean"]), np.array(gaussian["covariance"])
factor, beta = np.linalg.cholesky(cov), 0.5
split = [{"mean": mean + sign * beta * np.sqrt(2) * factor[:, j], "covariance": (1 - beta ** 2) * cov}
         for j in range(2) for sign in (1, -1)]

rng = np.random.default_rng(3)
theta = rng.uniform(-np.pi, np.pi, size=(20000, links))
angle = np.cumsum(theta, axis=1)
x = (-np.sin(angle) / links).sum(axis=1)  # link along local +y: [0, l] rotated by the summed angle
y = (np.cos(angle) / links).sum(axis=1)

fig, ax = plt.subplots(figsize=(5.5, 5.5))
ax.scatter(x, y, s=0.5, alpha=0.2, color="grey", label="Monte Carlo samples")
t = np.linspace(0, 2 * np.pi, 100)
circle = np.stack([np.cos(t), np.sin(t)])
for components, style, label in ((split, "--", "initial split"), (fitted, "-", "fitted (order 4)")):
    for i, c in enumerate(components):
        ellipse = np.array(c["mean"])[:, None] + 2 * np.linalg.cholesky(np.array(c["covariance"])) @ circle
        ax.plot(ellipse[0], ellipse[1], style, color="C0" if style == "--" else "C3", label=label if i == 0 else None)
ax.set_aspect("equal")
ax.set_xlabel("x [m]")
ax.set_ylabel("y [m]")
ax.set_title(f"{robot}: AGM-HOM depth 1 (2σ ellipses)")
ax.legend(loc="upper right", fontsize=8)
fig.tight_layout()
fig.savefig(out, dpi=150)
