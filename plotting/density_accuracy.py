"""Held-out log-likelihood against time, one marker style per method (issue 4).
Usage: /usr/bin/python3 plotting/density_accuracy.py results/density_accuracy/<stamp>  -> <stamp>/density_accuracy.png"""
import csv
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

folder = sys.argv[1]
rows = [r for r in csv.DictReader(open(f"{folder}/rows.csv")) if r["status"] == "ok"]
robots = sorted({r["robot"] for r in rows})
markers = {"agm-hom": "o", "gaussian": "s", "batch": "^", "em": "D", "histogram": "x"}
fig, axes = plt.subplots(1, len(robots), figsize=(6 * len(robots), 4.5), squeeze=False)
for ax, robot in zip(axes[0], robots):
    for method, marker in markers.items():
        for fitter in sorted({r["fitter"] for r in rows if r["method"] == method}):
            pts = [(float(r["time_s"]), float(r["log_likelihood"])) for r in rows
                   if r["robot"] == robot and r["method"] == method and r["fitter"] == fitter
                   and r["log_likelihood"] not in ("-inf", "nan")]
            if pts:
                ax.scatter([max(p[0], 1e-5) for p in pts], [p[1] for p in pts], marker=marker,
                           label=method + (f" ({fitter})" if fitter else ""))
    ax.set_xscale("log")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("held-out log-likelihood [nats/sample]")
    ax.set_title(robot)
    ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(f"{folder}/density_accuracy.png", dpi=150)
