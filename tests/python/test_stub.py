"""python/wsd.pyi against the module: the same names, members and parameters, and mypy (Debian
python3-mypy, when installed) accepting a typed example and rejecting wrong calls through it.

Run by ctest with PYTHONPATH at the built module (build/python, which also holds wsd.pyi).
"""
import ast
import inspect
import os
import re
import subprocess
import sys
import textwrap

import pytest

import wsd

STUB = os.path.join(os.path.dirname(wsd.__file__), "wsd.pyi")


def stub_tree():
    with open(STUB) as f:
        return ast.parse(f.read())


def public(names):
    return {n for n in names if not n.startswith("_") or n == "__len__"}


def stub_parameters(function):
    arguments = function.args
    names = [a.arg for a in arguments.posonlyargs + arguments.args + arguments.kwonlyargs]
    if arguments.kwarg:
        names.append("**" + arguments.kwarg.arg)
    return [n for n in names if n != "self"]


def module_parameters(item):
    """The parameter names of a pybind11 function, from the signature that opens its docstring."""
    doc = item.__doc__ or ""
    match = re.match(r"^\w+\(", doc)
    assert match, doc[:80]
    names, depth, part = [], 0, ""
    for char in doc[match.end():]:
        if depth == 0 and char in ",)":
            name = part.split(":")[0].strip()
            if name and name != "self":
                names.append(name)
            part = ""
            if char == ")":
                return names
            continue
        depth += char in "([{"
        depth -= char in ")]}"
        part += char
    raise AssertionError("no signature: " + doc[:80])


def test_the_stub_names_every_function_and_type_of_the_module_and_nothing_else():
    tree = stub_tree()
    functions = {node.name: node for node in tree.body if isinstance(node, ast.FunctionDef)}
    classes = {node.name: node for node in tree.body if isinstance(node, ast.ClassDef)}
    module_names = public(name for name in dir(wsd) if callable(getattr(wsd, name)))
    assert set(functions) | set(classes) == module_names
    for name, node in functions.items():
        assert stub_parameters(node) == module_parameters(getattr(wsd, name)), name
    for name, node in classes.items():
        members = {item.name: item for item in node.body if isinstance(item, ast.FunctionDef)}
        annotated = {item.target.id for item in node.body if isinstance(item, ast.AnnAssign)}
        kind = getattr(wsd, name)
        if name == "Columns":
            assert annotated == {"attrs"} and issubclass(kind, dict)
            continue
        assert set(members) == public(vars(kind)), name
        for member, item in members.items():
            if not isinstance(inspect.getattr_static(kind, member), property) and member != "__len__":
                assert stub_parameters(item) == module_parameters(getattr(kind, member)), name + "." + member


TYPED_EXAMPLE = """
    import wsd

    ur10e: wsd.Robot = wsd.robot("ur10e")
    values = wsd.moments("ur10e", 2)["values"]
    points = wsd.sample_workspace(ur10e, 10, seed=2)
    density = wsd.fit_density("ur10e", method="maxent", order=4)
    log_p = density.logpdf(points)
    runs = wsd.plan({"kind": "plan"}, out=None)
    first_cost: float = runs[0]["cost"]
    maps = wsd.dexterity_map(ur10e, step=0.1, measures=["reachability"])
    table = wsd.read_results("results/density_accuracy/reference")
    dof: int = ur10e.dof
"""

WRONG_CALLS = """
    import wsd

    wsd.moments("ur10e", "four")
    wsd.plan({"kind": "plan"}, out=3)
    name: int = wsd.robot("ur10e").name
"""


@pytest.mark.skipif(subprocess.run([sys.executable, "-m", "mypy", "--version"], capture_output=True).returncode,
                    reason="mypy is not installed (Debian python3-mypy); the stub is checked against the module above")
def test_mypy_accepts_a_typed_example_and_rejects_wrong_calls(tmp_path):
    # No MYPYPATH: mypy finds the stub-only package wsd-stubs beside the module, on PYTHONPATH.
    env = {key: value for key, value in os.environ.items() if key != "MYPYPATH"}

    def mypy(name, text):
        (tmp_path / name).write_text(textwrap.dedent(text))
        return subprocess.run([sys.executable, "-m", "mypy", "--strict", "--no-incremental",
                               "--cache-dir", str(tmp_path / "cache"), str(tmp_path / name)],
                              capture_output=True, text=True, env=env, cwd=tmp_path)

    good = mypy("good.py", TYPED_EXAMPLE)
    assert good.returncode == 0, good.stdout + good.stderr
    bad = mypy("bad.py", WRONG_CALLS)
    assert bad.returncode == 1, bad.stdout + bad.stderr
    errors = [line for line in bad.stdout.splitlines() if ": error: " in line]
    assert [int(line.split(":")[1]) for line in errors] == [4, 5, 6], bad.stdout
