#!/usr/bin/env bash
# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: configures the one AddressSanitizer +
# UndefinedBehaviorSanitizer build both use, in ${WSD_ASAN_BUILD_DIR:-build-asan} (docs/limits.md,
# "Sanitizers"): clang (libFuzzer needs it), WSD_BUILD_FUZZ=ON, which instruments every library,
# test and tool with -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all, -O1 and
# line tables only (all a sanitizer's stack trace needs; several times cheaper to build than -O2 -g),
# tests on (each may take 30 min instead of 5: the slowest, a brute-force IK count, takes over 5),
# no benchmarks. One build for both stages: CI compiles the instrumented libraries once. The options
# are given at every configure, so a folder configured by an older script gets them.
asan_build_dir=${WSD_ASAN_BUILD_DIR:-build-asan}
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1
CXX=clang++ cmake -S . -B "$asan_build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
  -DWSD_BUILD_FUZZ=ON -DWSD_BUILD_TESTS=ON -DWSD_BUILD_BENCH=OFF -DWSD_TEST_TIMEOUT=1800 >/dev/null
