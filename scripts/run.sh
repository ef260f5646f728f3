#!/usr/bin/env bash
# Installs what is missing, builds Release and runs a scene (default: configs/lubkin.yaml).
#   scripts/run.sh [CONFIG] [torslip run options...]
# One line per stage; the full output of the set-up and the build is in build/build.log.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/stages.sh
stage_log build/build.log
stage setup bash scripts/setup.sh
stage configure cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
stage build cmake --build build -j"$(nproc)" --target torslip
# The Python module too, where pybind11 is there (docs/PYTHON.md).
if [ -f build/python/interpreter.txt ]; then
  stage python bash -c 'cmake --build build -j"$(nproc)" --target torslip_python_core && bash scripts/install_python.sh'
fi
config="${1:-configs/lubkin.yaml}"
[ $# -gt 0 ] && shift
mkdir -p outputs
echo "run        build/torslip run $config${*:+ $*}"
exec build/torslip run "$config" "$@"
