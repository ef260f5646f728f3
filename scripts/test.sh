#!/usr/bin/env bash
# Installs what is missing, builds and runs the whole test suite through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
bash scripts/install_python.sh  # `import torslip` for /usr/bin/python3 (docs/PYTHON.md)
cd build
ctest --output-on-failure -j"$(nproc)" "$@"
