"""Results folders compared run by run under the column roles (roles.py, tools/gate/roles.json).

A results folder is a folder whose meta.json names its experiment `kind` (wsd run writes it), or a
folder holding such folders up to two levels down (results/accuracy/<name>/). Its tables are the
files its kind declares roles for (rows.csv; maps.csv and correlations.csv of dexterity-maps).
Every column of a table must have a role, else bad input. Rows are matched by `run_key` (else by
the parameter columns); both folders must hold the same experiments and runs, and the current one
every table of the baseline (a committed reference keeps only the tables its figures read).

Each result and contract value of each run is compared (roles.compare_result / compare_contract;
`status` with the reason of a failure). compare() returns every value that is not the same, as a
case {case, table, run, column, baseline, current, outcome, verdict}, and the counts: values the
same, values compared apart from status (none: the comparison is inconclusive), rows (runs) in
all and per table, runs that failed alike in both (expected failures) and runs unsupported in
both.
"""

import csv
import json
import os

import roles
from common import BadInput, load_json, open_input

VERDICT = {roles.WORSE_BY: "REGRESSION", roles.CHANGED: "REGRESSION", roles.BETTER_BY: "improvement"}


def experiment_folders(folder):
    """{relative folder: kind} of the results folders in folder (itself and up to two levels below)."""
    found = {}
    for root, dirs, files in os.walk(folder):
        depth = 0 if root == folder else os.path.relpath(root, folder).count(os.sep) + 1
        dirs.sort()
        if depth >= 2:
            dirs[:] = []
        relative = os.path.relpath(root, folder)
        if "meta.json" in files:
            meta = load_json(os.path.join(root, "meta.json"))
            if isinstance(meta, dict) and "kind" in meta:
                if not isinstance(meta["kind"], str):
                    raise BadInput("%s: key 'kind' is %s, expected a string" % (os.path.join(root, "meta.json"),
                                                                                 json.dumps(meta["kind"])[:40]))
                found[relative] = meta["kind"]
                continue
        if "rows.csv" in files:
            raise BadInput("%s: rows.csv without a meta.json naming its kind (not a folder of wsd run)" % root)
    return found


def is_results_folder(folder):
    try:
        return bool(experiment_folders(folder))
    except BadInput:
        return True  # a results folder, but a bad one: compare() says why


def read_table(path):
    """(header, rows as dicts) of a CSV table; every row must have the header's field count."""
    try:
        with open_input(path, newline="") as stream:
            reader = csv.reader(stream)
            header = next(reader, None)
            if not header:
                raise BadInput("%s: empty (no header line)" % path)
            if len(set(header)) != len(header):
                duplicate = [c for c in header if header.count(c) > 1][0]
                raise BadInput("%s: column '%s' appears twice in the header" % (path, duplicate))
            rows = []
            for line, fields in enumerate(reader, 2):
                if len(fields) != len(header):
                    raise BadInput("%s:%d: %d fields, the header has %d" % (path, line, len(fields), len(header)))
                rows.append(dict(zip(header, fields)))
            return header, rows
    except (OSError, UnicodeDecodeError, csv.Error) as error:
        raise BadInput("%s: cannot read as CSV (%s)" % (path, error))


def table_rules(path, header, rules, kind, roles_path):
    """{column: Rule} for every column of the header; bad input for a column without a role."""
    assigned = {}
    for column in header:
        rule = roles.role_of(column, rules)
        if rule is None:
            raise BadInput("%s: column '%s' has no role for kind '%s' in %s" % (path, column, kind, roles_path))
        assigned[column] = rule
    return assigned


def keyed(path, rows, key_columns):
    table = {}
    for row in rows:
        key = tuple(row[c] for c in key_columns)
        if key in table:
            raise BadInput("%s: two rows have the same run key %s" % (path, describe(key_columns, key)))
        table[key] = row
    return table


def describe(key_columns, key):
    if key_columns == ["run_key"]:
        return key[0]
    return ", ".join("%s=%s" % (c, v) for c, v in zip(key_columns, key) if v != "")


def load_folder(folder, role_tables):
    """{(relative folder, table): (path, header, rows, {column: Rule}, kind)} of a results folder."""
    tables = {}
    for relative, kind in experiment_folders(folder).items():
        place = os.path.normpath(os.path.join(folder, relative))
        declared = role_tables.tables(kind, os.path.join(place, "meta.json"))
        present = {t: os.path.join(place, t) for t in declared if os.path.lexists(os.path.join(place, t))}
        if not present:
            raise BadInput("%s: no table of kind '%s' (%s)" % (place, kind, ", ".join(sorted(declared))))
        headers = {}
        for table, path in present.items():
            headers[table] = read_table(path)
        overrides = roles.folder_overrides(place, {t: h for t, (h, _) in headers.items()})
        for table, (header, rows) in headers.items():
            rules = overrides.get(table, []) + declared[table]
            assigned = table_rules(present[table], header, rules, kind, role_tables.path)
            tables[(relative, table)] = (present[table], header, rows, assigned, kind)
    return tables


def check_reference(folder, role_tables=None):
    """Bad input unless folder is a well-formed results folder (every table readable, every column
    with a role, run keys distinct); returns its tables (load_folder)."""
    role_tables = role_tables or roles.Roles()
    tables = load_folder(folder, role_tables)
    if not tables:
        raise BadInput("%s: no meta.json naming an experiment kind (not a results folder of wsd run)" % folder)
    for path, header, rows, assigned, _ in tables.values():
        keyed(path, rows, key_columns(header, header, assigned))
    return tables


def key_columns(base_header, cur_header, assigned):
    if "run_key" in base_header and "run_key" in cur_header:
        return ["run_key"]
    return [c for c in base_header if assigned[c].role == "parameter" and c != "run_key"]


def compare_table(name, base, cur, pattern, counts):
    """The cases of one table (base and cur: load_folder entries); updates counts."""
    base_path, base_header, base_rows, assigned, _ = base
    cur_path, cur_header, cur_rows, cur_assigned, _ = cur
    keys = key_columns(base_header, cur_header, assigned)
    missing = [c for c in keys if c not in cur_header]
    if missing:
        raise BadInput("%s: key column '%s' is missing (present in %s)" % (cur_path, missing[0], base_path))
    base_table, cur_table = keyed(base_path, base_rows, keys), keyed(cur_path, cur_rows, keys)
    for one, other, where in ((base_table, cur_table, cur_path), (cur_table, base_table, base_path)):
        for key in one:
            if key not in other:
                raise BadInput("%s: no run %s (the folders hold different runs)" % (where, describe(keys, key)))
    compared = [c for c in base_header if assigned[c].role in ("result", "contract")]
    cases = []
    for column in [c for c in cur_header if cur_assigned[c].role in ("result", "contract") and c not in base_header]:
        cases.append(case_of(name, "", column, "(absent)", "(present)", roles.CHANGED))
    for column in [c for c in compared if c not in cur_header]:
        cases.append(case_of(name, "", column, "(present)", "(absent)", roles.CHANGED))
    compared = [c for c in compared if c in cur_header]
    for key, base_row in base_table.items():
        cur_row, run = cur_table[key], describe(keys, key)
        if pattern and not pattern.search("%s: %s" % (name, run)):
            continue
        counts["runs"] += 1
        counts["rows_by_table"][name] = counts["rows_by_table"].get(name, 0) + 1
        run_cases = compare_run(name, run, compared, assigned, base_row, cur_row, counts)
        if not run_cases and base_row.get("status", "ok") != "ok":
            counts["unsupported" if base_row["status"] == "unsupported" else "expected_failures"] += 1
        cases += run_cases
    return cases


def compare_run(name, run, compared, assigned, base_row, cur_row, counts):
    """The cases of one run: its status first (when it changed, nothing else of the run)."""
    status = assigned.get("status")
    if status is not None and "status" in compared:
        outcome = roles.compare_contract(status, base_row["status"], cur_row["status"])
        detail = status.options.get("reason")
        if outcome == roles.SAME and base_row["status"] != "ok" and detail:
            if roles.reason(base_row.get(detail)) != roles.reason(cur_row.get(detail)):
                return [case_of(name, run, detail, roles.reason(base_row.get(detail)),
                                roles.reason(cur_row.get(detail)), roles.CHANGED)]
        if outcome != roles.SAME:
            case = case_of(name, run, "status", base_row["status"], cur_row["status"], outcome)
            case["error"] = cur_row.get(detail or "error", "")
            return [case]
        counts["same"] += 1
    cases = []
    for column in compared:
        if column == "status":
            continue
        rule = assigned[column]
        if rule.role == "result":
            outcome = roles.compare_result(rule, base_row[column], cur_row[column])
        else:
            outcome = roles.compare_contract(rule, base_row[column], cur_row[column])
        if base_row[column] == "" and cur_row[column] == "":
            continue
        counts["compared"] += 1
        if outcome == roles.SAME:
            counts["same"] += 1
        else:
            cases.append(case_of(name, run, column, base_row[column], cur_row[column], outcome, rule))
    return cases


def case_of(name, run, column, base_text, cur_text, outcome, rule=None):
    b, c = roles.number(base_text), roles.number(cur_text)
    case = {"case": "%s: %s %s" % (name, run, column) if run else "%s: column %s" % (name, column),
            "table": name, "run": run, "column": column, "unit": "", "p_value": None,
            "baseline": b if b is not None else base_text, "current": c if c is not None else cur_text,
            "change": None, "outcome": outcome, "verdict": VERDICT[outcome]}
    if rule is not None and rule.role == "result" and b not in (None, 0) and c is not None:
        case["change"] = (c - b) / abs(b)  # a contract's change is no percentage
    if rule is not None:
        case["role"] = rule.role
        if rule.role == "result":
            case["tolerance"] = rule.options
    return case


def compare(baseline, current, threshold, pattern, role_tables=None):
    """(cases that are not the same, counts) of two results folders; threshold (percent, or None)
    replaces every relative tolerance."""
    role_tables = role_tables or roles.Roles()
    base, cur = load_folder(baseline, role_tables), load_folder(current, role_tables)
    if not base:
        raise BadInput("%s: no meta.json naming an experiment kind (not a results folder of wsd run)" % baseline)
    for relative, table in base:
        if (relative, table) not in cur:
            raise BadInput("%s: no %s (the folders hold different experiments or tables)"
                           % (current, os.path.normpath(os.path.join(relative, table))))
    for relative in {r for r, _ in cur} - {r for r, _ in base}:
        raise BadInput("%s: no experiment %s (the folders hold different experiments)" % (baseline, relative))
    for key in base:
        if base[key][4] != cur[key][4]:
            raise BadInput("%s is kind '%s' but %s is kind '%s'"
                           % (base[key][0], base[key][4], cur[key][0], cur[key][4]))
    if threshold is not None:
        for entry in base.values():
            for rule in entry[3].values():
                if rule.role == "result":
                    rule.options = dict(rule.options, relative=threshold / 100.0)
    counts = {"same": 0, "compared": 0, "runs": 0, "expected_failures": 0, "unsupported": 0, "rows_by_table": {}}
    cases = []
    for relative, table in sorted(base):
        name = os.path.normpath(os.path.join(relative, table))
        cases += compare_table(name, base[(relative, table)], cur[(relative, table)], pattern, counts)
    return cases, counts
