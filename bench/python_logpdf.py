"""wsd.Mixture.logpdf from Python against the C++ benchmark BM_MixtureLogDensity, in one run.

Both evaluate the paper's density of ur10e (AGM-HOM, order 4, depth 2: 36 components) on 2^20
workspace points (seed 5); the Python figure includes the copy of the numpy array into the kernel's
column layout and the result array. Medians of `repetitions` runs, in points per second.

  PYTHONPATH=build/python /usr/bin/python3 bench/python_logpdf.py build/bench/wsd_gmm_bench [repetitions]
"""
import json
import subprocess
import sys
import time

import numpy as np

import wsd


def cpp_rate(binary, repetitions):
    result = subprocess.run([binary, "--benchmark_filter=BM_MixtureLogDensity", "--benchmark_format=json",
                             f"--benchmark_repetitions={repetitions}"], capture_output=True, text=True, check=True)
    runs = [b for b in json.loads(result.stdout)["benchmarks"] if b.get("run_type") == "iteration"]
    return float(np.median([b["items_per_second"] for b in runs]))


def python_rate(repetitions):
    robot = wsd.robot("ur10e")
    mixture = wsd.fit_density(robot)
    points = wsd.sample_workspace(robot, 1 << 20, seed=5)
    mixture.logpdf(points)  # warm-up, as Google Benchmark's first iterations
    seconds = []
    for _ in range(repetitions):
        start = time.perf_counter()
        mixture.logpdf(points)
        seconds.append(time.perf_counter() - start)
    return len(points) / float(np.median(seconds)), len(mixture)


def main():
    binary = sys.argv[1]
    repetitions = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    cpp = cpp_rate(binary, repetitions)
    python, components = python_rate(repetitions)
    cpp_after = cpp_rate(binary, repetitions)  # before and after the Python runs: load drift shows
    print(f"components {components}")
    print(f"cpp_points_per_s {cpp:.4g} {cpp_after:.4g}")
    print(f"python_points_per_s {python:.4g}")
    print(f"cpp_over_python {0.5 * (cpp + cpp_after) / python:.3f}")


if __name__ == "__main__":
    main()
