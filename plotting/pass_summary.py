"""The PASS table from a `wsd plan` results folder's rows.csv: per objective the runs that reached
the goal and the medians of the path measures (over the reached runs) and of the planning time
(over all runs), then the paper's comparison of the first j1 and the first j2 objective, seed by
seed: median J2(P_j1) / J2(P_j2), J1(P_j1) / J1(P_j2) and time(j2) / time(j1).
Usage: /usr/bin/python3 plotting/pass_summary.py RESULTS_DIR [--out DIR]   -> the table on stdout
and DIR/pass_summary.json (the medians and ratios)."""
import json
import math
import os
import statistics

from results_folder import arguments, read_rows

args = arguments(__doc__)
runs = read_rows(args.results)
objectives = list(dict.fromkeys(r["objective"] for r in runs))
fields = ["J1", "J2", "J2_integral", "mean_density", "mean_manipulability", "mean_radius", "planning_time_s"]


def median(values):
    values = [float(v) for v in values if v != "" and math.isfinite(float(v))]
    return statistics.median(values) if values else None


table = {}
print(f"{'objective':<14}{'reached':>9}" + "".join(f"{f:>22}" for f in fields))
for name in objectives:
    mine = [r for r in runs if r["objective"] == name]
    reached = [r for r in mine if r["reached"] == "1"]
    row = {f: median(r[f] for r in (mine if f == "planning_time_s" else reached)) for f in fields}
    row["reached"] = len(reached)
    row["runs"] = len(mine)
    table[name] = row
    print(f"{name:<14}{len(reached):>5}/{len(mine):<3}" +
          "".join(f"{row[f]:>22.4g}" if row[f] is not None else f"{'-':>22}" for f in fields))

result = {"objectives": table}
# An objective's label starts with its registry name ("j2", "j2-integral").
first = {name: next((r["objective"] for r in runs if r["objective"].split("-")[0] == name), None)
         for name in ("j1", "j2")}
if first["j1"] and first["j2"]:
    by_seed = {(r["objective"], r["seed"]): r for r in runs}
    seeds = [r["seed"] for r in runs if r["objective"] == first["j1"]]
    pairs = [(by_seed[(first["j1"], s)], by_seed[(first["j2"], s)]) for s in seeds if (first["j2"], s) in by_seed]
    both = [(a, b) for a, b in pairs if a["reached"] == "1" and b["reached"] == "1"]
    comparison = {
        "j1_objective": first["j1"], "j2_objective": first["j2"],
        "median_J2_ratio_Pj1_over_Pj2": median(float(a["J2"]) / float(b["J2"]) for a, b in both),
        "median_J1_ratio_Pj1_over_Pj2": median(float(a["J1"]) / float(b["J1"]) for a, b in both),
        "median_time_ratio_j2_over_j1": median(float(b["planning_time_s"]) / float(a["planning_time_s"])
                                               for a, b in pairs),
    }
    result["comparison"] = comparison
    print(f"median J2(P_{first['j1']}) / J2(P_{first['j2']}) = {comparison['median_J2_ratio_Pj1_over_Pj2']:.3f}, "
          f"median J1 ratio = {comparison['median_J1_ratio_Pj1_over_Pj2']:.3f} over {len(both)} seeds")
with open(os.path.join(args.out, "pass_summary.json"), "w") as out:
    json.dump(result, out, indent=2)
