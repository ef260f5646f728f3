#!/usr/bin/env bash
# The shape the code holds itself to, checked from the tracked files:
#   - every C++ file is formatted as .clang-format says (clang-format 14);
#   - no function longer than 80 lines and no file longer than 500 lines in src/ and apps/;
#   - no source or doc cites a contract outside the repository (docs/SCENE.md and docs/OUTPUT.md are it).
# Prints what breaks a rule and exits 1 if anything does.
set -uo pipefail
cd "$(dirname "$0")/.."
status=0

cxx=$(git ls-files '*.cpp' '*.hpp')
if ! clang-format --dry-run --Werror $cxx 2>/tmp/torslip_format.$$; then
  echo "check_shape: files not formatted (run scripts/format.sh):"
  grep -o '^[^:]*\.[ch]pp' /tmp/torslip_format.$$ | sort -u | sed 's/^/  /'
  status=1
fi
rm -f /tmp/torslip_format.$$

code=$(git ls-files 'src/*.cpp' 'src/*.hpp' 'apps/*.cpp' 'apps/*.hpp')
long=$(ctags --languages=C++ --kinds-C++=f --fields=+ne -x --_xformat='%{end} %{line} %{input}:%{line} %{name}' $code \
  | awk '$1 != "" && $2 != "" && ($1 - $2 + 1) > 80 { printf "  %s %s (%d lines)\n", $3, $4, $1 - $2 + 1 }')
if [ -n "$long" ]; then
  echo "check_shape: functions over 80 lines:"
  echo "$long"
  status=1
fi
big=$(wc -l $code | awk '$2 != "total" && $1 > 500 { printf "  %s (%d lines)\n", $2, $1 }')
if [ -n "$big" ]; then
  echo "check_shape: files over 500 lines:"
  echo "$big"
  status=1
fi

cites=$(git grep -l -e 'INTERFACE\.md' -e '\.\./shared/' -- . ':!scripts/check_shape.sh')
if [ -n "$cites" ]; then
  echo "check_shape: files citing a document outside the repository:"
  echo "$cites" | sed 's/^/  /'
  status=1
fi

[ $status -eq 0 ] && echo "check_shape: formatted; no function over 80 lines and no file over 500 in src/ and apps/; no outside citation"
exit $status
