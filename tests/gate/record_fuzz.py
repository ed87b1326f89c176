"""Mutation test of the history's record validator (tools/gate/record_schema.py; docs/limits.md,
"Fuzzing"): the Python counterpart of scripts/fuzz.sh's libFuzzer targets, deterministic.

  record_fuzz.py [--seed S] [--lines N] [--render K]

From two good records (an instruction record with its functions, a paired time record) it makes N
lines (default 5000), each by one to three mutations: a key set to a hostile value (huge, NaN,
infinite, of the wrong kind, markup, control characters, lone surrogates, paths, impossible dates)
or removed, a function's field changed, a key added, the text itself cut, spliced or with bytes
inserted, the line wrapped in up to 200 000 brackets. Each line goes through parse_line, as
`check` and `publish` read it, which must return a record or raise BadInput with one line; any
other exception fails the test. Every accepted record is then checked against the rules as
written here independently (a UTC date that exists, a toolchain of [A-Za-z0-9._-], finite
numbers in range, no control characters, nesting of at most 8), and the first K accepted records
that differ from the seeds (default 120) are published (dashboard.write_site, matplotlib
included) with no exception and no markup of theirs in the pages. Exit 0 when all held, 1 with
the failing lines (at most 10 shown).
"""

import argparse
import datetime
import json
import math
import os
import random
import sys
import tempfile
import traceback
import warnings

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools", "gate"))
import dashboard  # noqa: E402
import record_schema  # noqa: E402
from common import BadInput  # noqa: E402

SEEDS = [
    {"commit": "1" * 40, "parent": "2" * 40, "date": "2026-12-01T08:30:00Z", "case": "workloads/em",
     "mode": "instructions", "toolchain": "gnu-12.2.0-703f33ab", "code_changed": True, "instructions": 60619391,
     "functions": [{"function": "wsd::Em::Step(int)", "where": "src/wsd/em.cc:120", "change": 1200},
                   {"function": "std::vector<double>::push_back", "where": "", "change": -40}]},
    {"commit": "3" * 40, "parent": "", "date": "2026-12-15T09:52:29Z", "case": "wsd_gmm_bench/BM_Mix/1024/real_time",
     "mode": "time", "toolchain": "gnu-12.2.0-600ef879", "code_changed": False, "seconds": 0.0509, "rounds": 10,
     "pairing": "40a41277-bcb0-4d86-9091-b4bdd7a874eb", "machine": "AMD EPYC, 2 cores", "load": [10.88, 12.14]},
]
MARKUP = ["<script>alert(1)</script>", "</script><img src=x onerror=alert(2)>", "<b>&amp;</b>", "\"'><svg onload=x>"]
VALUES = [None, True, False, 0, -1, 1, 2, (1 << 63) - 1, 1 << 63, -(1 << 63), 10 ** 400, 1e308, -1e308, 1e-320, -0.0,
          0.5, 1.5, 1e6, 1e6 + 1, 1e-12, 1e-13, float("nan"), float("inf"), -float("inf"), "", "x", "$\\frac{$",
          "$x^$", "a\x00b", "tab\there", "\x7f", "\ud800", "\udfff", "é ü 漢字", "../../x", "/etc/passwd", ".", "..",
          "a b", "gnu-13", "p-1", "2026-12-01T00:00:00Z", "2026-02-30T00:00:00Z", "2026-12-01T24:00:00Z",
          "2026-12-01 00:00:00Z", "2026-12-01T00:00:00+01:00", "\uff12026-12-01T00:00:00Z", "2026-12-01T00:00:00Z\n",
          "0" * 40, "f" * 40, "F" * 40, "g" * 40, "1" * 39, "x" * 5000, [], [1], [1.0, 2.0], [2.0, 1.0], [0, 1e6],
          [0, 1e7], ["a", "b"], [[1, 2]], {}, {"a": 1}, [{"function": "f", "where": "w", "change": 1}],
          [{"function": "<b>", "where": "", "change": -5}], [{"function": "", "where": "w", "change": 1}],
          [{"function": "f", "where": "w", "change": 1.0}], [{"function": "f", "where": "w"}],
          [{"function": "f", "where": "w", "change": 1, "x": 2}]] + MARKUP
KEYS = sorted(set(record_schema.COMMON_KEYS) | set(record_schema.MODE_KEYS["instructions"]) |
              set(record_schema.MODE_KEYS["time"]) | {"functions", "subject", "", "Commit"})
SNIPPETS = ["[", "]", "{", "}", "\"", "\\", ",", ":", "\\u0000", "\\ud800", "NaN", "Infinity", "-Infinity", "1e999",
            "-", "0", "9" * 30, "true", "null", " ", "\x00", "\u2028", "é"]


def hostile(rng):
    if rng.random() < 0.25:
        return rng.choice([rng.randint(-10, 10 ** 20), rng.uniform(-1e3, 1e3), rng.choice(MARKUP) + rng.choice(VALUES[24:40])])
    return rng.choice(VALUES)


def mutate_record(record, rng):
    choice = rng.random()
    if choice < 0.45:
        record[rng.choice(KEYS)] = hostile(rng)
    elif choice < 0.6 and record:
        del record[rng.choice(sorted(record))]
    elif choice < 0.8 and isinstance(record.get("functions"), list) and record["functions"]:
        entry = rng.choice(record["functions"])
        if isinstance(entry, dict):
            entry[rng.choice(["function", "where", "change", "extra"])] = hostile(rng)
    elif choice < 0.9:  # text a record may hold, whose markup the pages must escape
        record[rng.choice(["case", "machine"])] = rng.choice(MARKUP) + rng.choice(["", " $x$", "é", "\\"])
    else:
        record[rng.choice(["date", "toolchain", "pairing", "commit", "parent"])] = rng.choice(VALUES[24:52])


def mutate_text(line, rng):
    choice = rng.random()
    at = rng.randrange(len(line) + 1)
    if choice < 0.4:
        return line[:at] + rng.choice(SNIPPETS) + line[at:]
    if choice < 0.6:
        return line[:at] + line[at + rng.randint(1, 8):]
    if choice < 0.75:
        other = rng.randrange(len(line) + 1)
        return line[:at] + line[min(at, other):max(at, other)] + line[at:]
    if choice < 0.85:
        return line[:at]
    depth = rng.choice([2, 8, 9, 100, 5000, 200000])
    opening, closing = rng.choice([("[", "]"), ('{"a":', "}")])
    return opening * depth + line + closing * depth


def make_line(rng):
    record = json.loads(json.dumps(rng.choice(SEEDS)))
    for _ in range(rng.randint(1, 3)):
        mutate_record(record, rng)
    line = json.dumps(record, ensure_ascii=rng.random() < 0.5)
    if rng.random() < 0.3:
        line = mutate_text(line, rng)
    return line


def depth(value):
    if isinstance(value, dict):
        return 1 + max([depth(v) for v in value.values()] + [0])
    if isinstance(value, list):
        return 1 + max([depth(v) for v in value] + [0])
    return 0


def strings(value):
    if isinstance(value, dict):
        return [s for k, v in value.items() for s in [k] + strings(v)]
    if isinstance(value, list):
        return [s for v in value for s in strings(v)]
    return [value] if isinstance(value, str) else []


def numbers(value):
    if isinstance(value, dict):
        return [n for v in value.values() for n in numbers(v)]
    if isinstance(value, list):
        return [n for v in value for n in numbers(v)]
    return [value] if isinstance(value, (int, float)) and not isinstance(value, bool) else []


def rule_broken(record):
    """The first rule an accepted record breaks, by this file's reading of docs/gate.md; None if none."""
    date = record["date"]
    try:
        if len(date) != 20 or datetime.datetime.strptime(date, "%Y-%m-%dT%H:%M:%SZ").strftime("%Y-%m-%dT%H:%M:%SZ") != date:
            return "date %r" % date
    except ValueError:
        return "date %r" % date
    allowed = set("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-")
    for key in ("toolchain", "pairing"):
        if key in record and (not record[key] or set(record[key]) - allowed or record[key] in (".", "..")):
            return "%s %r" % (key, record[key])
    if depth(record) > 8:
        return "nesting %d" % depth(record)
    for text in strings(record):
        if any(ord(c) < 32 or ord(c) == 127 or 0xD800 <= ord(c) <= 0xDFFF for c in text):
            return "text %r" % text[:40]
    for number in numbers(record):
        if abs(number) > 2 ** 63 or not math.isfinite(float(number)):
            return "number %r" % number
    if record["mode"] == "instructions" and not (isinstance(record["instructions"], int) and record["instructions"] > 0):
        return "instructions %r" % record["instructions"]
    if record["mode"] == "time" and not 0 < record["seconds"] <= 1e6:
        return "seconds %r" % record["seconds"]
    json.dumps(record, allow_nan=False).encode("utf-8")
    return None


def rendered_markup(record, folder):
    """Publishes a store of the one record into folder; the first markup of the record found in a
    page, or None."""
    args = argparse.Namespace(no_gallery=True, repo=folder, store=folder)  # no git there: subjects and lag unknown
    dashboard.write_site(folder, {record["toolchain"]: [record]}, args)
    for name in ("index.html", "case-1.html"):
        with open(os.path.join(folder, name), encoding="utf-8") as stream:
            text = stream.read()
        for fragment in ("<script>alert", "<img", "<b>", "<svg onload"):
            if fragment in text:
                return "%s holds %r" % (name, fragment)
        if name == "case-1.html" and text.count("<script") != 2:
            return "case-1.html has %d <script elements" % text.count("<script")
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, default=31)
    parser.add_argument("--lines", type=int, default=5000)
    parser.add_argument("--render", type=int, default=120)
    args = parser.parse_args()
    warnings.filterwarnings("ignore", message="Glyph .* missing from current font")
    rng = random.Random(args.seed)
    failures, accepted, refused, rendered = [], 0, 0, 0
    seeds = [json.dumps(s, sort_keys=True) for s in SEEDS]
    with tempfile.TemporaryDirectory() as scratch:
        for number in range(args.lines):
            line = make_line(rng)
            try:
                record = record_schema.parse_line(line, "line %d" % number)
            except BadInput as error:
                refused += 1
                if "\n" in str(error) or len(str(error)) > 400:
                    failures.append((line, "a message of %d characters over %d lines" % (
                        len(str(error)), str(error).count("\n") + 1)))
                continue
            except Exception:  # noqa: BLE001 - the point of the test
                failures.append((line, traceback.format_exc().strip().splitlines()[-1]))
                continue
            accepted += 1
            broken = rule_broken(record)
            if broken:
                failures.append((line, "accepted, but breaks " + broken))
            elif rendered < args.render and json.dumps(record, sort_keys=True) not in seeds:
                rendered += 1
                folder = os.path.join(scratch, "site-%d" % rendered)
                os.makedirs(folder)
                try:
                    markup = rendered_markup(record, folder)
                except Exception:  # noqa: BLE001
                    markup = "publish raised " + traceback.format_exc().strip().splitlines()[-1]
                if markup:
                    failures.append((line, markup))
    print("record_fuzz: seed %d: %d lines, %d refused with one line, %d accepted, %d of them published; %d failures"
          % (args.seed, args.lines, refused, accepted, rendered, len(failures)))
    for line, problem in failures[:10]:
        print("FAIL: %s\n  line: %s" % (problem, line[:200]))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
