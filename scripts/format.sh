#!/usr/bin/env bash
# Formats every tracked C++ file with the project's .clang-format (Debian's clang-format 14).
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files '*.cpp' '*.hpp' | xargs clang-format -i
