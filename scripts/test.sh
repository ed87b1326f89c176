#!/usr/bin/env bash
# The test command: installs what is missing, configures and builds (Release, tests on), then
# runs every test with ctest.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
ctest --test-dir "${WSD_BUILD_DIR:-build}" --output-on-failure -j"$(nproc)" "$@"
