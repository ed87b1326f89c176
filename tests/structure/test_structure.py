"""Repository structure checks that the compiler and linker do not make.

- No two headers of src/ define a type of the same name at namespace scope: static libraries
  linked into one binary would then break the one-definition rule without a diagnostic.
- Nothing in the repository points at the design notes that live outside it, or cites issue
  numbers: comments and docs point at docs/ sections.
"""
import pathlib
import re
import unittest

ROOT = pathlib.Path(__file__).resolve().parents[2]
# A type defined (not just declared) at the start of a line: `class Name {`, `struct Name final : …`.
TYPE_DEFINITION = re.compile(r"^(?:class|struct)\s+(?:\[\[\w+\]\]\s+)?(\w+)(?!\w|::)[^;]*$")
OUTSIDE_POINTERS = re.compile(r"DESIGN\.md|DESIGN §|\.\./shared|\bissue #?\d+\b|\(issue \d+\)", re.IGNORECASE)
TEXT_SUFFIXES = {".h", ".cc", ".py", ".sh", ".md", ".yaml", ".urdf", ".txt", ".cmake", ".in", ""}


def namespace_scope_types(path):
    """Names of the types a header defines at namespace scope (lines starting in column 0)."""
    names = []
    for line in path.read_text(encoding="utf-8").splitlines():
        match = TYPE_DEFINITION.match(line)
        if match:
            names.append(match.group(1))
    return names


class StructureTest(unittest.TestCase):
    def test_type_names_are_unique_across_headers(self):
        owners = {}
        for header in sorted((ROOT / "src").rglob("*.h")):
            for name in namespace_scope_types(header):
                owners.setdefault(name, []).append(str(header.relative_to(ROOT)))
        clashes = {name: files for name, files in owners.items() if len(files) > 1}
        self.assertEqual(clashes, {}, "types defined in more than one header")

    def test_the_checker_sees_a_clash(self):
        lines = ["struct GridDensity {", "class GridDensity {", "class Chain;", "  struct Inner {", "struct Chain::Link {"]
        found = [m.group(1) for m in map(TYPE_DEFINITION.match, lines) if m]
        self.assertEqual(found, ["GridDensity", "GridDensity"])

    def test_nothing_points_outside_the_repository(self):
        offenders = []
        for folder in ("src", "tests", "bench", "fuzz", "docs", "scripts", "plotting", "tools", "configs",
                       "experiments", "python", "results"):
            for path in sorted((ROOT / folder).rglob("*")):
                if not path.is_file() or path.suffix not in TEXT_SUFFIXES or path.name == "test_structure.py":
                    continue
                try:
                    text = path.read_text(encoding="utf-8")
                except UnicodeDecodeError:
                    continue
                for number, line in enumerate(text.splitlines(), 1):
                    if OUTSIDE_POINTERS.search(line):
                        offenders.append(f"{path.relative_to(ROOT)}:{number}: {line.strip()[:100]}")
        readme = (ROOT / "README.md").read_text(encoding="utf-8")
        offenders += [f"README.md: {line[:100]}" for line in readme.splitlines() if OUTSIDE_POINTERS.search(line)]
        self.assertEqual(offenders, [], "pointers at design notes outside the repository or at issue numbers")


if __name__ == "__main__":
    unittest.main()
