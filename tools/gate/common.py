"""What the gate's modules share: the bad-input error, JSON reading and the atomic report write."""

import json
import os
import tempfile


class BadInput(Exception):
    """Bad input to the gate: reported as one line on stderr, exit code 2."""


def load_json(path):
    try:
        with open(path, encoding="utf-8") as stream:
            return json.load(stream)
    except OSError as error:
        raise BadInput("%s: cannot read (%s)" % (path, error.strerror))
    except (ValueError, UnicodeDecodeError) as error:
        raise BadInput("%s: not valid JSON (%s)" % (path, error))


def write_report(path, report):
    """Writes the report whole or not at all (a temporary file renamed into place)."""
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise BadInput("--report: folder %s does not exist" % folder)
    handle, temporary = tempfile.mkstemp(dir=folder, prefix=os.path.basename(path) + ".tmp.")
    with os.fdopen(handle, "w", encoding="utf-8") as stream:
        json.dump(report, stream, indent=1, allow_nan=False, default=str)
        stream.write("\n")
    os.replace(temporary, path)
