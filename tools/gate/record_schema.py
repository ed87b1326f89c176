"""The one validator of a history record (docs/gate.md, "Performance history", "What a record may
hold"): every record that `history.sh import` or `record` adds, and every line that `check`,
`publish`, the gate's limits and the bisect read, passes parse_line or validate. Below store.py:
it imports nothing of the gate tools but common.py.

A line is at most MAX_LINE characters, nests at most MAX_NESTING arrays and objects (checked before the
JSON parser, which recurses once per level), and holds no NaN or Infinity. In a record: commit
and parent are 40 lowercase hexadecimal digits (parent may be empty); date is a valid UTC time
YYYY-MM-DDTHH:MM:SSZ; toolchain and pairing are names of [A-Za-z0-9._-] (not "." or ".."); case,
machine and a function's name and place are text of at most MAX_TEXT characters without control
characters or lone surrogates; counts are integers, seconds and loads finite, each within the
ranges below. Anything else is BadInput, one line naming where and the key.
"""

import datetime
import json
import re

from common import BadInput

MAX_FILE = 256 << 20  # bytes of one records.jsonl (765 records are 90 KB)
MAX_LINE = 1 << 20  # characters of one record line
MAX_NESTING = 8  # a record nests 3: the record, its functions, one function
MAX_TEXT = 4096
MAX_NAME = 200
MAX_COUNT = (1 << 63) - 1  # instructions and a function's change
SECONDS = (1e-12, 1e6)  # a picosecond to 11 days
MAX_LOAD = 1e6
MAX_ROUNDS = 1 << 20
MAX_FUNCTIONS = 10

HEX = re.compile(r"[0-9a-f]{40}")
DATE = re.compile(r"[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}Z")
NAME = re.compile(r"[A-Za-z0-9._-]+")
BAD_TEXT = re.compile("[\x00-\x1f\x7f\ud800-\udfff]")
TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"|["\[\]{}]')  # a whole string, an unterminated quote, a bracket

COMMON_KEYS = {"commit": str, "parent": str, "date": str, "case": str, "mode": str, "toolchain": str,
               "code_changed": bool}
MODE_KEYS = {"instructions": {"instructions": int}, "time": {"seconds": float, "rounds": int, "pairing": str,
                                                              "machine": str, "load": list}}
OPTIONAL_KEYS = {"instructions": {"functions": list}, "time": {}}
FUNCTION_KEYS = {"function": str, "where": str, "change": int}


def fail(message):
    raise BadInput(message)


def shown(value):
    """A value as JSON, cut to 60 characters (a message is one short line)."""
    try:
        text = json.dumps(value)
    except (TypeError, ValueError, RecursionError):
        text = "a %s" % type(value).__name__
    return text if len(text) <= 60 else text[:57] + "..."


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def of_kind(value, kind):
    if kind is float:
        return is_number(value)
    return isinstance(value, kind) and not (kind is int and isinstance(value, bool))


def name_problem(value):
    """Why a toolchain or pairing name is not one ([A-Za-z0-9._-]+, not . or ..); None if it is."""
    if not isinstance(value, str) or not NAME.fullmatch(value) or value in (".", ".."):
        return "expected a name of letters, digits, '.', '_' and '-' (not '.' or '..')"
    if len(value) > MAX_NAME:
        return "expected a name of at most %d characters" % MAX_NAME
    return None


def check_toolchain(value, where):
    """BadInput unless the toolchain id can name a folder of the store."""
    problem = name_problem(value)
    if problem:
        fail("%s: toolchain %s: %s" % (where, shown(value), problem))
    return value


def text_problem(value, empty=False):
    if not value and not empty:
        return "expected non-empty text"
    if len(value) > MAX_TEXT:
        return "expected at most %d characters" % MAX_TEXT
    if BAD_TEXT.search(value):
        return "expected text without control characters or lone surrogates"
    return None


def in_range(value, low, high):
    return is_number(value) and low <= value <= high  # NaN and infinities compare false; no float() of 10**400


def date_problem(value):
    if not DATE.fullmatch(value):
        return "expected a UTC time YYYY-MM-DDTHH:MM:SSZ (ISO 8601)"
    try:
        datetime.datetime.strptime(value, "%Y-%m-%dT%H:%M:%SZ")
    except ValueError:
        return "expected a UTC time YYYY-MM-DDTHH:MM:SSZ that exists"
    return None


def functions_problem(value):
    if len(value) > MAX_FUNCTIONS:
        return "expected at most %d functions" % MAX_FUNCTIONS
    for entry in value:
        if not isinstance(entry, dict) or set(entry) != set(FUNCTION_KEYS):
            return "expected objects of exactly %s" % ", ".join(FUNCTION_KEYS)
        for key, kind in FUNCTION_KEYS.items():
            if not of_kind(entry[key], kind):
                return "expected %s of kind %s" % (key, kind.__name__)
        if not -MAX_COUNT <= entry["change"] <= MAX_COUNT:
            return "expected a change of at most %d in magnitude" % MAX_COUNT
        problem = text_problem(entry["function"]) or text_problem(entry["where"], empty=True)
        if problem:
            return "a function's name or place: " + problem
    return None


def load_problem(value):
    if len(value) not in (0, 2) or not all(in_range(x, 0.0, MAX_LOAD) for x in value):
        return "expected [] or [least, greatest] load averages, finite, 0 to %g" % MAX_LOAD
    if value and value[0] > value[1]:
        return "expected the least load average first"
    return None


def value_problem(key, value):
    """Why a value of the right JSON kind is still not one the key may hold; None if it may."""
    if key == "commit":
        return None if HEX.fullmatch(value) else "expected a 40-digit hexadecimal id"
    if key == "parent":
        return None if value == "" or HEX.fullmatch(value) else "expected a 40-digit hexadecimal id or \"\""
    if key == "date":
        return date_problem(value)
    if key in ("toolchain", "pairing"):
        return name_problem(value)
    if key in ("case", "machine"):
        return text_problem(value)
    if key == "instructions":
        return None if 1 <= value <= MAX_COUNT else "expected a positive count of at most %d" % MAX_COUNT
    if key == "seconds":
        return None if in_range(value, *SECONDS) else "expected finite seconds, %g to %g" % SECONDS
    if key == "rounds":
        return None if 1 <= value <= MAX_ROUNDS else "expected 1 to %d rounds" % MAX_ROUNDS
    if key == "load":
        return load_problem(value)
    if key == "functions":
        return functions_problem(value)
    return None


def validate(record, where):
    """BadInput (one line: where, the key, its value, what it should be) unless the record is one."""
    if not isinstance(record, dict):
        fail("%s: a record is a JSON object, not %s" % (where, type(record).__name__))
    mode = record.get("mode")
    if not isinstance(mode, str) or mode not in MODE_KEYS:
        fail("%s: key 'mode' is %s, expected 'instructions' or 'time'" % (where, shown(mode)))
    required = dict(COMMON_KEYS, **MODE_KEYS[mode])
    unknown = sorted(set(record) - set(required) - set(OPTIONAL_KEYS[mode]))
    if unknown:
        fail("%s: unknown key %s (a record holds %s)" % (
            where, shown(unknown[0]).replace('"', "'"), ", ".join(list(required) + sorted(OPTIONAL_KEYS[mode]))))
    for key, kind in list(required.items()) + list(OPTIONAL_KEYS[mode].items()):
        if key not in required and key not in record:
            continue
        value = record.get(key)
        if not of_kind(value, kind):
            fail("%s: key '%s' is %s, expected %s" % (where, key, shown(value), kind.__name__))
        problem = value_problem(key, value)
        if problem:
            fail("%s: key '%s' is %s, %s" % (where, key, shown(value), problem))


def refuse_constant(name):
    raise ValueError("%s is not a number a record may hold" % name)


def nesting(line):
    """The deepest nesting of arrays and objects in a JSON text (brackets inside strings skipped)."""
    depth = deepest = 0
    for match in TOKEN.finditer(line):
        token = match.group()
        if token == '"':
            break  # an unterminated string: the rest is no JSON (and one scan to the end, not one per quote)
        if len(token) == 1:
            depth += 1 if token in "[{" else -1
            deepest = max(deepest, depth)
    return deepest


def parse_line(line, where):
    """The record of one line of records.jsonl, validated; BadInput for anything else."""
    if len(line) > MAX_LINE:
        fail("%s: a line of %d characters, longer than a record may be (%d)" % (where, len(line), MAX_LINE))
    if nesting(line) > MAX_NESTING:
        fail("%s: nested deeper than %d arrays and objects; not a record" % (where, MAX_NESTING))
    try:
        record = json.loads(line, parse_constant=refuse_constant)
    except (ValueError, RecursionError) as error:  # a number of over 4300 digits is a ValueError
        fail("%s: not a JSON record (%s)" % (where, str(error).splitlines()[0][:120]))
    validate(record, where)
    return record
