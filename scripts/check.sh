#!/usr/bin/env bash
# CI's checks beyond the test suite: the code's shape (scripts/check_shape.sh), and a build of the
# project with warnings as errors under AddressSanitizer and UndefinedBehaviorSanitizer whose unit
# tests (ctest -L unit) must pass. The checking build is generic (no -march=native), the code any
# x86-64 machine runs; GCC 12's false positives inside its own headers (AVX-512 intrinsics inlined
# from Eigen, std::string's copies) are silenced where they arise in either build
# (cmake/gcc12_header_warnings.hpp).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/check_shape.sh
start=$(date +%s)
cmake -S . -B build-check -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DTORSLIP_NATIVE=OFF -DTORSLIP_WERROR=ON -DTORSLIP_SANITIZE=ON >/dev/null
cmake --build build-check -j"$(nproc)" >/dev/null
built=$(date +%s)
cd build-check
# Left out: the plot script (Python), and the two cases that run the program under `ulimit -v`:
# AddressSanitizer reserves terabytes of address space at start, which such a limit refuses.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest -L unit -E 'plot_smoke|BadInput.LeadingCommaDoesNotHang|BadInput.DenseGridTooLargeForMemory' \
  --output-on-failure -j"$(nproc)"
echo "check: sanitizer build $((built - start)) s, its unit tests $(($(date +%s) - built)) s"
