"""The paper's Fig. 1: component count of the batch mixture (b^n, n = 6 joints) against batches
per joint, versus AGM-HOM's (2r)^s (r = 3) against depth s.
Usage: /usr/bin/python3 plotting/density_fig1.py OUT.png"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

n, r = 6, 3
fig, ax = plt.subplots(figsize=(5, 4))
b = list(range(1, 7))
ax.semilogy(b, [x ** n for x in b], "^-", label=f"batch mixture, b^{n}")
s = list(range(0, 5))
ax.semilogy(s, [(2 * r) ** x for x in s], "o-", label=f"AGM-HOM, (2r)^s, r = {r}")
for xs, f, dy in ((b, lambda x: x ** n, 8), (s, lambda x: (2 * r) ** x, -14)):
    for x in xs:
        ax.annotate(f"{f(x):,}", (x, f(x)), textcoords="offset points", xytext=(-4, dy), fontsize=7, ha="right")
ax.grid(alpha=0.3, which="both")
ax.set_title("components: batch mixture vs AGM-HOM (ur10e, n = 6, r = 3)", fontsize=9)
ax.set_xlabel("batches per joint b  /  depth s")
ax.set_ylabel("components")
ax.legend()
fig.tight_layout()
fig.savefig(sys.argv[1] if len(sys.argv) > 1 else "density_fig1.png", dpi=150)
