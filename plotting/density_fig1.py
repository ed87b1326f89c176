"""The paper's Fig. 1: the component count of the batch mixture (b^n) against batches per joint b,
versus AGM-HOM's (2r)^s against depth s, as the density experiment recorded them (the
`mixture_components` column of rows.csv; the single Gaussian is b = 1 and s = 0).
Usage: /usr/bin/python3 plotting/density_fig1.py RESULTS_DIR [ROBOT] [--out DIR]   -> DIR/fig1_components.png
(RESULTS_DIR: a `wsd run experiments/density_accuracy/experiment.yaml` folder; ROBOT: default ur10e)"""
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from results_folder import arguments, fail, read_rows, save

args = arguments(__doc__, ("robot", "ur10e", "the robot whose counts to draw (default ur10e)"))
rows = [r for r in read_rows(args.results) if r["robot"] == args.robot and r["status"] == "ok"]
single = {int(r["mixture_components"]) for r in rows if r["method"] == "gaussian"}
batch = sorted({(int(r["batches"]), int(r["mixture_components"])) for r in rows if r["method"] == "batch"} |
               {(1, k) for k in single})
agm = sorted({(int(r["depth"]), int(r["mixture_components"])) for r in rows if r["method"] == "agm-hom"} |
             {(0, k) for k in single})
if not batch and not agm:
    fail(args.results + "/rows.csv", f"has no successful batch or agm-hom rows of robot {args.robot}")

fig, ax = plt.subplots(figsize=(5, 4))
for points, marker, label, dy in ((batch, "^-", "batch mixture, b^n", 8), (agm, "o-", "AGM-HOM, (2r)^s", -14)):
    ax.semilogy([p[0] for p in points], [p[1] for p in points], marker, label=label)
    for x, k in points:
        ax.annotate(f"{k:,}", (x, k), textcoords="offset points", xytext=(-4, dy), fontsize=7, ha="right")
ax.set_xticks(sorted({p[0] for p in batch + agm}))
ax.grid(alpha=0.3, which="both")
ax.set_title(f"components: batch mixture vs AGM-HOM ({args.robot})", fontsize=9)
ax.set_xlabel("batches per joint b  /  depth s")
ax.set_ylabel("components")
ax.legend()
fig.tight_layout()
save(fig, args.out, "fig1_components.png", 150)
