#!/usr/bin/python3
"""Peer baseline: vectorised numpy forward kinematics of the UR10e (the same distal-to-base point
recursion as wsd's BatchPositions), alone and with raw-moment accumulation to order 4.
Prints one JSON line: {"fk_per_s": ..., "fk_moments4_per_s": ...}.
Run: /usr/bin/python3 bench/peers/numpy_fk.py [samples]"""
import json
import sys
import time

import numpy as np

D = [0.1807, 0.0, 0.0, 0.17415, 0.11985, 0.11655]
A = [0.0, -0.6127, -0.57155, 0.0, 0.0, 0.0]
ALPHA = np.radians([90.0, 0.0, 0.0, 90.0, -90.0, 0.0])


def positions(theta):
    n = theta.shape[1]
    x, y, z = np.zeros(n), np.zeros(n), np.zeros(n)
    for i in reversed(range(6)):
        ca, sa = np.cos(ALPHA[i]), np.sin(ALPHA[i])
        px = x + A[i]
        py = ca * y - sa * z
        z = sa * y + ca * z + D[i]
        c, s = np.cos(theta[i]), np.sin(theta[i])
        x, y = c * px - s * py, s * px + c * py
    return x, y, z


def moments(x, y, z, order):
    px = [np.ones_like(x)]
    py = [np.ones_like(y)]
    pz = [np.ones_like(z)]
    for _ in range(order):
        px.append(px[-1] * x)
        py.append(py[-1] * y)
        pz.append(pz[-1] * z)
    out = []
    for d in range(order + 1):
        for kx in range(d, -1, -1):
            for ky in range(d - kx, -1, -1):
                v = px[kx] * py[ky] * pz[d - kx - ky]
                out.append((v.mean(), (v * v).mean()))
    return out


def rate(samples, with_moments, batch=1_000_000):
    rng = np.random.default_rng(1)
    start = time.perf_counter()
    done = 0
    while done < samples:
        n = min(batch, samples - done)
        theta = rng.uniform(-np.pi, np.pi, size=(6, n))
        x, y, z = positions(theta)
        if with_moments:
            moments(x, y, z, 4)
        done += n
    return samples / (time.perf_counter() - start)


if __name__ == "__main__":
    samples = int(float(sys.argv[1])) if len(sys.argv) > 1 else 4_000_000
    print(json.dumps({"samples": samples, "fk_per_s": rate(samples, False),
                      "fk_moments4_per_s": rate(samples, True)}))
