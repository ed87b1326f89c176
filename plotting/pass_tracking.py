"""The paper's Fig. 6: virtual leader against simulated robot joints over time, and the best
path's J1 and J2 against RRT* iterations, for each planner of one seed of a `wsd plan` run.
Usage: /usr/bin/python3 plotting/pass_tracking.py RESULTS_DIR [SEED] [--out DIR]   -> DIR/pass_tracking_<seed>.png"""

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from results_folder import arguments, read_json, read_rows, save

args = arguments(__doc__, ("seed", "1", "the seed to draw (default 1)"))
folder, seed = args.results, args.seed
summary = read_json(folder)
names = list(summary["objectives"])
fig, axes = plt.subplots(2, len(names), figsize=(6.5 * len(names), 8), squeeze=False)
for column, name in enumerate(names):
    ax = axes[0][column]
    rows = read_rows(folder, f"trajectory_{name}_{seed}.csv")
    t = [float(r["t"]) for r in rows]
    joints = [k[len("leader_q"):] for k in rows[0] if k.startswith("leader_q")]
    for index, joint in enumerate(joints):
        color = f"C{index}"
        ax.plot(t, [float(r[f"leader_q{joint}"]) for r in rows], "--", color=color, lw=1)
        ax.plot(t, [float(r[f"robot_q{joint}"]) for r in rows], "-", color=color, lw=1.5, alpha=0.6,
                label=f"q{joint}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("joint angle [rad] (dashed: leader, solid: robot)")
    ax.set_title(f"{name}: virtual leader tracking")
    ax.legend(fontsize=7, ncol=3)
    ax = axes[1][column]
    costs = [r for r in read_rows(folder, f"costs_{name}_{seed}.csv") if r["J1"] != "nan"]
    iterations = [int(r["iteration"]) for r in costs]
    ax.plot(iterations, [float(r["J1"]) for r in costs], label="J1 of the best path")
    ax.plot(iterations, [float(r["J2"]) for r in costs], label="J2 of the best path (node sums)")
    ax.set_xlabel("RRT* iteration")
    ax.set_ylabel("cost")
    ax.set_title(f"{name}: cost against iterations")
    ax.legend(fontsize=8)
fig.tight_layout()
save(fig, args.out, f"pass_tracking_{seed}.png", 150)
