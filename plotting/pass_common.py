"""Shared drawing for the pass_*.py figures: the scene of a `wsd plan` run (from its summary.json),
start and goal, reachable annulus, in the DH base frame."""
import math

import matplotlib.patches as patches


def draw_obstacles(ax, scene, **style):
    """The discs and boxes of a summary's `scene`, grey with a black edge unless `style` says otherwise."""
    style = {"facecolor": "0.55", "edgecolor": "k", "alpha": 0.8, "zorder": 3, **style}
    for obstacle in scene["obstacles"]:
        cx, cy = obstacle["center"]
        if obstacle["type"] == "disc":
            shape = patches.Circle((cx, cy), obstacle["radius"])
        else:
            w, h = obstacle["size"]
            shape = patches.Rectangle((cx - w / 2, cy - h / 2), w, h)
        shape.set(**style)
        ax.add_patch(shape)


def draw_scene(ax, summary):
    draw_obstacles(ax, summary["scene"])
    goal = summary["goal"]
    ax.add_patch(patches.Circle(goal["center"], goal["radius"], fill=False, edgecolor="r", lw=2, zorder=4))
    plane = summary["task_plane"]
    for radius in (plane["rho_min"], plane["rho_max"]):
        ax.add_patch(patches.Circle((0, 0), radius, fill=False, ls=":", edgecolor="w", lw=0.8, zorder=2))
    start = plane["rho_start"]
    ax.plot(start * math.cos(plane["psi_start"]), start * math.sin(plane["psi_start"]), "r*", ms=12, zorder=5)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (DH base frame)")
    ax.set_ylabel("y [m]")
