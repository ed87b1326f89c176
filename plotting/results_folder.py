"""What every figure script shares: the command line `SCRIPT RESULTS_DIR [ARGS...] [--out DIR]`
and reading the files of a results folder (docs/formats.md). A figure reads only the files of its
results folder — never the wsd binary — and writes its PNGs into --out (default: RESULTS_DIR).
A missing or unreadable file is one line on stderr naming it, exit 2."""
import argparse
import csv
import json
import os
import sys


def arguments(doc, *optional, options=lambda parser: None):
    """Parses RESULTS_DIR, the optional positionals `optional` ((name, default, help) each), the
    script's own `options` (a function adding them to the parser) and --out; creates the --out
    folder. Returns the argparse namespace (results, out, the optionals and options)."""
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", help="a results folder (e.g. results/<experiment>/reference)")
    for name, default, text in optional:
        parser.add_argument(name, nargs="?", default=default, help=text)
    options(parser)
    parser.add_argument("--out", help="folder for the PNGs (default: RESULTS_DIR)")
    args = parser.parse_args()
    if not os.path.isdir(args.results):
        fail(args.results, "is not a results folder")
    args.out = args.out or args.results
    os.makedirs(args.out, exist_ok=True)
    return args


def fail(path, why):
    print(f"{os.path.basename(sys.argv[0])}: {path}: {why}", file=sys.stderr)
    sys.exit(2)


def read_text(folder, name):
    path = os.path.join(folder, name)
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except OSError as error:
        fail(path, f"cannot be read ({error.strerror}); is this the results folder of the right experiment?")


def read_rows(folder, name="rows.csv"):
    """The rows of a CSV file of the folder as dicts."""
    return list(csv.DictReader(read_text(folder, name).splitlines()))


def read_json(folder, name="summary.json"):
    try:
        return json.loads(read_text(folder, name))
    except ValueError as error:
        fail(os.path.join(folder, name), f"is not valid JSON ({error})")


def save(fig, out, name, dpi):
    """Writes the figure as out/name and prints the path."""
    path = os.path.join(out, name)
    fig.savefig(path, dpi=dpi)
    print(path)
