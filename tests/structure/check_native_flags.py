"""The ABI-safe build (docs/architecture.md, "Build"): in this build tree's compile_commands.json,
-march=native appears only on the native kernels (src/wsd/kernels, tests/kernels) and, when the
build is native, on every one of them; no kernel source includes Eigen.

usage: check_native_flags.py BUILD_DIR SOURCE_DIR NATIVE(ON|OFF)"""
import json
import pathlib
import re
import sys


def main():
    build, source, native = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]).resolve(), sys.argv[3]
    kernel_folders = [source / "src/wsd/kernels", source / "tests/kernels"]
    problems = []
    for entry in json.loads((build / "compile_commands.json").read_text()):
        path = pathlib.Path(entry["file"]).resolve()
        is_kernel = any(folder in path.parents for folder in kernel_folders)
        has_native = "-march=native" in entry["command"].split()
        portable_copy = "wsd_portable_math_tests" in entry["command"]  # the unfused path on purpose
        if has_native and not is_kernel:
            problems.append(f"{path.relative_to(source)}: -march=native outside src/wsd/kernels")
        if is_kernel and not portable_copy and has_native != (native.upper() in ("ON", "1", "TRUE")):
            problems.append(f"{path.relative_to(source)}: -march=native {'missing' if not has_native else 'set'} with WSD_NATIVE={native}")
    for kernel in sorted((source / "src/wsd/kernels").iterdir()):
        if kernel.suffix in (".h", ".cc") and re.search(r"#include\s*[<\"]Eigen", kernel.read_text()):
            problems.append(f"{kernel.relative_to(source)}: includes Eigen")
    for problem in problems:
        print(problem)
    if problems:
        sys.exit(1)
    print("native flags: kernels only")


if __name__ == "__main__":
    main()
