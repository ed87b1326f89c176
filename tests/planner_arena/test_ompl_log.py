"""The OMPL benchmark log of a small plan run converts with Debian's ompl_benchmark_statistics, and
the SQLite database it builds (the one Planner Arena reads) holds every supported run with its
status, cost and time and every point of its anytime curve, read back with python3's sqlite3 and
compared with rows.csv. Usage: test_ompl_log.py WSD_BINARY SCRATCH_DIR SOURCE_DIR"""
import csv
import os
import shutil
import sqlite3
import subprocess
import sys

wsd, scratch, source = sys.argv[1:4]
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
config = os.path.join(scratch, "arena.yaml")
with open(config, "w", encoding="utf-8") as f:
    f.write("""kind: plan
robot: ur10e
density: {method: uniform}
task: {space: task-plane, plane_z: 0.4452, start_joints_deg: [0, 0, -15, -75, 90, 225],
       goal: {center: [1.28, 0.17], radius: 0.1}}
scene: {name: column, obstacles: [{type: disc, center: [0.0, 0.0], radius: 0.3}]}
objectives: [{name: j1}, {name: j2, gamma: 0.3}]
planners: rrt-star
budget: {iterations: 400, record_every: 100}
steering: {range: 0.1}
seeds: [1, 2]
artifacts: false
trajectory: {simulate: false}
sweep:
  planners: [rrt-star, lazy-prm-star]
""")
results, logs = os.path.join(scratch, "results"), os.path.join(scratch, "logs")
subprocess.run([wsd, "run", config, "--out", results], check=True, capture_output=True)
subprocess.run(["/usr/bin/python3", os.path.join(source, "tools/planner_arena/ompl_log.py"), results, "--out", logs],
               check=True, capture_output=True)
database = os.path.join(scratch, "benchmark.db")
subprocess.run(["ompl_benchmark_statistics", "-d", database] + sorted(
    os.path.join(logs, name) for name in os.listdir(logs)), check=True, capture_output=True)

with open(os.path.join(results, "rows.csv"), encoding="utf-8") as f:
    rows = list(csv.DictReader(f))
supported = [r for r in rows if r["status"] != "unsupported"]
assert len(rows) == 8 and len(supported) == 6, [r["status"] for r in rows]  # lazy-prm-star: no j2 node form

db = sqlite3.connect(database).cursor()
experiments = dict(db.execute("SELECT id, name FROM experiments"))
assert sorted(experiments.values()) == ["column"], experiments
planners = dict(db.execute("SELECT id, name FROM plannerConfigs"))
found = db.execute("SELECT runs.id, experimentid, plannerid, time, best_cost, solved, status FROM runs").fetchall()
assert len(found) == len(supported), (found, len(supported))
exact = db.execute("SELECT value FROM enums WHERE name = 'status' AND description = 'Exact solution'").fetchone()[0]
for row in supported:
    planner = f"{row['planner']} ({row['objective']})"  # the OMPL planner plus the objective
    matches = [run for run in found if experiments[run[1]] == "column" and planners[run[2]] == planner
               and abs(run[3] - float(row["planning_time_s"])) < 1e-9]
    assert len(matches) == 1, (planner, matches)
    run_id, _, _, _, cost, solved, status = matches[0]
    assert solved == 1 and status == exact, matches[0]
    assert abs(cost - float(row["cost"])) <= 1e-12 * float(row["cost"]), (cost, row["cost"])
    curve = [tuple(map(float, point.split(":"))) for point in row["anytime"].split(";")]
    stored = db.execute("SELECT time, best_cost FROM progress WHERE runid = ? ORDER BY time", (run_id,)).fetchall()
    assert len(stored) == len(curve) and all(abs(a[0] - b[0]) < 1e-12 and abs(a[1] - b[1]) < 1e-12
                                             for a, b in zip(stored, curve)), (stored, curve)
print(f"{len(found)} runs in {len(experiments)} experiments, progress points match rows.csv")
