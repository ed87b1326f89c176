"""The wsd Python module against the `wsd` command and independent computations.

Run by ctest with PYTHONPATH at the built module, WSD_BINARY the `wsd` command and WSD_SOURCE_DIR.
"""
import csv
import io
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import wsd
from cli_calls import PANDA, UR10E_URDF, calls_beside, cli, cli_error
from cli_records import maxent_formula



def cli_moments(*arguments):
    result = cli("moments", *arguments)
    assert result.returncode == 0, result.stderr
    rows = list(csv.reader(io.StringIO(result.stdout)))
    header, body = rows[0], rows[1:]
    dim = len(header) - 2
    exponents = np.array([[int(v) for v in row[:dim]] for row in body])
    values = np.array([float(row[dim]) for row in body])
    errors = np.array([float(row[dim + 1]) for row in body])
    return exponents, values, errors


@pytest.mark.parametrize("robot", ["ur10e", "planar-3", PANDA, UR10E_URDF])
def test_exact_moments_equal_the_cli(robot):
    exponents, values, errors = cli_moments("--robot", robot, "--order", "4", "--backend", "exact")
    m = wsd.moments(wsd.robot(robot), 4)
    assert np.array_equal(m["exponents"], exponents)
    assert np.array_equal(m["values"], values)  # the CSV carries 17 significant digits: bit for bit
    assert np.array_equal(m["stderr"], errors)


@pytest.mark.parametrize("backend,options,flags", [
    ("monte-carlo", {"samples": 20000, "seed": 9}, ["--samples", "20000", "--seed", "9"]),
    ("monte-carlo", {"samples": 4096.0, "sampler": "sobol"}, ["--samples", "4096", "--sampler", "sobol"]),
    ("convolution", {"cells": 16, "angular_nodes": 24}, ["--cells", "16", "--angular-nodes", "24"]),
    ("cut:6", {}, []),
])
def test_moment_back_ends_with_options_equal_the_cli(backend, options, flags):
    robot = "planar-3" if backend == "convolution" else PANDA
    exponents, values, errors = cli_moments("--robot", robot, "--order", "3", "--backend", backend, *flags)
    m = wsd.moments(wsd.robot(robot), 3, backend=backend, **options)
    assert np.array_equal(m["exponents"], exponents)
    assert np.array_equal(m["values"], values)
    assert np.array_equal(m["stderr"], errors)


def test_workspace_samples_have_the_exact_mean_within_five_sigma():
    robot = wsd.robot(PANDA)
    points = wsd.sample_workspace(robot, 200000, seed=4)
    assert points.shape == (200000, 3)
    mean = wsd.moments(robot, 1)["values"][1:4]
    se = points.std(axis=0) / np.sqrt(len(points))
    assert np.all(np.abs(points.mean(axis=0) - mean) < 5 * se)
    assert np.array_equal(points, wsd.sample_workspace(robot, 200000, seed=4))
    q = np.array([0.1, -0.3, 0.2, -1.5, 0.4, 1.2, -0.7])
    assert robot.position(q).shape == (3,) and robot.limits.shape == (7, 2)


def mixture_logpdf_numpy(mixture, x):
    """The mixture's log density from its weights, means and covariances, in numpy (log-sum-exp)."""
    terms = []
    for w, mu, cov in zip(mixture.weights, mixture.means, mixture.covariances):
        d = x - mu
        _, logdet = np.linalg.slogdet(cov)
        q = np.einsum("ni,ni->n", d, np.linalg.solve(cov, d.T).T)
        terms.append(np.log(w) - 0.5 * (q + logdet + x.shape[1] * np.log(2 * np.pi)))
    terms = np.array(terms)
    top = terms.max(axis=0)
    return top + np.log(np.exp(terms - top).sum(axis=0))


def test_fit_density_equals_the_cli_and_logpdf_equals_numpy_and_the_cli(tmp_path):
    out = tmp_path / "ur10e.json"
    result = cli("density", "--robot", "ur10e", "--order", "4", "--depth", "1", "--out", str(out), "--metrics",
                 "--reference-samples", "5000")
    assert result.returncode == 0, result.stderr
    metrics = dict(line.split() for line in result.stdout.splitlines())
    components = json.loads(out.read_text())["components"]
    robot = wsd.robot("ur10e")
    mixture = wsd.fit_density(robot, method="agm-hom", order=4, depth=1)
    assert len(mixture) == len(components) == 6 and mixture.dim == 3
    assert np.allclose(mixture.weights, [c["weight"] for c in components], rtol=0, atol=1e-12)
    assert np.allclose(mixture.means, [c["mean"] for c in components], rtol=0, atol=1e-12)
    assert np.allclose(mixture.covariances, [c["covariance"] for c in components], rtol=0, atol=1e-12)
    # The CLI's held-out log-likelihood: the mean log density on SampleWorkspace(seed + 1000003).
    x = wsd.sample_workspace(robot, 5000, seed=1 + 1000003)
    logpdf = mixture.logpdf(x)
    assert abs(logpdf.mean() - float(metrics["log_likelihood"])) <= 5e-7
    assert np.allclose(logpdf, mixture_logpdf_numpy(mixture, x), rtol=1e-10, atol=1e-10)
    assert np.array_equal(wsd.read_mixture(str(out)).logpdf(x), wsd.Mixture.from_json(out.read_text()).logpdf(x))
    assert np.allclose(wsd.read_mixture(str(out)).logpdf(x), logpdf, rtol=0, atol=1e-10)
    # Any layout and dtype: C order, a strided view, float32 (to float32 rounding), a broadcast row.
    assert np.array_equal(mixture.logpdf(np.ascontiguousarray(x)), logpdf)
    assert np.allclose(mixture.logpdf(np.ascontiguousarray(x[::-1])[::-2]), logpdf[::2], rtol=0, atol=1e-12)
    assert np.allclose(mixture.logpdf(x[::3]), logpdf[::3], rtol=0, atol=1e-12)
    assert np.allclose(mixture.logpdf(x.astype(np.float32)), logpdf, rtol=0, atol=1e-4)
    assert np.allclose(mixture.logpdf(np.broadcast_to(x[7], (5, 3))), logpdf[7], rtol=0, atol=1e-12)
    draws = mixture.sample(100000, seed=3)
    assert draws.shape == (100000, 3)
    mean = (mixture.weights[:, None] * mixture.means).sum(axis=0)
    assert np.all(np.abs(draws.mean(axis=0) - mean) < 5 * draws.std(axis=0) / np.sqrt(len(draws)))


@pytest.mark.parametrize("method,options,flags", [
    ("gaussian", {}, []),
    ("batch", {"batches": 2}, ["--batches", "2"]),
    ("em", {"components": 3, "samples": 3000, "seed": 5}, ["--components", "3", "--samples", "3000", "--seed", "5"]),
])
def test_other_density_methods_equal_the_cli(tmp_path, method, options, flags):
    out = tmp_path / "mixture.json"
    result = cli("density", "--robot", "planar-3", "--method", method, *flags, "--out", str(out))
    assert result.returncode == 0, result.stderr
    expected = wsd.read_mixture(str(out))
    mixture = wsd.fit_density(wsd.robot("planar-3"), method=method, **options)
    assert len(mixture) == len(expected)
    for field in ("weights", "means", "covariances"):
        assert np.allclose(getattr(mixture, field), getattr(expected, field), rtol=0, atol=1e-12), field


def test_maxent_file_of_the_cli_is_read_back_and_logpdf_equals_its_formula(tmp_path):
    path = tmp_path / "maxent.json"
    result = cli("density", "--robot", "ur10e", "--method", "maxent", "--order", "6", "--out", str(path))
    assert result.returncode == 0, result.stderr
    document = json.loads(path.read_text())
    assert document["method"] == "maxent" and document["order"] == 6
    points = np.vstack([wsd.sample_workspace(wsd.robot("ur10e"), 2000, seed=4), [[5.0, 0.0, 0.0]]])
    expected = maxent_formula(document, points)
    read = wsd.read_density(str(path))
    assert isinstance(read, wsd.MaxEntDensity)
    np.testing.assert_allclose(read.logpdf(points)[:-1], expected[:-1], rtol=0, atol=1e-9)
    assert read.logpdf(points)[-1] == -np.inf and expected[-1] == -np.inf
    fitted = wsd.fit_density(wsd.robot("ur10e"), method="maxent", order=6)
    np.testing.assert_array_equal(fitted.logpdf(points), read.logpdf(points))
    assert fitted.exponents.shape == (84, 3) and fitted.sample(500, seed=3).shape == (500, 3)
    # The density integrates to 1 over its support: Monte Carlo over the box, within 5 standard errors.
    rng = np.random.default_rng(8)
    box = rng.uniform(read.lower, read.upper, size=(400000, 3))
    volume = np.prod(read.upper - read.lower)
    values = volume * np.exp(read.logpdf(box))
    assert abs(values.mean() - 1.0) < 5 * values.std() / np.sqrt(len(values))


def test_read_paths_follow_the_cli(tmp_path):
    # read_density follows a symlink to a regular file, as the CLI's readers do; a maxent file read
    # as a mixture says what it is; a NumPy integer is an order; a folder the system will not let
    # wsd.run create is an OSError (an I/O fault), not a ValueError.
    path = tmp_path / "maxent.json"
    assert cli("density", "--robot", "planar-3", "--method", "maxent", "--order", "4", "--out",
               str(path)).returncode == 0
    os.symlink(path, tmp_path / "link.json")
    assert wsd.read_density(str(tmp_path / "link.json")).order == 4
    with pytest.raises(ValueError, match="maximum-entropy density file, not a Gaussian mixture"):
        wsd.read_mixture(str(path))
    # A file over the 64 MiB bound is refused from its size, before a byte is read (a sparse 5 GB file).
    big = tmp_path / "big.json"
    with open(big, "wb") as handle:
        handle.truncate(5 * 10**9)
    with pytest.raises(ValueError, match="at most 64 MiB"):
        wsd.read_density(str(big))
    assert wsd.fit_density(wsd.robot("planar-3"), method="maxent", order=np.int64(4)).order == 4
    config = tmp_path / "sweep.yaml"
    config.write_text("kind: moments\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\n")
    with pytest.raises(OSError, match="cannot create folder"):
        wsd.run(str(config), out="/sys/wsd-cannot-write-here")


def test_maxent_failure_is_a_value_error_free_run_failure():
    with pytest.raises(ValueError, match="moments"):
        wsd.fit_density(wsd.robot("ur10e"), method="maxent", moments="kde")
    with pytest.raises(RuntimeError, match="not-realisable"):
        wsd.fit_density(wsd.robot("ur10e"), method="maxent", order=12, moments="monte-carlo", samples=40)


def test_bad_robot_file_raises_value_error_with_the_cli_message(tmp_path):
    bad = tmp_path / "arm.yaml"
    bad.write_text("name: arm\nconvention: dh\njoints:\n  - {d: 0.1, limits: [0, 5e-324]}\n")
    message = cli_error("moments", "--robot", str(bad), "--order", "2")
    assert str(bad) in message
    with pytest.raises(ValueError) as error:
        wsd.robot(str(bad))
    assert str(error.value) == message
    broken = tmp_path / "broken.urdf"
    broken.write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'>")
    with pytest.raises(ValueError) as error:
        wsd.robot(str(broken))
    assert str(error.value) == cli_error("moments", "--robot", str(broken), "--order", "2")


@pytest.mark.parametrize("call,flags,key", [
    (lambda r: wsd.moments(r, 13), ["--order", "13"], "order = 13"),
    (lambda r: wsd.moments(r, 2, backend="monte-carlo", samples=0), ["--order", "2", "--backend", "monte-carlo",
                                                                      "--samples", "0"], "samples = 0"),
    (lambda r: wsd.moments(r, 2, backend="monte-carlo", sampler="halton"), ["--order", "2", "--backend",
                                                                             "monte-carlo", "--sampler", "halton"],
     "sampler = halton"),
    (lambda r: wsd.moments(r, 2, backend="no-such"), ["--order", "2", "--backend", "no-such"], "backend = no-such"),
])
def test_bad_options_raise_value_error_with_the_cli_problem(call, flags, key):
    """The message names the keyword where the CLI names the flag; the problem text is the same."""
    message = cli_error("moments", "--robot", "ur10e", *flags)
    with pytest.raises(ValueError) as error:
        call(wsd.robot("ur10e"))
    text = str(error.value)
    assert text.startswith("wsd.moments: ") and key in text and "\n" not in text
    assert text.split(" = ", 1)[1] == message.split(" = ", 1)[1]


def test_other_bad_input_raises_value_error():
    ur10e = wsd.robot("ur10e")
    cases = [
        (lambda: wsd.moments(ur10e, 2, backend="monte-carlo", sampels=10), "sampels"),
        (lambda: wsd.fit_density(ur10e, order=13), "wsd.fit_density: order = 13"),
        (lambda: wsd.fit_density(ur10e, method="magic"), "wsd.fit_density: method = magic"),
        (lambda: wsd.fit_density(ur10e, depth=True), "wsd.fit_density: depth"),
        (lambda: wsd.fit_density(ur10e, colour=3), "colour"),
        (lambda: wsd.fit_density(ur10e, method="gaussian").logpdf(np.zeros((4, 2))), "rows of 3 coordinates"),
        (lambda: wsd.fit_density(ur10e, method="gaussian").sample(0), "wsd.Mixture.sample: n = 0"),
        (lambda: wsd.sample_workspace(ur10e, 10, seed=-1), "wsd.sample_workspace: seed = -1"),
        (lambda: ur10e.position([0.0, 1.0]), "wsd.Robot.position: q = 2 values"),
        (lambda: wsd.robot("no-such-robot"), "wsd.robot: name = no-such-robot"),
        (lambda: wsd.read_mixture("/no/such/mixture.json"), "/no/such/mixture.json"),
    ]
    for call, fragment in cases:
        with pytest.raises(ValueError) as error:
            call()
        assert fragment in str(error.value) and "\n" not in str(error.value)


def test_logpdf_releases_the_gil():
    """Two threads evaluate logpdf at once: the second completes calls while the main thread's big
    call is in flight only if logpdf releases the GIL (cli_calls.calls_beside)."""
    mixture = wsd.fit_density(wsd.robot("ur10e"), method="agm-hom", order=4, depth=1)
    big = wsd.sample_workspace(wsd.robot("ur10e"), 1000000, seed=1)
    assert big.flags.f_contiguous  # taken as is: numpy's own conversion loops may release the GIL
    small = big[:2000]
    _, during = calls_beside(lambda: mixture.logpdf(big), lambda: mixture.logpdf(small))
    assert during > 0


def rows_without_timings(path):
    with open(path) as handle:
        rows = list(csv.DictReader(handle))
    return [{k: v for k, v in row.items() if "time" not in k and "seconds" not in k} for row in rows]


def test_run_writes_the_rows_of_the_cli(tmp_path):
    config = tmp_path / "experiment.yaml"
    config.write_text("kind: moments\nname: tiny\nrobots: [planar-2, ur10e]\norders: [2, 3]\n"
                      "backends: [exact, gauss-legendre:4, {name: monte-carlo, samples: 5000}]\nseed: 3\n")
    assert wsd.run(str(config), str(tmp_path / "python")) == 0
    result = cli("run", str(config), "--out", str(tmp_path / "cli"))
    assert result.returncode == 0, result.stderr
    rows = rows_without_timings(tmp_path / "python" / "rows.csv")
    assert len(rows) == 12 and all(row["status"] == "ok" for row in rows)
    assert rows == rows_without_timings(tmp_path / "cli" / "rows.csv")
    message = cli_error("run", str(tmp_path / "missing.yaml"), "--out", str(tmp_path / "cli2"))
    with pytest.raises(ValueError) as error:
        wsd.run(str(tmp_path / "missing.yaml"), str(tmp_path / "out2"))
    assert str(error.value) == message
    assert not (tmp_path / "out2").exists()


def test_logpdf_is_minus_infinity_far_out_and_nan_only_for_nan_points():
    mixture = wsd.fit_density(wsd.robot("planar-2"), "gaussian")
    points = np.array([[0.1, 0.2], [1e154, 0.0], [1e200, 1e200], [-1e300, 3.0], [np.inf, 0.0], [0.0, -np.inf],
                       [np.nan, 0.0], [1e20, 1e20]])
    values = mixture.logpdf(points)
    assert np.isfinite(values[0])
    assert np.all(values[1:6] == -np.inf), values
    assert np.isnan(values[6])
    # |x| = 1e20 is representable: the log density is finite or -inf, never NaN, and below the centre's.
    assert not np.isnan(values[7]) and values[7] < values[0]


def test_ctrl_c_interrupts_a_long_call_between_chunks():
    # A Monte Carlo moment call of 1e10 samples takes minutes; SIGINT after 0.5 s must stop it within a
    # chunk with KeyboardInterrupt (the child's timeout is only a net, not a timing assertion).
    script = (
        "import os, signal, threading, wsd\n"
        "threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()\n"
        "try:\n"
        "    wsd.moments(wsd.robot('ur10e'), 2, 'monte-carlo', samples=10**10)\n"
        "    print('finished')\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted')\n"
        "print(wsd.moments(wsd.robot('planar-2'), 1)['values'][0])\n")
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120,
                            env=dict(os.environ, WSD_THREADS="1"))
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == ["interrupted", "1.0"], result.stdout + result.stderr


def test_run_takes_the_results_folders_lock(tmp_path):
    import fcntl
    config = tmp_path / "sweep.yaml"
    config.write_text("kind: moments\nname: py\nrobots: [planar-2]\norders: [2]\nbackends: [exact]\n")
    out = tmp_path / "out"
    out.mkdir()
    descriptor = os.open(out, os.O_RDONLY | os.O_DIRECTORY)
    try:
        fcntl.flock(descriptor, fcntl.LOCK_EX)
        with pytest.raises(ValueError, match="in use by process %d" % os.getpid()):
            wsd.run(str(config), out=str(out))
    finally:
        os.close(descriptor)
    assert wsd.run(str(config), out=str(out)) == 0


def test_weighted_moments_equal_the_cli_and_the_total_weight_its_closed_form():
    # planar-3 (links of 1/3 m, ±180°): w = l1 l2 |sin q2|, so E[w] = l1 l2 · 2/π.
    m = wsd.moments(wsd.robot("planar-3"), 3, backend="monte-carlo", samples=200000, seed=5, weight="manipulability")
    exponents, values, errors = cli_moments("--robot", "planar-3", "--order", "3", "--backend", "monte-carlo",
                                            "--samples", "200000", "--seed", "5", "--weight", "manipulability")
    assert np.array_equal(m["exponents"], exponents) and np.array_equal(m["values"], values)
    assert np.array_equal(m["stderr"], errors)
    expected = (1 / 3) ** 2 * 2 / np.pi
    assert abs(m["total_weight"] - expected) < 5 * m["total_weight_stderr"], (m["total_weight"], expected)
    assert "weight" in cli_error("moments", "--robot", "planar-2", "--order", "2", "--backend", "monte-carlo",
                                 "--weight", "manipulability")


def test_weighted_maxent_records_the_solution_count_scale():
    density = wsd.fit_density(wsd.robot("planar-3"), method="maxent", order=4, weight="manipulability",
                              samples=200000)
    weight = json.loads(density.solver)["weight"]
    assert weight["name"] == "manipulability"
    assert abs(weight["solution_count_scale"] - (2 * np.pi) ** 3 * weight["total_weight"] / (2 * np.pi)) < 1e-9


def test_reach_map_equals_the_cli_files_and_queries(tmp_path):
    out = tmp_path / "map"
    result = cli("reach", "--robot", "planar-3", "--cell", "0.1", "--samples", "300000", "--seed", "3",
                 "--orientation-cells", "24", "--out", str(out))
    assert result.returncode == 0, result.stderr
    m = wsd.reach_map(wsd.robot("planar-3"), cell=0.1, samples=300000, seed=3, orientation_cells=24)
    assert m["N"].shape == m["S"].shape + (24,)
    assert np.allclose(m["N"].mean(axis=3), m["S"], rtol=1e-12, atol=0)
    with open(out / "positions.csv") as rows:
        for row in csv.DictReader(rows):
            i = int(np.floor((float(row["x"]) - m["lower"][0]) / m["cell"]))
            j = int(np.floor((float(row["y"]) - m["lower"][1]) / m["cell"]))
            assert float(row["S"]) == m["S"][i, j, 0] and int(row["samples"]) == m["hits"][i, j, 0]
    angle = np.radians(40)
    rotation = np.array([[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0], [0, 0, 1]])
    count, reachable = wsd.reach_query(str(out / "capability.h5"), np.array([0.4, 0.3, 0.0]), rotation)
    answer = cli("reach", "--map", str(out / "capability.h5"), "--position", "0.4,0.3", "--angle", "40")
    assert answer.returncode == 0, answer.stderr
    cli_count, cli_reachable = answer.stdout.splitlines()[1].split(",")
    assert float(cli_count) == count and cli_reachable == ("yes" if reachable else "no") and reachable
    with pytest.raises(ValueError, match="weight"):
        wsd.reach_map(wsd.robot("planar-2"), cell=0.1)
    with pytest.raises(ValueError, match="cell"):
        wsd.reach_map(wsd.robot("planar-3"), cell=0.0)


def test_weighted_em_keeps_the_weighted_sample_mean_and_records_its_scale(tmp_path):
    # Every M-step leaves the mixture's mean at the weighted mean of its samples (sum_i pi_i mu_i =
    # sum w x / sum w), and EM draws the samples the weighted Monte Carlo moments of the same seed do.
    robot = wsd.robot("ur10e")
    mixture = wsd.fit_density(robot, method="em", weight="manipulability", samples=20000, components=4, seed=3)
    mean = (mixture.weights[:, None] * mixture.means).sum(axis=0)
    m = wsd.moments(robot, 1, backend="monte-carlo", samples=20000, seed=3, weight="manipulability")
    assert np.allclose(mean, m["values"][1:4], rtol=0, atol=1e-9), (mean, m["values"][1:4])
    out = tmp_path / "em.json"
    result = cli("density", "--robot", "ur10e", "--method", "em", "--weight", "manipulability", "--samples", "20000",
                 "--components", "4", "--seed", "3", "--out", str(out))
    assert result.returncode == 0, result.stderr
    scale = json.loads(out.read_text())["meta"]["solution_count_scale"]
    assert abs(scale - (2 * np.pi) ** 6 * m["total_weight"] / (8 * np.pi ** 2)) < 1e-9 * scale
    assert "weight" in cli_error("density", "--robot", "planar-2", "--method", "em", "--weight", "manipulability")
