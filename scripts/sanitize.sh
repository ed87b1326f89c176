#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer: a separate
# RelWithDebInfo build in ${WSD_ASAN_BUILD_DIR:-build-asan} (no benchmarks; line tables only, -g1,
# which is all the sanitizers' stack traces need and compiles much faster than -g), every finding
# fatal (-fno-sanitize-recover), then every ctest test. Extra arguments go to ctest (e.g. -R CutRange).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build_dir=${WSD_ASAN_BUILD_DIR:-build-asan}
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DWSD_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" >/dev/null
else
  cmake "$build_dir" >/dev/null
fi
cmake --build "$build_dir" -- -j"$(nproc)"
# detect_leaks: every leak is a finding; halt_on_error: the first report fails the test.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=0:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" "$@"
