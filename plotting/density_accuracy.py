"""Density accuracy, one row of panels per robot:
  left:  AGM-HOM held-out log-likelihood against the moment order D, one line per fitter and depth,
         with the baselines (single Gaussian, batch, best EM, best histogram) as horizontal lines;
  right: held-out log-likelihood against fit time for every run, one marker per method.
The y axis spans the single Gaussian's log-likelihood minus 0.5 nats up to the best run; runs
below that (collapsed fits) are drawn on the lower edge as open down-triangles and counted.
Usage: /usr/bin/python3 plotting/density_accuracy.py RESULTS_DIR [--out DIR]  -> DIR/density_accuracy.png
(RESULTS_DIR: a `wsd run experiments/density_accuracy/experiment.yaml` folder, e.g. results/density_accuracy/reference)"""
import math

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from results_folder import arguments, read_rows, save

args = arguments(__doc__)
rows = [r for r in read_rows(args.results) if r["status"] == "ok"]
for r in rows:
    r["ll"] = float(r["log_likelihood"])
    r["t"] = max(float(r["time_s"]), 1e-5)
robots = sorted({r["robot"] for r in rows})
fitters = sorted({r["fitter"] for r in rows if r["method"] == "agm-hom"})
fitter_style = {f: s for f, s in zip(fitters, ["o", "s", "D", "^", "v", "P"])}
depth_colour = {"1": "C0", "2": "C1", "3": "C2", "4": "C3"}
baseline_style = {"gaussian": ("C3", "-"), "batch": ("C4", "--"), "em": ("C5", "-."), "histogram": ("C7", ":")}
method_marker = {"agm-hom": "o", "gaussian": "s", "batch": "^", "em": "D", "histogram": "x"}


def label(r):
    if r["method"] == "batch":
        return f"batch b={r['batches']} (K={r['components']})"
    if r["method"] == "em":
        return f"EM K={r['components']}, N={int(float(r['samples'])):.0e}"
    if r["method"] == "histogram":
        return f"histogram {r['cells']}^r, N={int(float(r['samples'])):.0e}"
    return "single Gaussian"


fig, axes = plt.subplots(len(robots), 2, figsize=(13, 6.4 * len(robots)), squeeze=False)
for (left, right), robot in zip(axes, robots):
    mine = [r for r in rows if r["robot"] == robot and math.isfinite(r["ll"])]
    gaussian = [r["ll"] for r in mine if r["method"] == "gaussian"]
    top = max(r["ll"] for r in mine)
    floor = (gaussian[0] if gaussian else min(r["ll"] for r in mine)) - 0.5
    low = [r for r in rows if r["robot"] == robot and not (r["ll"] >= floor)]

    agm = [r for r in mine if r["method"] == "agm-hom"]
    offscale = {}  # order -> annotations so far, to stack them
    for fitter in fitters:
        for depth in sorted({r["depth"] for r in agm if r["fitter"] == fitter}):
            pts = sorted((int(r["order"]), r["ll"]) for r in agm if r["fitter"] == fitter and r["depth"] == depth)
            k = next(r["components"] for r in agm if r["fitter"] == fitter and r["depth"] == depth)
            left.plot([p[0] for p in pts], [max(p[1], floor) for p in pts], marker=fitter_style[fitter],
                      color=depth_colour.get(depth, "k"), linestyle="-" if fitter == "ceres" else "--",
                      label=f"{fitter}, s={depth} (K={k})", markersize=5)
            for order, ll in pts:
                if ll < floor:
                    n = offscale[order] = offscale.get(order, 0) + 1
                    left.annotate(f"{fitter} s={depth}: {ll:.3g}", (order, floor), textcoords="offset points",
                                  xytext=(5, 10 * n - 4), fontsize=6)
    for method, (colour, style) in baseline_style.items():
        candidates = [r for r in mine if r["method"] == method]
        if candidates:
            best = max(candidates, key=lambda r: r["ll"])
            left.axhline(best["ll"], color=colour, linestyle=style, linewidth=1,
                         label=("best " if len(candidates) > 1 else "") + label(best))
    left.set_ylim(floor - 0.02, top + 0.04)
    left.set_xticks(sorted({int(r["order"]) for r in agm}))
    left.set_xlabel("AGM-HOM moment order D")
    left.set_ylabel("held-out log-likelihood [nats/sample]")
    left.set_title(f"{robot}: AGM-HOM by order, fitter and depth (higher is better)")
    left.legend(fontsize=7, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.13))
    left.grid(alpha=0.3)

    for method, marker in method_marker.items():
        pts = [r for r in mine if r["method"] == method]
        if not pts:
            continue
        if method == "agm-hom":
            for fitter in fitters:
                sub = [r for r in pts if r["fitter"] == fitter and r["ll"] >= floor]
                if sub:
                    right.scatter([r["t"] for r in sub], [r["ll"] for r in sub], marker=fitter_style[fitter],
                                  c=[depth_colour.get(r["depth"], "k") for r in sub], s=22,
                                  label=f"AGM-HOM {fitter}")
        else:
            sub = [r for r in pts if r["ll"] >= floor]
            right.scatter([r["t"] for r in sub], [r["ll"] for r in sub], marker=marker, s=30, color="k",
                          facecolors="none" if marker in "sD^" else None, label=method)
    if low:
        right.scatter([r["t"] for r in low], [floor] * len(low), marker="v", facecolors="none", color="r", s=40,
                      label=f"{len(low)} run(s) below {floor:.2f}")
    for depth in sorted({r["depth"] for r in mine if r["method"] == "agm-hom"}):
        right.scatter([], [], marker="o", color=depth_colour.get(depth, "k"), s=22, label=f"AGM-HOM depth s={depth}")
    right.set_xscale("log")
    right.set_ylim(floor - 0.02, top + 0.04)
    right.set_xlabel("fit time [s] (sampling + fit; scoring excluded)")
    right.set_ylabel("held-out log-likelihood [nats/sample]")
    right.set_title(f"{robot}: accuracy against time")
    right.legend(fontsize=7, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.13))
    right.grid(alpha=0.3)
fig.tight_layout()
save(fig, args.out, "density_accuracy.png", 130)
