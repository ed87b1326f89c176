"""The accuracy gate: compares the rows.csv files of two results folders run by run.

A folder holds rows.csv itself or in subfolders (matched by relative path). Rows are matched by
their `run_key` column when both files have one, else by the parameter columns (every column
that is neither compared, ignored, `status` nor `error`). A run regresses when its status goes
from ok to anything else, or when a compared column moves in its worse direction by more than
its tolerance: |current - baseline| > max(absolute, relative * |baseline|). The tolerances per
column (regular expressions over column names) are DEFAULTS below, overridden by a
tolerances.json beside the baseline's rows.csv ({"columns": {REGEX: {"worse": "higher"|"lower",
"relative": R, "absolute": A}}, "ignore": [REGEX…], "key": [COLUMN…]} — "key" names the
parameter columns when there is no run_key); --threshold PCT sets every relative tolerance.
"""

import csv
import math
import os
import re

from common import BadInput, load_json, open_input

DEFAULTS = {
    r"err_[0-9]+": {"worse": "higher", "relative": 0.5, "absolute": 1e-9},
    r"log_likelihood": {"worse": "lower", "relative": 0.0, "absolute": 0.01},
    r"hellinger|total_variation|kl|ise": {"worse": "higher", "relative": 0.25, "absolute": 1e-3},
}
IGNORED = [r"run", r".*time.*", r".*seconds.*", r"evaluations", r"iterations", r"converged", r"termination",
           r"initial_residual", r"final_residual", r"max_abs_z"]


def rows_files(folder):
    """Relative paths of the rows.csv files in folder (itself and up to two levels below)."""
    found = []
    for root, dirs, files in os.walk(folder):
        depth = os.path.relpath(root, folder).count(os.sep) + (root != folder)
        if depth > 2:
            dirs[:] = []
            continue
        dirs.sort()
        if "rows.csv" in files:
            found.append(os.path.relpath(os.path.join(root, "rows.csv"), folder))
    return found


def is_results_folder(folder):
    return bool(rows_files(folder))


def tolerances(folder, threshold):
    spec = {"columns": dict(DEFAULTS), "ignore": list(IGNORED), "key": []}
    path = os.path.join(folder, "tolerances.json")
    if os.path.lexists(path):
        extra = load_json(path)
        if not isinstance(extra, dict):
            raise BadInput("%s: expected an object with 'columns', 'ignore' and 'key'" % path)
        unknown = sorted(set(extra) - {"columns", "ignore", "key"})
        if unknown:
            raise BadInput("%s: unknown key '%s' (valid: columns, ignore, key)" % (path, unknown[0]))
        columns = extra.get("columns", {})
        if not isinstance(columns, dict):
            raise BadInput("%s: columns must be an object {REGEX: {worse, relative, absolute}}" % path)
        for pattern, rule in columns.items():
            where = "%s: columns.%s" % (path, pattern)
            regex(pattern, where)
            if not isinstance(rule, dict) or rule.get("worse") not in ("higher", "lower"):
                raise BadInput("%s.worse must be 'higher' or 'lower'" % where)
            unknown = sorted(set(rule) - {"worse", "relative", "absolute"})
            if unknown:
                raise BadInput("%s: unknown key '%s' (valid: worse, relative, absolute)" % (where, unknown[0]))
            spec["columns"][pattern] = {"worse": rule["worse"],
                                        "relative": tolerance(rule.get("relative", 0.0), where + ".relative"),
                                        "absolute": tolerance(rule.get("absolute", 0.0), where + ".absolute")}
        for name in ("ignore", "key"):
            values = extra.get(name, [])
            if not isinstance(values, list) or not all(isinstance(v, str) for v in values):
                raise BadInput("%s: %s must be a list of strings" % (path, name))
            if name == "ignore":
                for index, value in enumerate(values):
                    regex(value, "%s: ignore[%d]" % (path, index))
        spec["ignore"] += list(extra.get("ignore", []))
        spec["key"] = list(extra.get("key", []))
    if threshold is not None:
        for rule in spec["columns"].values():
            rule["relative"] = threshold / 100.0
    return spec


def regex(pattern, where):
    try:
        re.compile(pattern)
    except re.error as error:
        raise BadInput("%s: %r is not a regular expression (%s)" % (where, pattern[:40], error))


def tolerance(value, where):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
        raise BadInput("%s: %s is not a finite number >= 0" % (where, json_text(value)))
    return float(value)


def json_text(value):
    text = repr(value)
    return text if len(text) <= 40 else text[:40] + "..."


def rule_for(column, spec):
    for pattern, rule in spec["columns"].items():
        if re.fullmatch(pattern, column):
            return rule
    return None


def read_rows(path):
    try:
        with open_input(path, newline="") as stream:
            reader = csv.DictReader(stream)
            rows = list(reader)
            return reader.fieldnames or [], rows
    except (OSError, UnicodeDecodeError, csv.Error) as error:
        raise BadInput("%s: cannot read as CSV (%s)" % (path, error))


def number(text):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return None if math.isnan(value) else value


def keyed(path, columns, rows, key_columns):
    table = {}
    for row in rows:
        key = tuple(row.get(c, "") for c in key_columns)
        if key in table:
            raise BadInput("%s: two rows have the same run key %s" % (path, describe(key_columns, key)))
        table[key] = row
    return table


def describe(key_columns, key):
    return ", ".join("%s=%s" % (c, v) for c, v in zip(key_columns, key) if v != "")


def compare_file(relative, baseline, current, threshold, pattern):
    base_path, cur_path = os.path.join(baseline, relative), os.path.join(current, relative)
    spec = tolerances(os.path.dirname(base_path), threshold)
    base_columns, base_rows = read_rows(base_path)
    cur_columns, cur_rows = read_rows(cur_path)
    compared = [c for c in base_columns if rule_for(c, spec)]
    missing = [c for c in compared + ["status"] if c not in cur_columns]
    if missing:
        raise BadInput("%s: column '%s' is missing (present in %s)" % (cur_path, missing[0], base_path))
    if "run_key" in base_columns and "run_key" in cur_columns:
        key_columns = ["run_key"]
    elif spec["key"]:
        key_columns = spec["key"]
        absent = [c for c in key_columns if c not in base_columns or c not in cur_columns]
        if absent:
            raise BadInput("%s: key column '%s' (tolerances.json) is missing" % (base_path, absent[0]))
    else:
        ignored = set(compared) | {"status", "error", "run_key"}
        key_columns = [c for c in base_columns if c not in ignored
                       and not any(re.fullmatch(p, c) for p in spec["ignore"])]
    base_table = keyed(base_path, base_columns, base_rows, key_columns)
    cur_table = keyed(cur_path, cur_columns, cur_rows, key_columns)
    for one, other, where in ((base_table, cur_table, cur_path), (cur_table, base_table, base_path)):
        for key in one:
            if key not in other:
                raise BadInput("%s: no run %s (the folders hold different runs)" % (where, describe(key_columns, key)))
    cases = []
    for key, base_row in base_table.items():
        cur_row = cur_table[key]
        name = "%s: %s" % (os.path.dirname(relative) or ".", describe(key_columns, key))
        if pattern and not pattern.search(name):
            continue
        base_status, cur_status = base_row.get("status", "ok"), cur_row.get("status", "ok")
        if base_status == "ok" and cur_status != "ok":
            cases.append({"case": name + " status", "baseline": base_status, "current": cur_status, "unit": "",
                          "change": None, "p_value": None, "verdict": "REGRESSION",
                          "error": cur_row.get("error", "")})
            continue
        if base_status != "ok":
            verdict = "improvement" if cur_status == "ok" else "ok"
            cases.append({"case": name + " status", "baseline": base_status, "current": cur_status, "unit": "",
                          "change": None, "p_value": None, "verdict": verdict})
            continue
        for column in compared:
            cases.append(compare_value(name, column, rule_for(column, spec), base_row[column], cur_row[column]))
    return [c for c in cases if c is not None]


def compare_value(name, column, rule, base_text, cur_text):
    b, c = number(base_text), number(cur_text)
    if b is None:
        return None
    case = {"case": "%s %s" % (name, column), "baseline": b, "current": c, "unit": "", "p_value": None,
            "tolerance": rule}
    if c is None:
        case.update(change=None, verdict="REGRESSION")
        return case
    case["change"] = (c - b) / abs(b) if b != 0 else None
    allowed = max(rule["absolute"], rule["relative"] * abs(b))
    worse = c - b if rule["worse"] == "higher" else b - c
    case["verdict"] = "REGRESSION" if worse > allowed else "improvement" if -worse > allowed else "ok"
    return case


def compare(baseline, current, threshold, pattern):
    base_files, cur_files = rows_files(baseline), rows_files(current)
    for one, other, where in ((base_files, cur_files, current), (cur_files, base_files, baseline)):
        for relative in one:
            if relative not in other:
                raise BadInput("%s: no %s (the folders hold different experiments)" % (where, relative))
    cases = []
    for relative in base_files:
        cases += compare_file(relative, baseline, current, threshold, pattern)
    return cases
