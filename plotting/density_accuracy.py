"""Density accuracy, two rows of panels per robot:
  top left:  AGM-HOM and maxent held-out log-likelihood against the moment order D, one line per
             fitter and depth (AGM-HOM) and per moment back end (maxent), with the baselines (single
             Gaussian, batch, best EM, best histogram) as horizontal lines;
  top right: held-out log-likelihood against fit time for every run, one marker per method;
  bottom:    Hellinger distance, total variation and KL(reference || model) against fit time.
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
method_marker = {"agm-hom": "o", "gaussian": "s", "batch": "^", "em": "D", "histogram": "x", "maxent": "*"}
grid_metrics = [("hellinger", "Hellinger distance"), ("total_variation", "total variation"),
                ("kl", "KL(reference ‖ model) [nats]")]


def moments_label(r):
    if r["moments"] == "monte-carlo":
        return f"Monte Carlo N={int(float(r['samples'])):.0e}"
    return r["moments"]


def maxent_colour(r, sources):
    return "k" if r["moments"] == "exact" else f"C{(sources.index(moments_label(r)) + 3) % 10}"


def label(r):
    if r["method"] == "batch":
        return f"batch b={r['batches']} (K={r['mixture_components']})"
    if r["method"] == "em":
        return f"EM K={r['components']}, N={int(float(r['samples'])):.0e}"
    if r["method"] == "histogram":
        return f"histogram {r['cells']}^r, N={int(float(r['samples'])):.0e}"
    return "single Gaussian"


fig = plt.figure(figsize=(15, 11.5 * len(robots)))
layout = fig.add_gridspec(2 * len(robots), 6, height_ratios=[1.25, 1] * len(robots))
for index, robot in enumerate(robots):
    left = fig.add_subplot(layout[2 * index, 0:3])
    right = fig.add_subplot(layout[2 * index, 3:6])
    bottom = [fig.add_subplot(layout[2 * index + 1, 2 * k:2 * k + 2]) for k in range(3)]
    mine = [r for r in rows if r["robot"] == robot and math.isfinite(r["ll"])]
    maxent = [r for r in mine if r["method"] == "maxent"]
    sources = sorted({moments_label(r) for r in maxent}, key=lambda s: (s != "exact", s))
    gaussian = [r["ll"] for r in mine if r["method"] == "gaussian"]
    top = max(r["ll"] for r in mine)
    floor = (gaussian[0] if gaussian else min(r["ll"] for r in mine)) - 0.5
    low = [r for r in rows if r["robot"] == robot and not (r["ll"] >= floor)]

    agm = [r for r in mine if r["method"] == "agm-hom"]
    offscale = {}  # order -> annotations so far, to stack them
    for fitter in fitters:
        for depth in sorted({r["depth"] for r in agm if r["fitter"] == fitter}):
            pts = sorted((int(r["order"]), r["ll"]) for r in agm if r["fitter"] == fitter and r["depth"] == depth)
            k = next(r["mixture_components"] for r in agm if r["fitter"] == fitter and r["depth"] == depth)
            left.plot([p[0] for p in pts], [max(p[1], floor) for p in pts], marker=fitter_style[fitter],
                      color=depth_colour.get(depth, "k"), linestyle="-" if fitter == "ceres" else "--",
                      label=f"{fitter}, s={depth} (K={k})", markersize=5)
            for order, ll in pts:
                if ll < floor:
                    n = offscale[order] = offscale.get(order, 0) + 1
                    left.annotate(f"{fitter} s={depth}: {ll:.3g}", (order, floor), textcoords="offset points",
                                  xytext=(5, 10 * n - 4), fontsize=6)
    for source in sources:
        pts = sorted((int(r["order"]), r["ll"]) for r in maxent if moments_label(r) == source)
        colour = maxent_colour(next(r for r in maxent if moments_label(r) == source), sources)
        left.plot([p[0] for p in pts], [max(p[1], floor) for p in pts], marker="*", markersize=9, color=colour,
                  linewidth=2.2 if source == "exact" else 1.2, label=f"maxent, {source} moments")
    for method, (colour, style) in baseline_style.items():
        candidates = [r for r in mine if r["method"] == method]
        if candidates:
            best = max(candidates, key=lambda r: r["ll"])
            left.axhline(best["ll"], color=colour, linestyle=style, linewidth=1,
                         label=("best " if len(candidates) > 1 else "") + label(best))
    left.set_ylim(floor - 0.02, top + 0.04)
    left.set_xticks(sorted({int(r["order"]) for r in agm + maxent}))
    left.set_xlabel("moment order D")
    left.set_ylabel("held-out log-likelihood [nats/sample]")
    left.set_title(f"{robot}: AGM-HOM and maxent by order (higher is better)")
    left.legend(fontsize=7, ncol=3, loc="upper center", bbox_to_anchor=(0.5, -0.13))
    left.grid(alpha=0.3)

    for method, marker in method_marker.items():
        pts = [r for r in mine if r["method"] == method]
        if not pts:
            continue
        if method == "maxent":
            for source in sources:
                sub = [r for r in pts if moments_label(r) == source and r["ll"] >= floor]
                right.scatter([r["t"] for r in sub], [r["ll"] for r in sub], marker="*", s=90,
                              color=maxent_colour(sub[0], sources) if sub else "k", label=f"maxent ({source})")
        elif method == "agm-hom":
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

    # The grid metrics against time (lower is better), one marker per method, maxent by moment source.
    for axis, (column, name) in zip(bottom, grid_metrics):
        for method, marker in method_marker.items():
            pts = [r for r in mine if r["method"] == method and r[column] not in ("", None)]
            if method == "maxent":
                for source in sources:
                    sub = [r for r in pts if moments_label(r) == source]
                    axis.scatter([r["t"] for r in sub], [float(r[column]) for r in sub], marker="*", s=70,
                                 color=maxent_colour(sub[0], sources) if sub else "k", label=f"maxent ({source})")
            elif pts:
                axis.scatter([r["t"] for r in pts], [float(r[column]) for r in pts], marker=marker, s=20,
                             color="C0" if method == "agm-hom" else "0.35", label=method)
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel("fit time [s]")
        axis.set_ylabel(f"{name} (lower is better)")
        axis.set_title(f"{robot}: {name} against time", fontsize=9)
        axis.grid(alpha=0.3, which="both")
    bottom[0].legend(fontsize=6, ncol=2)
fig.tight_layout()
save(fig, args.out, "density_accuracy.png", 130)
