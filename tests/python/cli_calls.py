"""The build's `wsd` command (WSD_BINARY) and the source tree's robot files (WSD_SOURCE_DIR), as the
tests of this folder call and compare against them."""
import os
import subprocess

BINARY = os.environ["WSD_BINARY"]
SOURCE = os.environ["WSD_SOURCE_DIR"]
PANDA = os.path.join(SOURCE, "configs", "robots", "panda.yaml")
UR10E_URDF = os.path.join(SOURCE, "configs", "robots", "ur10e.urdf")
CLI_ERROR = "wsd: error: "


def cli(*arguments):
    return subprocess.run([BINARY, *arguments], capture_output=True, text=True)


def cli_error(*arguments):
    """The CLI's one-line message for bad input (exit code 2), without its prefix."""
    result = cli(*arguments)
    assert result.returncode == 2, result.stderr
    line = result.stderr.strip()
    assert line.startswith(CLI_ERROR) and "\n" not in line, line
    return line[len(CLI_ERROR):]
