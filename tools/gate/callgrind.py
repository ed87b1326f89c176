"""Reads callgrind profiles and attributes the change between two of them to functions
(docs/gate.md, "Attribution").

A profile (valgrind --tool=callgrind, the format of its manual's "Callgrind Format Specification")
is read directly: names compressed as "fn=(id) name" and later "fn=(id)", positions relative
("+n", "-n", "*") or absolute, inlined files (fi=/fe=), and a call's inclusive cost on the line
after its "calls=" line. A function's self cost is the sum of its cost lines that are not calls,
its inclusive cost that plus the cost of its calls (as callgrind_annotate --inclusive=yes, so a
recursive function counts its recursion again). Only the first event (Ir) is read.

attribute(baseline, current) ranks the functions by the change of their self and of their
inclusive instruction count, each function with the file and line where its self count changed
most (file:line where the build had debug information; "???" otherwise).
"""

import gzip
import os
import re

from common import BadInput

TOP = 10
NAME = re.compile(r"^\((\d+)\)(?: (.*))?$")
# The repository-relative part of a source path recorded by the compiler (absolute or relative to
# some worktree's build folder).
SOURCE_ROOTS = re.compile(r"(?:^|/)((?:src|bench|tests|fuzz|tools|python)/.*)$")


def open_profile(path):
    try:
        if path.endswith(".gz"):
            return gzip.open(path, "rt", encoding="utf-8", errors="replace")
        return open(path, encoding="utf-8", errors="replace")
    except OSError as error:
        raise BadInput("%s: cannot read (%s)" % (path, error.strerror))


def source_path(name):
    """A source file as the repository names it (src/wsd/...), else as recorded."""
    if name in ("???", ""):
        return "???"
    normal = os.path.normpath(name)
    match = SOURCE_ROOTS.search(normal)
    return match.group(1) if match else normal


class Profile:
    """The functions of one profile: total, {function: self}, {function: inclusive},
    {function: file} and {function: {(file, line): self}}."""

    def __init__(self, path):
        self.path = path
        self.total = None
        self.self_cost, self.inclusive, self.file, self.lines = {}, {}, {}, {}
        self._read()

    def _read(self):
        names = {"fl": {}, "fn": {}}
        function = None
        file_name = source = "???"
        line = 0
        pending_call = False
        try:
            with open_profile(self.path) as stream:
                for raw in stream:
                    text = raw.rstrip("\n")
                    if not text:
                        continue
                    first = text[0]
                    if first.isdigit() or first in "+-*":
                        parts = text.split()
                        position = parts[0]
                        if position == "*":
                            pass
                        elif position[0] in "+-":
                            line += int(position)
                        else:
                            line = int(position)
                        cost = int(parts[1]) if len(parts) > 1 else 0
                        if function is None:
                            continue
                        if pending_call:
                            self.inclusive[function] = self.inclusive.get(function, 0) + cost
                            pending_call = False
                        else:
                            self.self_cost[function] = self.self_cost.get(function, 0) + cost
                            self.inclusive[function] = self.inclusive.get(function, 0) + cost
                            where = self.lines.setdefault(function, {})
                            key = (source, line)
                            where[key] = where.get(key, 0) + cost
                        continue
                    key, _, value = text.partition("=")
                    if key in ("fl", "fi", "fe", "cfi", "cfl"):
                        resolved = self._name(names["fl"], value)
                        if key == "fl":
                            file_name = source = resolved
                        elif key in ("fi", "fe"):
                            source = resolved
                    elif key in ("fn", "cfn"):
                        resolved = self._name(names["fn"], value)
                        if key == "fn":
                            function = resolved
                            source = file_name
                            self.file.setdefault(function, source_path(file_name))
                            self.self_cost.setdefault(function, 0)
                            self.inclusive.setdefault(function, 0)
                    elif key == "calls":
                        pending_call = True
                    elif text.startswith(("summary:", "totals:")) and self.total is None:
                        self.total = int(text.split()[1])
        except (ValueError, IndexError, EOFError, OSError) as error:
            raise BadInput("%s: not a callgrind profile (%s)" % (self.path, error))
        if self.total is None:
            raise BadInput("%s: not a callgrind profile (no summary or totals line)" % self.path)

    @staticmethod
    def _name(table, value):
        match = NAME.match(value)
        if not match:
            return value
        if match.group(2) is not None:
            table[match.group(1)] = match.group(2)
        return table.get(match.group(1), "???")

    def hottest_change(self, function, other):
        """(file, line) of the function where its self count changed most against profile other."""
        mine, theirs = self.lines.get(function, {}), other.lines.get(function, {})
        keys = set(mine) | set(theirs)
        if not keys:
            return self.file.get(function) or other.file.get(function) or "???", None
        best = max(sorted(keys), key=lambda k: abs(mine.get(k, 0) - theirs.get(k, 0)))
        return source_path(best[0]), (best[1] or None)


def attribute(baseline_path, current_path, top=TOP):
    """{"self": [...], "inclusive": [...]}: the top functions by change of their self and of
    their inclusive count from the baseline profile to the current one, largest |change| first.
    Each entry: function, file, line (None when unknown), baseline, current, change, share (the
    change over the change of the whole profile, None when that is 0)."""
    base, cur = Profile(baseline_path), Profile(current_path)
    whole = cur.total - base.total
    result = {}
    for kind in ("self", "inclusive"):
        b, c = getattr(base, kind if kind == "inclusive" else "self_cost"), getattr(cur, kind if kind == "inclusive" else "self_cost")
        changes = [(c.get(f, 0) - b.get(f, 0), f) for f in set(b) | set(c)]
        changes = [x for x in changes if x[0] != 0]
        changes.sort(key=lambda x: (-abs(x[0]), x[1]))
        rows = []
        for change, function in changes[:top]:
            profile, other = (cur, base) if function in cur.lines else (base, cur)
            file_name, line = profile.hottest_change(function, other)
            rows.append({"function": function, "file": file_name, "line": line, "baseline": b.get(function, 0),
                         "current": c.get(function, 0), "change": change,
                         "share": change / whole if whole else None})
        result[kind] = rows
    result["baseline_total"], result["current_total"] = base.total, cur.total
    return result


def where(entry):
    return "%s:%d" % (entry["file"], entry["line"]) if entry.get("line") else entry["file"]
