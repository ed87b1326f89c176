"""What the gate's modules share: the bad-input error, safe reading of input files and the atomic
report write.

Every file the gate reads is opened without following a symlink at its last component and without
blocking (O_NOFOLLOW | O_NONBLOCK) and must be a regular file; the report must be a new file or a
regular file that is none of the inputs, and is written through a temporary file in its folder
then renamed. Anything else is bad input (exit 2) and nothing is written.
"""

import io
import json
import os
import stat
import sys
import tempfile


class BadInput(Exception):
    """Bad input to the gate: reported as one line on stderr, exit code 2."""


READ_FILES = set()  # real paths of every input file read, so the report cannot replace one


def kind_of(mode):
    if stat.S_ISLNK(mode):
        return "a symlink"
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "a special file"


def open_input(path, newline=None):
    """A regular input file opened for reading text (UTF-8); BadInput for anything else."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError as error:
        try:
            mode = os.lstat(path).st_mode
        except OSError:
            mode = None
        if mode is not None and not stat.S_ISREG(mode):
            raise BadInput("%s: is %s, not a regular file; refusing to read it" % (path, kind_of(mode)))
        raise BadInput("%s: cannot read (%s)" % (path, error.strerror))
    mode = os.fstat(fd).st_mode
    if not stat.S_ISREG(mode):
        os.close(fd)
        raise BadInput("%s: is %s, not a regular file; refusing to read it" % (path, kind_of(mode)))
    READ_FILES.add(os.path.realpath(path))
    return io.open(fd, encoding="utf-8", newline=newline)


def load_json(path):
    try:
        with open_input(path) as stream:
            return json.load(stream)
    except OSError as error:
        raise BadInput("%s: cannot read (%s)" % (path, error.strerror))
    except ValueError as error:  # UnicodeDecodeError is a ValueError
        raise BadInput("%s: not valid JSON (%s)" % (path, str(error).splitlines()[0][:160]))


def check_report_path(path):
    """BadInput unless the report path can be written: its folder exists, and the path is new or a
    regular file (not a symlink, folder, FIFO or device) that is none of the inputs read."""
    if path == "":
        raise BadInput("--report: an empty path")
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise BadInput("--report: folder %s does not exist" % folder)
    try:
        mode = os.lstat(path).st_mode
    except FileNotFoundError:
        return
    except OSError as error:
        raise BadInput("--report %s: cannot look it up (%s)" % (path, error.strerror))
    if not stat.S_ISREG(mode):
        raise BadInput("--report %s: is %s; refusing to replace it (name a new or regular file)" % (path, kind_of(mode)))
    if os.path.realpath(path) in READ_FILES:
        raise BadInput("--report %s: is one of the gate's inputs; refusing to replace it" % path)


def write_report(path, report):
    """Writes the report whole or not at all (a temporary file renamed into place)."""
    check_report_path(path)
    folder = os.path.dirname(os.path.abspath(path))
    handle, temporary = tempfile.mkstemp(dir=folder, prefix=os.path.basename(path) + ".tmp.")
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            json.dump(report, stream, indent=1, allow_nan=False, default=str)
            stream.write("\n")
        os.replace(temporary, path)
    except OSError as error:
        try:
            os.unlink(temporary)
        except OSError:
            pass
        raise BadInput("--report %s: cannot write (%s)" % (path, error.strerror))


def run_tool(name, main):
    """Exits with main()'s code. Bad input and a file system that refuses (OSError: permissions, a
    full disk) are one line on stderr after `name:`, exit 2; Ctrl-C is exit 130."""
    try:
        sys.exit(main())
    except (BadInput, OSError) as error:
        print("%s: %s" % (name, error), file=sys.stderr)
        sys.exit(2)
    except KeyboardInterrupt:
        sys.exit(130)
