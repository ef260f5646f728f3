#!/usr/bin/env bash
# Installs the Debian 12 packages that torslip's build, tests and plots need,
# only those that are missing; silent when everything is already there.
set -euo pipefail

PACKAGES=(
  cmake g++ make pkg-config            # build
  libeigen3-dev libsundials-dev libhdf5-dev libyaml-cpp-dev libfftw3-dev libcli11-dev  # libraries
  googletest libgtest-dev              # tests
  clang libclang-rt-14-dev             # the scene-parser fuzzer (libFuzzer)
  clang-format universal-ctags         # the code-shape check (scripts/check_shape.sh)
  python3 python3-matplotlib python3-h5py python3-numpy  # plots
  python3-dev pybind11-dev python3-pybind11 python3-yaml python3-pandas python3-pytest python3-distributed  # the Python module
  python3-scipy                        # the fatigue tests' independent checks (python/tests/test_fatigue.py)
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >/dev/null
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
