"""Column roles (docs/gate.md, "Column roles"): what every column of every table wsd writes is,
declared once in tools/gate/roles.json, and how two values of a column compare.

  parameter      the run's identity (the key when a table has no run_key)
  result         compared with a tolerance: beyond it when |c - b| > max(absolute, relative |b|);
                 "worse" says which way is worse (higher, lower, or either: no better side)
  contract       what the run claims it did (status, converged, termination, ...): any change is a
                 failure, in either direction. {"reason": COLUMN}: when both runs failed the same
                 way, COLUMN's text up to its first ':' must agree too. {"floor": F, "factor": K}: a
                 number compared by its class: at most F (round-off), or within a factor K
  timing         wall-clock measurements, never compared
  informational  neither compared nor part of the key

A reference folder may hold roles.json of its own ({TABLE: {ROLE: ...}}, the schema of one kind
in tools/gate/roles.json): its entries come first for that folder (a reference "saying
otherwise"), and every name in it must match a column of the table it names.
"""

import math
import os
import re

from common import BadInput, load_json

ROLES = ("parameter", "result", "contract", "timing", "informational")
DEFAULT_PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "roles.json")
WORSE = ("higher", "lower", "either")

# The outcome of comparing two values.
SAME, WORSE_BY, BETTER_BY, CHANGED = "same", "worse", "better", "changed"


class Rule:
    """One entry of a role table: a column pattern, its role and its options."""

    def __init__(self, pattern, role, options, where):
        self.pattern, self.role, self.where = pattern, role, where
        self.options = options
        try:
            self.regex = re.compile(pattern)
        except re.error as error:
            raise BadInput("%s: %r is not a regular expression (%s)" % (where, pattern[:40], error))

    def matches(self, column):
        return self.regex.fullmatch(column) is not None


def _number(value, where):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
        raise BadInput("%s: %s is not a finite number >= 0" % (where, repr(value)[:40]))
    return float(value)


def _options(role, options, where):
    """The validated options of one entry of `role`."""
    if role in ("parameter", "timing", "informational"):
        return {}
    if not isinstance(options, dict):
        raise BadInput("%s: expected an object of options" % where)
    allowed = {"result": ("worse", "relative", "absolute"), "contract": ("reason", "floor", "factor")}[role]
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        raise BadInput("%s: unknown key '%s' (valid: %s)" % (where, unknown[0], ", ".join(allowed)))
    if role == "result":
        if options.get("worse") not in WORSE:
            raise BadInput("%s.worse: %r, expected one of %s" % (where, options.get("worse"), ", ".join(WORSE)))
        return {"worse": options["worse"], "relative": _number(options.get("relative", 0.0), where + ".relative"),
                "absolute": _number(options.get("absolute", 0.0), where + ".absolute")}
    checked = {}
    if "reason" in options:
        if not isinstance(options["reason"], str):
            raise BadInput("%s.reason: expected a column name" % where)
        checked["reason"] = options["reason"]
    if ("floor" in options) != ("factor" in options):
        raise BadInput("%s: floor and factor go together" % where)
    if "floor" in options:
        checked["floor"] = _number(options["floor"], where + ".floor")
        checked["factor"] = _number(options["factor"], where + ".factor")
        if checked["factor"] < 1.0:
            raise BadInput("%s.factor: %r, expected at least 1" % (where, options["factor"]))
    return checked


def parse_table(spec, where):
    """[Rule] of one table's role declaration {ROLE: [NAME] or {NAME: OPTIONS}}."""
    if not isinstance(spec, dict):
        raise BadInput("%s: expected an object {role: columns}" % where)
    rules = []
    for role, entries in spec.items():
        if role not in ROLES:
            raise BadInput("%s: unknown role '%s' (valid: %s)" % (where, role, ", ".join(ROLES)))
        if isinstance(entries, list) and role in ("parameter", "timing", "informational"):
            entries = {name: {} for name in entries}
        if not isinstance(entries, dict) or not all(isinstance(name, str) for name in entries):
            raise BadInput("%s.%s: expected %s" % (where, role, "a list of column names"
                                                   if role in ("parameter", "timing", "informational")
                                                   else "an object {column: options}"))
        for name, options in entries.items():
            entry = "%s.%s.%s" % (where, role, name)
            rules.append(Rule(name, role, _options(role, options, entry), entry))
    return rules


class Roles:
    """The role tables of every kind (tools/gate/roles.json)."""

    def __init__(self, path=DEFAULT_PATH):
        self.path = path
        data = load_json(path)
        if not isinstance(data, dict) or not isinstance(data.get("kinds"), dict):
            raise BadInput("%s: expected an object with 'kinds'" % path)
        unknown = sorted(set(data) - {"doc", "every_rows_csv", "kinds"})
        if unknown:
            raise BadInput("%s: unknown key '%s' (valid: doc, every_rows_csv, kinds)" % (path, unknown[0]))
        self.every_rows = parse_table(data.get("every_rows_csv", {}), path + ": every_rows_csv")
        self.kinds = {}
        for kind, tables in data["kinds"].items():
            if not isinstance(tables, dict) or not tables:
                raise BadInput("%s: kinds.%s: expected an object {table file: roles}" % (path, kind))
            self.kinds[kind] = {table: parse_table(spec, "%s: kinds.%s.%s" % (path, kind, table))
                                for table, spec in tables.items()}

    def tables(self, kind, where):
        """{table file: [Rule]} of a kind; BadInput naming `where` for a kind without roles."""
        if kind not in self.kinds:
            raise BadInput("%s: kind '%s' has no column roles in %s (known: %s)"
                           % (where, kind, self.path, ", ".join(sorted(self.kinds))))
        return {table: rules + (self.every_rows if table == "rows.csv" else []) for table, rules in self.kinds[kind].items()}


def folder_overrides(folder, tables):
    """{table: [Rule]} of a reference folder's own roles.json (empty without one); each of its
    names must match a column of the table it names (tables: {table: header})."""
    path = os.path.join(folder, "roles.json")
    if not os.path.lexists(path):
        return {}
    data = load_json(path)
    if not isinstance(data, dict):
        raise BadInput("%s: expected an object {table file: roles}" % path)
    overrides = {}
    for table, spec in data.items():
        if table not in tables:
            raise BadInput("%s: table '%s' is not in this folder (it holds %s)" % (path, table, ", ".join(sorted(tables))))
        overrides[table] = parse_table(spec, "%s: %s" % (path, table))
        for rule in overrides[table]:
            if not any(rule.matches(column) for column in tables[table]):
                raise BadInput("%s: column '%s' is not a column of %s" % (rule.where, rule.pattern, table))
    return overrides


def role_of(column, rules):
    """The first rule whose pattern matches the column, or None."""
    for rule in rules:
        if rule.matches(column):
            return rule
    return None


def number(text):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return None if math.isnan(value) else value


def reason(text):
    """A failure's reason class: its message up to the first ':' (numbers after it may vary)."""
    return (text or "").split(":", 1)[0].strip()


def compare_result(rule, base_text, cur_text):
    """SAME, WORSE_BY, BETTER_BY or CHANGED for two values of a result column."""
    b, c = number(base_text), number(cur_text)
    if b is None and c is None:
        return SAME if (base_text or "") == (cur_text or "") else CHANGED
    if b is None or c is None:
        return WORSE_BY if c is None else CHANGED
    allowed = max(rule.options["absolute"], rule.options["relative"] * abs(b))
    if abs(c - b) <= allowed:
        return SAME
    worse = rule.options["worse"]
    if worse == "either":
        return CHANGED
    return WORSE_BY if (c > b) == (worse == "higher") else BETTER_BY


def compare_contract(rule, base_text, cur_text):
    """SAME or CHANGED for two values of a contract column (the reason is checked by the caller)."""
    if "floor" in rule.options:
        b, c = number(base_text), number(cur_text)
        if b is None or c is None:
            return SAME if b is None and c is None and base_text == cur_text else CHANGED
        floor, factor = rule.options["floor"], rule.options["factor"]
        if abs(b) <= floor and abs(c) <= floor:
            return SAME
        low, high = sorted((max(abs(b), floor), max(abs(c), floor)))
        return SAME if high <= factor * low else CHANGED
    if base_text == cur_text:
        return SAME
    b, c = number(base_text), number(cur_text)
    return SAME if b is not None and b == c else CHANGED
