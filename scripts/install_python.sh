#!/usr/bin/env bash
# Puts build/'s Python module on the path of the interpreter it was built for (Debian's
# /usr/bin/python3): a file torslip.pth naming build/python in that interpreter's site folder,
# /usr/local/lib/python3.X/dist-packages when it can be written (root), else the user's own.
# Run by scripts/run.sh and scripts/test.sh; quiet when there is no module (no pybind11).
set -euo pipefail
cd "$(dirname "$0")/.."
dir="$(pwd)/build/python"
[ -f "$dir/interpreter.txt" ] && [ -n "$(ls "$dir"/torslip/_core*.so 2>/dev/null)" ] || exit 0
python="$(cat "$dir/interpreter.txt")"
site="$("$python" - <<'PY'
import os, site
# The system site folder under /usr/local where it is writable, else the user's site folder.
for folder in [p for p in site.getsitepackages() if p.startswith("/usr/local/")] + [site.getusersitepackages()]:
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError:
        continue
    if os.access(folder, os.W_OK):
        print(folder)
        break
PY
)"
if [ -z "$site" ]; then
  echo "install_python: no writable site folder for $python; use PYTHONPATH=$dir" >&2
  exit 0
fi
if [ "$(cat "$site/torslip.pth" 2>/dev/null)" != "$dir" ]; then
  echo "$dir" >"$site/torslip.pth"
  echo "install_python: $python imports torslip from $dir (via $site/torslip.pth)" >&2
fi
