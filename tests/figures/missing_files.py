"""Every figure script given a folder that is not its experiment's results folder (an empty one, and
a missing one) exits 2 with one line on stderr naming the folder or the missing file, and writes nothing.
Usage: missing_files.py SCRATCH_DIR PLOTTING_DIR"""
import os
import shutil
import subprocess
import sys

scratch, plotting = (os.path.abspath(path) for path in sys.argv[1:3])
shutil.rmtree(scratch, ignore_errors=True)
empty = os.path.join(scratch, "empty")
os.makedirs(empty)
env = {"PATH": "/usr/bin:/bin", "MPLBACKEND": "Agg", "MPLCONFIGDIR": os.path.join(scratch, "mplconfig")}
scripts = sorted(name for name in os.listdir(plotting)
                 if name.endswith(".py") and name not in ("pass_common.py", "results_folder.py"))
problems = []
for script in scripts:
    for folder, named in ((empty, empty + "/"), (os.path.join(scratch, "missing"), "missing")):
        done = subprocess.run(["/usr/bin/python3", os.path.join(plotting, script), folder], env=env,
                              capture_output=True, text=True)
        lines = done.stderr.splitlines()
        if done.returncode != 2 or len(lines) != 1 or named not in lines[0] or done.stdout:
            problems.append(f"{script} {folder}: exit {done.returncode}, stderr {done.stderr!r}")
    if os.listdir(empty):
        problems.append(f"{script} wrote {os.listdir(empty)} into the empty folder")
if problems:
    sys.exit("\n".join(problems))
print(f"{len(scripts)} scripts refuse an empty and a missing folder on one line")
