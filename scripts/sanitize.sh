#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (docs/limits.md,
# "Sanitizers"): the clang build of scripts/asan-configure.sh (shared with scripts/fuzz.sh), every
# finding fatal, then every ctest test but the few that do not exercise instrumented code (see
# `excluded` below). Extra arguments go to ctest (e.g. -R CutRange).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/asan-configure.sh
cmake --build "$asan_build_dir" -- -j"$(nproc)"
# detect_leaks: every leak is a finding; halt_on_error: the first report fails the test.
# scripts/lsan.supp: leaks of Debian's libraries (each with its reason).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=0:strict_string_checks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Not run here (scripts/test.sh runs them): install_consumer builds a separate project against the
# installed libraries (packaging); gate.* test the Python gate tooling and the instruction-count
# bench build; python_module loads the module into the uninstrumented interpreter, which cannot
# host the ASan runtime. None of them runs instrumented code of its own.
excluded='^(install_consumer|python_module|gate[.])'
ctest --test-dir "$asan_build_dir" --output-on-failure -j"$(nproc)" -E "$excluded" "$@"
