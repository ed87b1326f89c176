"""wsd.plan, wsd.dexterity_map, wsd.read_results and robots by name, against the `wsd` command's own
files for the same inputs (parsed here with csv and float, independently of the module).

Run by ctest with PYTHONPATH at the built module, WSD_BINARY the `wsd` command and WSD_SOURCE_DIR.
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile

import numpy as np
import pytest
import yaml

import wsd
from cli_calls import PANDA, SOURCE, UR10E_URDF, calls_beside, cli, cli_error
from cli_records import check_records_equal_cli_folder, expected_value, read_csv

PASS = os.path.join(SOURCE, "experiments", "pass_ur10e", "experiment.yaml")
REFERENCE = os.path.join(SOURCE, "results", "density_accuracy", "reference")


def pass_config(**changes):
    """experiments/pass_ur10e as a dict: one seed and one objective (j1) unless changed."""
    with open(PASS) as f:
        config = yaml.safe_load(f)
    config.update(seeds=[1], objectives=[{"name": "j1"}])
    config.update(changes)
    return config


def write_yaml(path, config):
    path.write_text(json.dumps(config))  # JSON is YAML: the same document for the CLI
    return str(path)


# --- robots by name -------------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["planar-3", PANDA, pathlib.Path(UR10E_URDF)])
def test_every_robot_argument_takes_what_robot_takes(name):
    robot = wsd.robot(name)
    assert np.array_equal(wsd.moments(name, 3)["values"], wsd.moments(robot, 3)["values"])
    assert np.array_equal(wsd.sample_workspace(name, 500, seed=3), wsd.sample_workspace(robot, 500, seed=3))
    by_name = wsd.fit_density(name, method="gaussian")
    assert np.array_equal(by_name.covariances, wsd.fit_density(robot, method="gaussian").covariances)
    small = dict(cell=0.25, samples=20000, orientation_cells=0)
    assert np.array_equal(wsd.reach_map(name, **small)["S"], wsd.reach_map(robot, **small)["S"])


def test_a_robot_name_of_no_accepted_form_raises_the_cli_message():
    expected = cli_error("moments", "--robot", "no-such-arm", "--order", "2")
    assert expected.startswith("command line: --robot = no-such-arm: ")
    for call in (lambda: wsd.moments("no-such-arm", 2), lambda: wsd.sample_workspace("no-such-arm", 5),
                 lambda: wsd.fit_density("no-such-arm"), lambda: wsd.dexterity_map("no-such-arm")):
        with pytest.raises(ValueError) as error:
            call()
        function = str(error.value).split(":")[0]
        assert str(error.value) == expected.replace("command line: --robot", function + ": robot")
    with pytest.raises(TypeError, match="wsd.moments: robot = 42: expected a wsd.Robot"):
        wsd.moments(42, 2)


# --- wsd.plan ---------------------------------------------------------------------------------------

def test_plan_of_pass_ur10e_equals_wsd_plan_bit_for_bit(tmp_path):
    config = pass_config()
    cli_out = tmp_path / "cli"
    result = cli("plan", "--config", write_yaml(tmp_path / "pass.yaml", config), "--out", str(cli_out))
    assert result.returncode == 0, result.stderr
    records = wsd.plan(config)
    check_records_equal_cli_folder(records, cli_out)
    assert records[0]["objective"] == "j1" and records[0]["seed"] == 1 and isinstance(records[0]["J1"], float)


def test_plan_names_only_a_folder_that_stays(tmp_path, capfd):
    """out=None plans into a temporary folder removed on return: no "wrote …" line names it."""
    config = pass_config(budget={"iterations": 200})
    wsd.plan(config)
    assert "wrote " not in capfd.readouterr().err
    wsd.plan(config, out=tmp_path / "kept")
    assert "wrote %s" % (tmp_path / "kept" / "rows.csv") in capfd.readouterr().err


def test_plan_takes_a_path_yaml_text_and_out_and_leaves_no_temporary_folder(tmp_path):
    config = pass_config(objectives=[{"name": "j2", "gamma": 0.3}], planners=["rrt-star", "informed-rrt-star"],
                         budget={"iterations": 1500})
    path = write_yaml(tmp_path / "small.yaml", config)
    cli_out = tmp_path / "cli"
    assert cli("plan", "--config", path, "--out", str(cli_out)).returncode == 0
    before = set(pathlib.Path(tempfile.gettempdir()).glob("wsd-plan-*"))
    for given in (pathlib.Path(path), path, open(path).read()):
        check_records_equal_cli_folder(wsd.plan(given), cli_out)
    assert set(pathlib.Path(tempfile.gettempdir()).glob("wsd-plan-*")) <= before
    out = tmp_path / "py"
    records = wsd.plan(config, out=out)
    check_records_equal_cli_folder(records, out)  # the folder as `wsd plan --out` writes it
    assert sorted(os.listdir(out)) == sorted(os.listdir(cli_out))
    table = wsd.read_results(out)
    assert list(table["J2"]) == [r["J2"] for r in records] and table.attrs["meta"]["kind"] == "plan"
    assert table.attrs["meta"]["config_hash"] == json.load(open(cli_out / "meta.json"))["config_hash"]


def test_plan_without_artifacts_has_its_rows_and_no_path_arrays(tmp_path):
    config = pass_config(artifacts=False, budget={"iterations": 800}, seeds=[3, 4])
    cli_out = tmp_path / "cli"
    assert cli("plan", "--config", write_yaml(tmp_path / "bare.yaml", config), "--out", str(cli_out)).returncode == 0
    assert sorted(os.listdir(cli_out)) == [".wsd-owned", "meta.json", "rows.csv"]
    header, rows = read_csv(cli_out / "rows.csv")
    records = wsd.plan(config)
    assert [r["seed"] for r in records] == [3, 4]
    for record, row in zip(records, rows):
        assert record["joints"] is None and record["points"] is None
        assert [record[c] for c in ("J1", "J2", "cost", "status")] == [
            expected_value(row[header.index(c)]) for c in ("J1", "J2", "cost", "status")]


@pytest.mark.parametrize("change,key", [
    ({"budgett": {"iterations": 10}}, "budgett"),
    ({"budget": {"iterations": [1, 2]}}, "budget.iterations"),
    ({"objectives": [{"name": "j2", "gamma": "high"}]}, "objectives[0].gamma"),
])
def test_plan_config_errors_are_the_cli_messages_and_write_nothing(tmp_path, change, key):
    config = pass_config(**change)
    path = write_yaml(tmp_path / "bad.yaml", config)
    expected = cli_error("plan", "--config", path, "--out", str(tmp_path / "cli"))
    assert expected.startswith(path + ": " + key), expected
    out = tmp_path / "py"
    with pytest.raises(ValueError) as error:
        wsd.plan(config, out=out)
    assert str(error.value) == expected.replace(path, "wsd.plan", 1)
    with pytest.raises(ValueError) as error:
        wsd.plan(path, out=out)
    assert str(error.value) == expected
    assert not out.exists() and not (tmp_path / "cli").exists()


def test_plan_refuses_an_out_that_is_a_file_or_a_symlink(tmp_path):
    config = pass_config(budget={"iterations": 10})
    path = write_yaml(tmp_path / "pass.yaml", config)
    afile = tmp_path / "afile"
    afile.write_text("keep\n")
    target = tmp_path / "target"
    target.mkdir()
    link = tmp_path / "link"
    link.symlink_to(target)
    for out in (afile, link):
        expected = cli_error("plan", "--config", path, "--out", str(out))
        assert ": --out" in expected
        with pytest.raises(ValueError) as error:
            wsd.plan(config, out=out)
        assert str(error.value) == expected.replace(": --out", ": out", 1)
    assert afile.read_text() == "keep\n" and os.listdir(target) == []
    with pytest.raises(ValueError, match="wsd.plan: kind = moments: wsd plan runs `kind: plan` files"):
        wsd.plan({"kind": "moments"})
    with pytest.raises(TypeError, match="wsd.plan: config = 7"):
        wsd.plan(7)
    with pytest.raises(ValueError, match=r"^wsd.plan: sweep = .*: wsd.plan runs one plan config"):
        wsd.plan(dict(config, sweep={"seeds": [[1], [2]]}))


def test_plan_releases_the_gil():
    """As test_wsd.py's logpdf test: under a huge switch interval the second thread counts while the
    main thread's plan is in flight only if the plan releases the GIL; held, the count is 0."""
    config = pass_config()
    records, during = calls_beside(lambda: wsd.plan(config))
    assert during > 0 and records[0]["status"] == "ok"


def test_ctrl_c_stops_a_plan_between_iterations():
    # 10^7 iterations take far longer than the child's timeout; SIGINT after the fit must stop it.
    # One solve() call (record_every = iterations): the planner's own termination condition must see it.
    config = pass_config(density={"method": "uniform"},
                         budget={"iterations": 300000, "record_every": 300000, "time_s": 600})
    script = (
        "import glob, json, os, signal, sys, tempfile, threading, time, wsd\n"
        "before = set(glob.glob(os.path.join(tempfile.gettempdir(), 'wsd-plan-*')))\n"
        "threading.Timer(3.0, lambda: os.kill(os.getpid(), signal.SIGINT)).start()\n"
        "start = time.time()\n"
        "try:\n"
        "    wsd.plan(json.loads(sys.argv[1]))\n"
        "    print('finished')\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted', time.time() - start < 60)\n"
        "print(set(glob.glob(os.path.join(tempfile.gettempdir(), 'wsd-plan-*'))) <= before)\n")
    result = subprocess.run([sys.executable, "-c", script, json.dumps(config)], capture_output=True, text=True,
                            timeout=300)
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == ["interrupted", "True", "True"], result.stdout + result.stderr


# --- wsd.dexterity_map ------------------------------------------------------------------------------

def test_dexterity_map_equals_the_maps_of_the_kind(tmp_path):
    measures = ["density", "reachability", "manipulability", "inverse_condition"]
    density = {"method": "agm-hom", "order": 2, "depth": 1}
    config = {"kind": "dexterity-maps", "name": "py", "robot": "ur10e", "density": density,
              "task": {"plane_z": 0.4452, "start_joints_deg": [0, 0, -15, -75, 90, 225], "joint_limits_deg": 360},
              "grid": {"step": 0.12, "half_width": 1.44}, "orientations": 24, "measures": measures}
    out = tmp_path / "maps"
    result = cli("run", write_yaml(tmp_path / "maps.yaml", config), "--out", str(out))
    assert result.returncode == 0, result.stderr
    header, rows = read_csv(out / "maps.csv")
    table = {name: np.array([float(row[k]) for row in rows]) for k, name in enumerate(header)}
    maps = wsd.dexterity_map("ur10e", plane_z=0.4452, step=0.12, half_width=1.44, orientations=24, density=density)
    n = len(maps["x"])
    assert n == 25 and maps["reachability"].shape == (n, n) and maps["plane_z"] == 0.4452
    assert np.array_equal(np.tile(maps["x"], n), table["x"]) and np.array_equal(np.repeat(maps["y"], n), table["y"])
    for name in measures:
        assert np.array_equal(maps[name].ravel(), table[name]), name
    assert set(maps) == {"x", "y", "plane_z", "branches", *measures}
    assert maps["branches"].max() >= 1 and np.all(maps["branches"] == np.round(maps["branches"]))
    default_plane = wsd.dexterity_map(wsd.robot("ur10e"), step=0.12, half_width=1.44, orientations=24,
                                      density=density, measures=["reachability"])
    assert abs(default_plane["plane_z"] - 0.4452) < 1e-3  # the PASS start's flange height
    with pytest.raises(ValueError, match=r"^wsd.dexterity_map: task.plane_z = 0.9: the start's flange is at z = "):
        wsd.dexterity_map("ur10e", plane_z=0.9)
    with pytest.raises(ValueError, match=r"^wsd.dexterity_map: grid.step = -0.1: must be positive"):
        wsd.dexterity_map("ur10e", step=-0.1)
    with pytest.raises(ValueError, match=r"^wsd.dexterity_map: robot = planar-3: dexterity maps need a UR-family"):
        wsd.dexterity_map("planar-3")


# --- wsd.read_results -------------------------------------------------------------------------------

def check_reference_table(columns, attrs):
    header, rows = read_csv(os.path.join(REFERENCE, "rows.csv"))
    assert list(columns) == header and len(rows) == 252
    for k, name in enumerate(header):
        texts = [row[k] for row in rows]
        values = [expected_value(t) for t in texts]
        column = np.asarray(columns[name])
        if all(isinstance(v, int) for v in values):
            assert column.dtype == np.int64 and list(column) == values, name
        elif all(v is None or isinstance(v, (int, float)) for v in values):
            expected = np.array([np.nan if v is None else v for v in values], dtype=float)
            assert column.dtype == np.float64 and np.array_equal(column, expected, equal_nan=True), name
        else:
            assert list(column) == texts, name
    assert attrs["meta"] == json.load(open(os.path.join(REFERENCE, "meta.json")))
    roles = attrs["roles"]
    assert list(roles) == header
    assert (roles["method"], roles["hellinger"], roles["time_s"], roles["status"], roles["run"]) == (
        "parameter", "result", "timing", "contract", "informational")


def test_read_results_of_the_density_reference_has_its_252_rows_typed_and_with_roles():
    table = wsd.read_results(REFERENCE)
    assert len(table["run"]) == 252
    try:
        import pandas
        assert isinstance(table, pandas.DataFrame)
    except ImportError:
        assert isinstance(table, wsd.Columns)
    check_reference_table({name: table[name] for name in table}, table.attrs)
    assert table["run"].dtype == np.int64 and table["hellinger"].dtype == np.float64
    assert table["order"].dtype == np.float64  # blank for the methods without an order: NaN there


def test_read_results_without_pandas_is_a_dict_of_numpy_arrays():
    script = ("import sys, json, numpy as np\nsys.modules['pandas'] = None\nimport wsd\n"
              "t = wsd.read_results(sys.argv[1])\n"
              "print(json.dumps([type(t).__name__, isinstance(t, dict), len(t['run']), str(t['hellinger'].dtype),"
              " t.attrs['roles']['hellinger'], t.attrs['meta']['kind']]))\n")
    result = subprocess.run([sys.executable, "-c", script, REFERENCE], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout) == ["Columns", True, 252, "float64", "result", "density"]


def test_read_results_refuses_what_is_not_a_results_folder(tmp_path):
    for folder in (tmp_path, tmp_path / "missing", pathlib.Path(PASS)):
        with pytest.raises(ValueError) as error:
            wsd.read_results(folder)
        assert str(error.value) == "wsd.read_results: folder = %s: not a wsd results folder (one holds meta.json " \
                                   "and rows.csv, as `wsd run` writes them)" % folder
    (tmp_path / "meta.json").write_bytes(open(os.path.join(REFERENCE, "meta.json"), "rb").read())
    (tmp_path / "rows.csv").write_text("a,b\n1,2\n")
    with pytest.raises(ValueError, match="rows.csv: header: not the rows.csv of a wsd results folder"):
        wsd.read_results(tmp_path)
    (tmp_path / "meta.json").write_text(json.dumps({"kind": "moments"}))
    with pytest.raises(ValueError, match=r"meta.json: config_hash: missing; not a wsd results folder"):
        wsd.read_results(tmp_path)


def test_a_folders_own_roles_come_first(tmp_path):
    folder = tmp_path / "copy"
    folder.mkdir()
    for name in ("meta.json", "rows.csv"):
        (folder / name).write_bytes(open(os.path.join(REFERENCE, name), "rb").read())
    (folder / "roles.json").write_text(json.dumps({"rows.csv": {"timing": ["hellinger"]}}))
    roles = wsd.read_results(folder).attrs["roles"]
    assert roles["hellinger"] == "timing" and roles["kl"] == "result"


# --- documentation ----------------------------------------------------------------------------------

def test_every_function_and_type_has_a_docstring_with_an_example():
    for name in dir(wsd):
        if name.startswith("_"):
            continue
        item = getattr(wsd, name)
        doc = item.__doc__ or ""
        assert len(doc) > 40, name
        if callable(item):
            assert "Example" in doc, name
        if isinstance(item, type):
            for member in vars(item):
                if not member.startswith("_") or member == "__len__":
                    assert (getattr(item, member).__doc__ or "").strip(), name + "." + member
