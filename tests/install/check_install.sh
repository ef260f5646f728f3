#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then tests/install/consumer built against it with
# find_package(torslip) and run.   check_install.sh BUILD_DIR CMAKE CXX
set -euo pipefail
build="$1" cmake="$2" cxx="$3"
prefix="$(mktemp -d)"
trap 'rm -rf "$prefix"' EXIT
"$cmake" --install "$build" --prefix "$prefix/usr" >/dev/null
test -f "$prefix/usr/lib/cmake/torslip/torslipConfig.cmake"
test -f "$prefix/usr/include/torslip/run/simulation.hpp"
"$cmake" -S tests/install/consumer -B "$prefix/build" -DCMAKE_PREFIX_PATH="$prefix/usr" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release >/dev/null
"$cmake" --build "$prefix/build" >/dev/null
"$prefix/build/consumer"
