"""Runs the worked example of docs/python.md (its python cells after the heading "## Worked
example") with whatever `wsd` module the interpreter finds, then checks its numbers against the
`wsd` command for the same inputs: the moments CSV, the max-entropy density file (its coefficients,
and log p from the file's fields in numpy) and `wsd plan`'s rows and path files. Used by the
install_consumer test with the installed module and command (tests/consumer/run_consumer.cmake).

    python3 check_worked_example.py DOCS_PYTHON_MD WSD_BINARY WORK_DIR
"""
import csv
import io
import json
import os
import re
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_records import check_records_equal_cli_folder, maxent_formula  # noqa: E402


def example_cells(markdown):
    section = markdown.split("\n## Worked example", 1)[1].split("\n## ", 1)[0]
    cells = re.findall(r"```python\n(.*?)```", section, re.S)
    assert len(cells) == 4, len(cells)
    return cells


def cli(binary, *arguments):
    result = subprocess.run([binary, *arguments], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return result.stdout


def main(markdown_path, binary, work):
    os.makedirs(work, exist_ok=True)
    os.chdir(work)
    os.environ.setdefault("MPLBACKEND", "Agg")
    import wsd
    prefix = os.environ.get("PYTHONPATH", "")
    assert prefix and wsd.__file__.startswith(prefix), (wsd.__file__, prefix)  # the installed module only
    namespace = {}
    for cell in example_cells(open(markdown_path).read()):
        exec(compile(cell, markdown_path, "exec"), namespace)

    rows = list(csv.reader(io.StringIO(cli(binary, "moments", "--robot", "ur10e", "--order", "4"))))
    values = np.array([float(row[3]) for row in rows[1:]])
    assert np.array_equal(namespace["m"]["values"], values), "moments differ from wsd moments"

    cli(binary, "density", "--robot", "ur10e", "--method", "maxent", "--order", "4", "--out", "maxent.json")
    document = json.load(open("maxent.json"))
    density = namespace["density"]
    assert np.array_equal(density.coefficients, document["coefficients"]), "maxent coefficients differ"
    points = namespace["draws"][:2000]
    assert np.allclose(density.logpdf(points), maxent_formula(document, points), rtol=1e-10, atol=1e-10)

    with open("plan.yaml", "w") as f:
        json.dump(namespace["config"], f)
    cli(binary, "plan", "--config", "plan.yaml", "--out", "cli-plan")
    runs = namespace["runs"]
    check_records_equal_cli_folder(runs, "cli-plan")
    assert [run["objective"] for run in runs] == ["j1", "j2"] and all(run["status"] == "ok" for run in runs)
    assert os.path.getsize("paths.png") > 10000
    print("worked example: moments, maxent density and %d plans equal the command line's" % len(runs))


if __name__ == "__main__":
    main(*sys.argv[1:])
