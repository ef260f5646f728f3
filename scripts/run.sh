#!/usr/bin/env bash
# Installs what is missing, builds Release and runs a scene (default: configs/lubkin.yaml).
#   scripts/run.sh [CONFIG] [torslip run options...]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target torslip >/dev/null
# The Python module too, where pybind11 is there (docs/PYTHON.md).
if [ -f build/python/interpreter.txt ]; then
  cmake --build build -j"$(nproc)" --target torslip_python_core >/dev/null
  bash scripts/install_python.sh
fi
config="${1:-configs/lubkin.yaml}"
[ $# -gt 0 ] && shift
mkdir -p outputs
exec build/torslip run "$config" "$@"
