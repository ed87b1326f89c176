"""Writes meta.json of a bench run (scripts/bench.sh), and in instruction mode workloads.json.

meta.json: mode, commit, dirty, date, load_average (1, 5, 15 minutes, at the end of the run),
load_samples (the 1-minute load average before each session or round and at the end), cpu,
cores, threads, repetitions, sessions (the rounds of a paired run), filter, build_type,
compiler, flags (the code-generation flags of the library's compile commands), libraries (Debian
versions of the libraries the measured code links), toolchain (an id of compiler + flags +
libraries: instruction counts are only comparable within one toolchain) and, in instruction mode,
valgrind; in a paired run pairing ({"id": one id for both runs, "role": "baseline" or
"current"}) and plan ({case: {"iteration_seconds" of the pilot, "repetitions", "min_time",
"warmup"}}, see case_plan.py; "repetitions" is then null unless --repetitions fixed it). workloads.json holds the counts in Google Benchmark's JSON form, one "iteration" row
per case and repetition with the count in "instructions".
"""

import argparse
import datetime
import glob
import hashlib
import json
import os
import re
import shlex
import subprocess

LIBRARIES = ["libceres-dev", "libompl-dev", "libnlopt-cxx-dev", "libeigen3-dev", "libbenchmark-dev", "libc6"]


def cmake_cache(build):
    values = {}
    with open(os.path.join(build, "CMakeCache.txt"), encoding="utf-8") as cache:
        for line in cache:
            match = re.match(r"^([A-Za-z_0-9]+):[A-Z]+=(.*)$", line.strip())
            if match:
                values[match.group(1)] = match.group(2)
    return values


def compiler(build, cache):
    found = glob.glob(os.path.join(build, "CMakeFiles", "*", "CMakeCXXCompiler.cmake"))
    ident = version = "unknown"
    if found:
        text = open(found[0], encoding="utf-8").read()
        ident = re.search(r'set\(CMAKE_CXX_COMPILER_ID "([^"]*)"\)', text).group(1)
        version = re.search(r'set\(CMAKE_CXX_COMPILER_VERSION "([^"]*)"\)', text).group(1)
    path = cache.get("CMAKE_CXX_COMPILER", "c++")
    banner = subprocess.run([path, "--version"], capture_output=True, text=True).stdout.splitlines()
    return {"id": ident, "version": version, "path": path, "banner": banner[0] if banner else ""}


def codegen_flags(build):
    """The flags that shape generated code (-O, -m, -f, -std, -D but not the -DWSD_ build info) of a
    library source file. -g is not one: GCC emits the same code with and without debug information
    (the instruction build has it for the gate's file:line attribution)."""
    with open(os.path.join(build, "compile_commands.json"), encoding="utf-8") as commands:
        entries = json.load(commands)
    library = [e for e in entries if "/src/wsd/" in e["file"]]
    if not library:
        return []
    words = shlex.split(library[0]["command"])[1:]
    flags = []
    for word in words:
        if re.match(r"^-(O|m|f|std=|D)", word) and not word.startswith("-DWSD_") and word not in flags:
            flags.append(word)
    return flags


def library_versions():
    versions = {}
    for package in LIBRARIES:
        result = subprocess.run(["dpkg-query", "-W", "-f=${Version}", package], capture_output=True, text=True)
        versions[package] = result.stdout.strip() if result.returncode == 0 else "absent"
    return versions


def cpu_model():
    with open("/proc/cpuinfo", encoding="utf-8") as info:
        for line in info:
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return "unknown"


def write_workloads(staging, meta):
    rows = []
    with open(os.path.join(staging, "counts.txt"), encoding="utf-8") as counts:
        for line in counts:
            name, repetition, count = line.split()
            rows.append({"name": name, "run_name": name, "run_type": "iteration",
                         "repetition_index": int(repetition), "instructions": int(count)})
    os.remove(os.path.join(staging, "counts.txt"))
    with open(os.path.join(staging, "workloads.json"), "w", encoding="utf-8") as out:
        json.dump({"context": {"toolchain": meta["toolchain"]}, "benchmarks": rows}, out, indent=1)
        out.write("\n")


def read_plan(path):
    """The per-case plan of a paired run from bench.sh's plan.tsv (removed once read)."""
    plan = {}
    with open(path, encoding="utf-8") as stream:
        for line in stream:
            case, seconds, repetitions, min_time, warmup = line.rstrip("\n").split("\t")
            plan[case] = {"iteration_seconds": float(seconds), "repetitions": int(repetitions),
                          "min_time": float(min_time), "warmup": float(warmup)}
    os.remove(path)
    return plan


def main():
    parser = argparse.ArgumentParser()
    for name in ["mode", "build", "commit", "dirty", "repetitions", "sessions", "filter", "staging"]:
        parser.add_argument("--" + name, required=True)
    parser.add_argument("--pairing")
    parser.add_argument("--role", choices=["baseline", "current"])
    args = parser.parse_args()
    cache = cmake_cache(args.build)
    meta = {
        "mode": args.mode,
        "commit": args.commit,
        "dirty": args.dirty == "true",
        "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ"),
        "load_average": [round(load, 2) for load in os.getloadavg()],
        "cpu": cpu_model(),
        "cores": os.cpu_count(),
        "threads": os.environ.get("WSD_THREADS", ""),
        "repetitions": int(args.repetitions) or None,
        "sessions": int(args.sessions) if args.mode == "time" else 1,
        "filter": args.filter,
        "build_type": cache.get("CMAKE_BUILD_TYPE", ""),
        "compiler": compiler(args.build, cache),
        "flags": codegen_flags(args.build),
        "libraries": library_versions(),
    }
    loads = os.path.join(args.staging, "load.txt")
    if os.path.isfile(loads):
        with open(loads, encoding="utf-8") as stream:
            meta["load_samples"] = [float(line) for line in stream if line.strip()]
        os.remove(loads)
    if args.pairing:
        meta["pairing"] = {"id": args.pairing, "role": args.role}
        meta["plan"] = read_plan(os.path.join(args.staging, "plan.tsv"))
    key = json.dumps([meta["compiler"]["id"], meta["compiler"]["version"], meta["flags"], meta["libraries"]])
    meta["toolchain"] = "%s-%s-%s" % (meta["compiler"]["id"].lower(), meta["compiler"]["version"],
                                      hashlib.sha1(key.encode()).hexdigest()[:8])
    if args.mode == "instructions":
        banner = subprocess.run(["valgrind", "--version"], capture_output=True, text=True).stdout.strip()
        meta["valgrind"] = banner
        write_workloads(args.staging, meta)
    with open(os.path.join(args.staging, "meta.json"), "w", encoding="utf-8") as out:
        json.dump(meta, out, indent=1, sort_keys=True)
        out.write("\n")


if __name__ == "__main__":
    main()
