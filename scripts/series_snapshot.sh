#!/usr/bin/env bash
# Runs every scene in configs/ with a given torslip binary and keeps each one's CSV series in a
# folder, so that two builds (before and after a change) can be compared with
# scripts/compare_series.py. Scenes that do not finish within the time limit (the extreme
# scenes meant to be refused or to run long) are listed as skipped.
#   scripts/series_snapshot.sh BINARY OUTDIR [SECONDS]
set -uo pipefail
cd "$(dirname "$0")/.."
bin=$1 out=$2 limit=${3:-60}
mkdir -p "$out"
for scene in configs/*.yaml configs/*/*.yaml; do
  name=$(echo "${scene#configs/}" | tr '/' '_')
  name=${name%.yaml}
  timeout "$limit" "$bin" run "$scene" -o "$out/$name.h5" --csv "$out/$name.csv" --quiet \
    >/dev/null 2>"$out/$name.err"
  echo "$name $?" >>"$out/status.txt"
done
