"""The gate tools' structure (docs/gate.md, "The code"): imports go one way — common.py, the record
validator (record_schema.py), the site's folder (site_folder.py), the record store (store.py) and
the pure helpers at the bottom, the gate and the history above them, the
dashboard on top — and no file is longer than 400 lines."""

import ast
import os
import unittest

TOOLS = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "tools", "gate"))
MAX_LINES = 400
# Who may import whom: a module only from a lower layer.
LAYERS = [{"common"}, {"record_schema", "site_folder"},
          {"store", "stats", "callgrind", "roles", "benchrun", "case_plan", "record_meta"},
          {"limits", "accuracy", "timemode"}, {"gate", "history", "verdict"}, {"gate_bisect", "dashboard"}]


def local_imports(path, modules):
    with open(path, encoding="utf-8") as stream:
        tree = ast.parse(stream.read())
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name in modules}
        elif isinstance(node, ast.ImportFrom) and node.module in modules:
            found.add(node.module)
    return found


class Structure(unittest.TestCase):
    def setUp(self):
        self.modules = {f[:-3] for f in os.listdir(TOOLS) if f.endswith(".py")}

    def test_every_module_has_a_layer_and_imports_only_below_it(self):
        layer = {m: i for i, names in enumerate(LAYERS) for m in names}
        self.assertEqual(self.modules - set(layer), set(), "modules without a layer")
        for module in sorted(self.modules):
            for imported in local_imports(os.path.join(TOOLS, module + ".py"), self.modules):
                self.assertLess(layer[imported], layer[module], "%s imports %s" % (module, imported))

    def test_no_file_is_longer_than_400_lines(self):
        for name in sorted(os.listdir(TOOLS)):
            with open(os.path.join(TOOLS, name), encoding="utf-8", errors="replace") as stream:
                self.assertLessEqual(len(stream.read().splitlines()), MAX_LINES, name)


if __name__ == "__main__":
    unittest.main()
