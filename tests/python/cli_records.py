"""What the module returns, computed independently from the `wsd` command's files: the CSV parsed
with csv and float, a max-entropy density file's formula in numpy (shared by the tests of this
folder and check_worked_example.py).
"""
import csv
import json
import os

import numpy as np

# Columns that hold wall-clock times (and the memory the run grew by): they differ between any two runs.
CLOCK_COLUMNS = {"planning_time_s", "setup_time_s", "first_solution_time_s", "memory_mb", "anytime"}


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def expected_value(text):
    """A rows.csv field as the module types it, from its text: None, int, float or str."""
    if text == "":
        return None
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        return text


def check_records_equal_cli_folder(records, folder):
    """Every record equals its row of the CLI's rows.csv (but the clock columns) and its path file."""
    header, rows = read_csv(os.path.join(folder, "rows.csv"))
    assert len(records) == len(rows) > 0
    summary = json.load(open(os.path.join(folder, "summary.json")))
    several_planners = len(summary["planners"]) > 1
    paths = 0
    for record, row in zip(records, rows):
        assert list(record)[:len(header)] == header and list(record)[len(header):] == ["joints", "points"]
        fields = dict(zip(header, row))
        for column in header:
            if column not in CLOCK_COLUMNS:
                assert record[column] == expected_value(fields[column]), column  # bit for bit: floats from text
        planner = "_" + fields["planner"].split()[0] if several_planners else ""  # planners of distinct names
        path = os.path.join(folder, "path_%s%s_%s.csv" % (fields["objective"], planner, fields["seed"]))
        if not os.path.exists(path):
            assert record["joints"] is None and record["points"] is None and fields["status"] != "ok"
            continue
        path_header, nodes = read_csv(path)
        nodes = np.array([[float(v) for v in node] for node in nodes])
        q = [path_header.index("q%d" % i) for i in range(1, 7)]
        assert np.array_equal(record["joints"], nodes[:, q])
        assert np.array_equal(record["points"], nodes[:, :3])
        assert record["points"].shape == (len(nodes), 3) and len(nodes) >= 2
        paths += 1
    assert paths >= 1 and records[0]["status"] == "ok" and records[0]["reached"] == 1


def maxent_formula(document, points):
    """log p from the file's fields alone: sum_k c_k z^k - log_normalizer inside the support, -inf outside."""
    z = (points - np.array(document["center"])) @ np.array(document["transform"]).T
    terms = np.ones((len(points), len(document["exponents"])))
    for k, exponent in enumerate(document["exponents"]):
        for axis, power in enumerate(exponent):
            terms[:, k] *= z[:, axis] ** power
    log_p = terms @ np.array(document["coefficients"]) - document["log_normalizer"]
    lower, upper = np.array(document["support"]["lower"]), np.array(document["support"]["upper"])
    inside = np.all((points >= lower) & (points <= upper), axis=1)
    return np.where(inside, log_p, -np.inf)
