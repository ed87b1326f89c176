"""Redraws one figure from a committed reference results folder, as a machine that never ran the
experiment would: runs `/usr/bin/python3 SCRIPT RESULTS_DIR [ARGS...] --out OUT_DIR` with
MPLBACKEND=Agg and no wsd binary on PATH, then checks that every expected PNG was written and holds
a drawing (a real PNG, at least 300 × 200 pixels, >= 2 % of the pixels off the background colour,
>= 64 distinct colours) and that the results folder was left as it was.
Usage: draw_figure.py OUT_DIR PNG[,PNG...] SCRIPT RESULTS_DIR [ARGS...]"""
import os
import shutil
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.image
import numpy as np


def listing(folder):
    return {name: (os.stat(os.path.join(folder, name)).st_size, os.stat(os.path.join(folder, name)).st_mtime_ns)
            for name in sorted(os.listdir(folder))}


def check_png(path):
    with open(path, "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            return "is not a PNG"
    image = matplotlib.image.imread(path)
    height, width = image.shape[:2]
    if width < 300 or height < 200:
        return f"is only {width} x {height} pixels"
    pixels = (image[..., :3].reshape(-1, 3) * 255).round().astype(np.uint8)
    colours, counts = np.unique(pixels, axis=0, return_counts=True)
    drawn = 1 - counts.max() / len(pixels)
    if drawn < 0.02:
        return f"is nearly blank ({100 * drawn:.2f} % of the pixels off the background)"
    if len(colours) < 64:
        return f"has only {len(colours)} colours"
    return None


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    out, script, results = (os.path.abspath(path) for path in (sys.argv[1], sys.argv[3], sys.argv[4]))
    expected, extra = sys.argv[2].split(","), sys.argv[5:]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    before = listing(results)
    env = {"PATH": "/usr/bin:/bin", "MPLBACKEND": "Agg", "HOME": os.environ.get("HOME", "/tmp"),
           "MPLCONFIGDIR": out + ".mplconfig"}
    done = subprocess.run(["/usr/bin/python3", script, results, *extra, "--out", out], env=env,
                          capture_output=True, text=True, cwd=os.path.dirname(out))
    problems = []
    if done.returncode != 0:
        problems.append(f"{script} exited {done.returncode}:\n{done.stderr}")
    for name in expected:
        path = os.path.join(out, name)
        if not os.path.isfile(path):
            problems.append(f"{path} was not written")
        else:
            why = check_png(path)
            if why:
                problems.append(f"{path} {why}")
    if listing(results) != before:
        problems.append(f"{script} changed the results folder {results}")
    if problems:
        sys.exit("\n".join(problems))
    print(f"{script}: {', '.join(expected)} drawn from {results}")


main()
