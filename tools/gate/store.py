"""The history store (docs/gate.md, "Performance history"): per-commit measurements in
results/history/<toolchain>/records.jsonl, read, validated, ordered and written. The bottom of the
gate tools: it imports nothing of them but common.py and record_schema.py (the record validator).

A record is one JSON object per line, one per commit x case x mode (x paired run, in time mode):
  commit, parent (first parent, "" for a root), date (committer date, UTC), case
  (workloads/NAME, or SUITE/BENCHMARK in time mode), mode ("instructions" or "time"), toolchain,
  code_changed (the commit changed what the workloads are built from);
  instructions: instructions (the count of scripts/bench.sh --mode instructions) and, where the
  first parent was recorded on the same machine and the count moved, functions (the top three of
  the attribution against it: function, where, change);
  time: seconds (the median over rounds of each process's median repetition, the gate's value of
  a paired run), rounds, pairing (the paired run's id), machine (CPU model and cores) and load
  (the least and greatest load average sampled during the run).
Nothing git already holds (a commit's subject, its author) is repeated. A key outside these is
bad input, and so is any value record_schema.py refuses (one validator for every reader and
writer). The file is sorted in history order (along the parent links; then mode, case,
pairing) and rewritten whole (a temporary file renamed).
"""

import hashlib
import json
import os
import tempfile

from common import open_input
from record_schema import HEX, MAX_FILE, check_toolchain, fail, parse_line, validate  # noqa: F401 (HEX: for history.py)

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
STORE = os.path.join(ROOT, "results", "history")
RECORDS = "records.jsonl"


def record_key(record):
    return (record["commit"], record["case"], record["mode"], record.get("pairing", ""))


def commit_places(records):
    """{commit: place} in history order: along the first-parent links the records carry (a
    child after its parent, whatever the dates say: a rebase rewrites committer dates), the
    chains that a missing commit separates ordered by their first commit's date."""
    dates, parents, children = {}, {}, {}
    for r in records:
        if r["commit"] not in dates:
            dates[r["commit"]], parents[r["commit"]] = r["date"], r["parent"]
            children.setdefault(r["parent"], []).append(r["commit"])
    places = {}
    starts = sorted((c for c in dates if parents[c] not in dates), key=lambda c: (dates[c], c))
    for start in starts:
        stack = [start]
        while stack:
            commit = stack.pop()
            if commit in places:
                continue
            places[commit] = len(places)
            stack.extend(sorted(children.get(commit, []), key=lambda c: (dates[c], c), reverse=True))
    for commit in sorted(dates, key=lambda c: (dates[c], c)):  # a cycle (bad parents): by date
        places.setdefault(commit, len(places))
    return places


def sorted_records(records):
    """The records in history order (commit_places), then mode, case and paired run."""
    places = commit_places(records)
    return sorted(records, key=lambda r: (places[r["commit"]], r["mode"], r["case"], r.get("pairing", "")))


def read_records(path):
    """The records of one records.jsonl; bad input (BadInput, one line) for a malformed or
    duplicated one, or a file over MAX_FILE bytes (its size checked before the first byte is read)."""
    records, seen = [], set()
    try:
        with open_input(path) as stream:
            size = os.fstat(stream.fileno()).st_size
            if size > MAX_FILE:
                fail("%s: %d bytes, more than a records file may hold (%d)" % (path, size, MAX_FILE))
            lines = stream.read().split("\n")
    except OSError as error:
        fail("%s: cannot read (%s)" % (path, error.strerror))
    except UnicodeDecodeError:
        fail("%s: not UTF-8 text" % path)
    if lines and lines[-1] == "":
        lines.pop()
    for number, line in enumerate(lines, 1):
        where = "%s:%d" % (path, number)
        record = parse_line(line, where)
        key = record_key(record)
        if key in seen:
            fail("%s: a second record of commit %s, case %s (%s mode)" % (where, key[0][:12], key[1], key[2]))
        seen.add(key)
        records.append(record)
    return records


def load_store(store):
    """{toolchain: [records]} of every STORE/<toolchain>/records.jsonl."""
    result = {}
    if not os.path.isdir(store):
        return result
    try:
        names = sorted(os.listdir(store))
    except OSError as error:
        fail("%s: cannot list it (%s)" % (store, error.strerror))
    for name in names:
        path = os.path.join(store, name, RECORDS)
        if os.path.isfile(path):
            records = read_records(path)
            for record in records:
                if record["toolchain"] != name:
                    fail("%s: a record of toolchain %s in the folder of %s" % (path, record["toolchain"], name))
            result[name] = records
    return result


def write_records(path, records):
    """Writes the records sorted, whole or not at all (a full disk: BadInput, the file as it was)."""
    folder = os.path.dirname(path)
    try:
        os.makedirs(folder, exist_ok=True)
        handle, temporary = tempfile.mkstemp(dir=folder, prefix=RECORDS + ".tmp.")
    except OSError as error:
        fail("%s: cannot write (%s)" % (folder, error.strerror))
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            for record in sorted_records(records):
                stream.write(json.dumps(record, sort_keys=True, separators=(",", ":")) + "\n")
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temporary, path)
    except OSError as error:
        os.unlink(temporary)
        fail("%s: cannot write (%s)" % (path, error.strerror))


def add_records(store, toolchain, new, source="the new records"):
    """Adds the new records (validated; `source` names where they come from in a message) to the
    toolchain's file; the number added."""
    check_toolchain(toolchain, source)
    for record in new:
        validate(record, "%s: the record of case %s" % (source, json.dumps(record.get("case"))[:80]))
        if record["toolchain"] != toolchain:
            fail("%s: a record of toolchain %s for the folder of %s" % (source, record["toolchain"], toolchain))
    path = os.path.join(store, toolchain, RECORDS)
    records = read_records(path) if os.path.isfile(path) else []
    keys = {record_key(r) for r in records}
    fresh = [r for r in new if record_key(r) not in keys]
    write_records(path, records + fresh)
    return len(fresh)


def chain(records, case, mode="instructions"):
    """The case's records of one mode in history order (commit_places of all the records)."""
    return [r for r in sorted_records(records) if r["case"] == case and r["mode"] == mode]


def digest(records):
    """A short hash of every record's identity and value (commit, case, mode, pairing and the
    count or seconds), independent of the file's order and of keys that carry no measurement."""
    lines = sorted(json.dumps([r["commit"], r["case"], r["mode"], r.get("pairing", ""),
                               r.get("instructions", r.get("seconds"))]) for r in records)
    return hashlib.sha256("\n".join(lines).encode("utf-8")).hexdigest()[:16]
