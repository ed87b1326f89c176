"""Reading a bench run of scripts/bench.sh (docs/gate.md, "What a run folder holds"): its meta.json
and its Google Benchmark JSON files, in time or instruction mode.
"""

import json
import math
import os
import re

from common import BadInput, load_json

CALIBRATION_PREFIX = "BM_Calibration"
CALIBRATION_KERNEL = "BM_CalibrationThroughput"
SUITE_FILE = re.compile(r"^(wsd_[A-Za-z0-9_]+?)(?:\.session-([1-9][0-9]*))?(?:\.case-[0-9]+)?\.json$")
UNITS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def load_run(folder):
    """(meta, cases, calibrations, processes) of a bench run.

    Instruction mode: cases = {case: [counts]}, calibrations = processes = None. Time mode: cases
    = {case: {session: [seconds]}}, calibrations = {case: {session: fastest seconds of
    BM_CalibrationThroughput in the process that ran the case}} and processes = [{kernel: fastest
    seconds}], one per suite process (file). The processes of a paired run need no calibration.
    """
    if not os.path.isdir(folder):
        raise BadInput("%s: no such folder" % folder)
    meta_path = os.path.join(folder, "meta.json")
    if not os.path.lexists(meta_path):
        raise BadInput("%s: no meta.json and no rows.csv (not a bench run or a results folder)" % folder)
    meta = load_json(meta_path)
    mode = meta.get("mode") if isinstance(meta, dict) else None
    if mode not in ("time", "instructions"):
        raise BadInput("%s: key 'mode' is %r, expected 'time' or 'instructions'" % (meta_path, mode))
    names = sorted(f for f in os.listdir(folder) if SUITE_FILE.match(f) or f == "workloads.json")
    if not names:
        raise BadInput("%s: no benchmark JSON files (wsd_*.json or workloads.json)" % folder)
    cases, calibrations, processes = {}, {}, []
    for name in names:
        path = os.path.join(folder, name)
        match = SUITE_FILE.match(name)
        suite, session = (match.group(1), int(match.group(2) or 1)) if match else ("workloads", 1)
        kernels, timed = {}, {}
        for case, value in read_rows(path, suite, mode):
            if mode == "instructions":
                cases.setdefault(case, []).append(value)
            elif case.startswith(suite + "/" + CALIBRATION_PREFIX):
                kernels.setdefault(case.split("/", 1)[1], []).append(value)
            else:
                timed.setdefault(case, []).append(value)
        if mode == "time":
            if CALIBRATION_KERNEL not in kernels and not isinstance(meta.get("pairing"), dict):
                raise BadInput("%s: no %s rows (every suite process of a time-mode run calibrates itself; "
                               "record the run with this tree's scripts/bench.sh)" % (path, CALIBRATION_KERNEL))
            processes.append({kernel: min(v) for kernel, v in kernels.items()})
            for case, values in timed.items():
                if session in cases.get(case, {}):
                    raise BadInput("%s: case '%s' appears twice in session %d" % (path, case, session))
                cases.setdefault(case, {})[session] = values
                if CALIBRATION_KERNEL in kernels:
                    calibrations.setdefault(case, {})[session] = processes[-1][CALIBRATION_KERNEL]
    if mode == "instructions":
        return meta, cases, None, None
    return meta, cases, calibrations, processes


def read_rows(path, suite, mode):
    """(case, value) of every iteration row of one Google Benchmark JSON: seconds or counts."""
    data = load_json(path)
    rows = data.get("benchmarks") if isinstance(data, dict) else None
    if not isinstance(rows, list):
        raise BadInput("%s: key 'benchmarks' missing or not a list" % path)
    for row in rows:
        if not isinstance(row, dict) or row.get("run_type", "iteration") != "iteration":
            continue
        try:
            case = "%s/%s" % (suite, row.get("run_name", row["name"]))
            if mode == "instructions":
                value = float(row["instructions"])
            else:
                if row.get("error_occurred"):
                    raise BadInput("%s: case '%s' reported an error: %s" % (path, case, row.get("error_message", "")))
                value = float(row["cpu_time"]) * UNITS[row["time_unit"]]
        except (KeyError, TypeError, ValueError):
            raise BadInput("%s: a row lacks name, cpu_time/time_unit or instructions: %s" % (path, json.dumps(row)[:120]))
        if not value > 0 or math.isinf(value):
            raise BadInput("%s: case '%s' has a non-positive or non-finite value %r" % (path, case, value))
        yield case, value


