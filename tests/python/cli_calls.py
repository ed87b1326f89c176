"""The build's `wsd` command (WSD_BINARY) and the source tree's robot files (WSD_SOURCE_DIR), as the
tests of this folder call and compare against them."""
import os
import subprocess
import sys
import threading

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


def calls_beside(call, step=lambda: None):
    """(call's result, how many times a second thread ran `step` while call was in flight). Under a
    huge switch interval the main thread is never made to hand the GIL over (the second thread
    blocks briefly after each step, handing it back), so the count is above 0 only if call releases
    the GIL; held, it is 0. No timing: the count is the evidence."""
    calls = [0]
    started, stop = threading.Event(), threading.Event()

    def second():
        started.set()
        while not stop.is_set():
            step()
            calls[0] += 1
            stop.wait(0.0001)

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    thread = threading.Thread(target=second)
    try:
        thread.start()
        started.wait()
        before = calls[0]
        result = call()
        during = calls[0] - before
    finally:
        stop.set()
        thread.join()
        sys.setswitchinterval(old)
    return result, during
