"""The folder of the published site (docs/gate.md, "Dashboard"; docs/limits.md, "Folders wsd owns"):
`history.sh publish OUT` writes a fresh staging folder beside OUT and replaces OUT with it only if
OUT is new, an empty folder, or a site that publish wrote: one holding the regular file .wsd-owned
whose first line is "wsd-owned: site" (read without following a symlink). Anything else — "", a
file, a symlink, a folder of something else, even one holding an index.html — is refused (BadInput)
before anything is written. The staging folder (OUT.tmp.XXXXXXXX, tempfile.mkdtemp) is removed on
every way out: success (renamed to OUT), bad input, a full disk, Ctrl-C, SIGTERM and SIGHUP
(exit_on_signals turns those two into SystemExit).
"""

import os
import shutil
import signal
import stat
import sys
import tempfile

from common import BadInput, kind_of

MARKER = ".wsd-owned"
MARKER_LINE = "wsd-owned: site"
MARKER_TEXT = MARKER_LINE + "\nThis folder was written by scripts/history.sh publish; a later publish may replace it.\n"


def marked(folder):
    """Whether the folder holds the site marker (a regular file, not a symlink)."""
    try:
        fd = os.open(os.path.join(folder, MARKER), os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError:
        return False
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            return False
        first = os.read(fd, len(MARKER_LINE) + 1).decode("utf-8", "replace")
    finally:
        os.close(fd)
    return first.rstrip("\n") == MARKER_LINE


def check_out(out):
    """The absolute OUT, or BadInput when publish may not replace it."""
    if out == "":
        raise BadInput("OUT is empty; name the site's folder (scripts/history.sh publish OUT)")
    path = os.path.abspath(out)
    parent = os.path.dirname(path)
    if not os.path.isdir(parent):
        raise BadInput("%s: its folder %s does not exist" % (out, parent))
    try:
        mode = os.lstat(path).st_mode
    except FileNotFoundError:
        return path
    except OSError as error:
        raise BadInput("%s: cannot look it up (%s)" % (out, error.strerror))
    if not stat.S_ISDIR(mode):
        kind = "a file" if stat.S_ISREG(mode) else kind_of(mode)
        raise BadInput("%s: is %s, not a site's folder; refusing to replace it" % (out, kind))
    try:
        empty = not os.listdir(path)
    except OSError as error:
        raise BadInput("%s: cannot list it (%s)" % (out, error.strerror))
    if not empty and not marked(path):
        raise BadInput("%s: is not empty and is not a site history.sh publish wrote (no %s marker \"%s\"); "
                       "refusing to replace it" % (out, MARKER, MARKER_LINE))
    return path


def exit_on_signals():
    """SIGTERM and SIGHUP as SystemExit (128 + the signal), so that Staging cleans up on the way out."""
    for number in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(number, lambda caught, frame: sys.exit(128 + caught))


class Staging:
    """with Staging(OUT) as folder: write the site into folder; site_folder.replace(OUT, folder) at the end."""

    def __init__(self, out):
        self.out = out
        self.folder = None

    def __enter__(self):
        self.folder = tempfile.mkdtemp(dir=os.path.dirname(self.out), prefix=os.path.basename(self.out) + ".tmp.")
        with open(os.path.join(self.folder, MARKER), "w", encoding="utf-8") as stream:
            stream.write(MARKER_TEXT)
        return self.folder

    def __exit__(self, *exc):
        if os.path.lexists(self.folder):
            shutil.rmtree(self.folder, ignore_errors=True)
        return False


def replace(out, staging):
    """Puts the staging folder in OUT's place (OUT checked again first); the old site is moved aside
    to a fresh folder and removed only after the new one is in place."""
    check_out(out)
    if not os.path.lexists(out):
        os.replace(staging, out)
        return
    old = tempfile.mkdtemp(dir=os.path.dirname(out), prefix=os.path.basename(out) + ".old.")
    try:
        os.replace(out, old)  # onto the fresh empty folder: allowed for folders
    except OSError:
        os.rmdir(old)
        raise
    try:
        os.replace(staging, out)
    except OSError:
        os.replace(old, out)
        raise
    shutil.rmtree(old, ignore_errors=True)
