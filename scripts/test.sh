#!/usr/bin/env bash
# Installs what is missing, builds and runs the whole test suite through ctest.
#   scripts/test.sh [ctest options...]
# One line per stage; the full output of the set-up and the build is in build/build.log, the
# tests' in build/test.log.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/stages.sh
stage_log build/build.log
stage setup bash scripts/setup.sh
stage configure cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
stage build cmake --build build -j"$(nproc)"
# `import torslip` for /usr/bin/python3 (docs/PYTHON.md)
stage python bash scripts/install_python.sh
stage_log build/test.log
jobs="$(nproc)"
stage tests bash -c 'cd build && ctest --output-on-failure -j"$0" "${@}"' "$jobs" "$@"
grep -E '^[0-9]+% tests passed' build/test.log | sed 's/^/           /'
