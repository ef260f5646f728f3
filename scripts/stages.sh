# Sourced by scripts/run.sh and scripts/test.sh: each stage prints one line, its output goes to a
# log under build/, and a failing stage shows the log's last lines and stops the script.
#   stage_log FILE         start the log FILE (emptied)
#   stage NAME CMD...      run CMD with stdout and stderr appended to the log
STAGE_LOG=""

stage_log() {
  STAGE_LOG="$1"
  mkdir -p "$(dirname "$STAGE_LOG")"
  : >"$STAGE_LOG"
}

stage() {
  local name="$1" start status
  shift
  start=$(date +%s)
  printf '%-10s ' "$name"
  echo "=== $name: $*" >>"$STAGE_LOG"
  set +e
  "$@" >>"$STAGE_LOG" 2>&1
  status=$?
  set -e
  local took=$(($(date +%s) - start))
  if [ "$status" -ne 0 ]; then
    echo "FAILED after $took s (exit $status); the last lines of $STAGE_LOG:"
    tail -n 40 "$STAGE_LOG" | sed 's/^/  | /'
    # A parallel build may print its first error far above the end: show where the errors start.
    local errors
    errors=$(sed -n "/^=== $name: /,\$p" "$STAGE_LOG" | tail -n +2 | grep -m 10 -E ': (fatal )?error:' || true)
    if [ -n "$errors" ]; then
      echo "the first errors:"
      echo "$errors" | sed 's/^/  | /'
    fi
    exit "$status"
  fi
  local warnings=0
  if [ "$name" = build ] || [ "$name" = python ]; then
    warnings=$(sed -n "/^=== $name: /,\$p" "$STAGE_LOG" | tail -n +2 | grep -c 'warning:' || true)
  fi
  if [ "$warnings" -gt 0 ]; then
    echo "done in $took s, $warnings compiler warning(s): grep -n warning: $STAGE_LOG"
  else
    echo "done in $took s"
  fi
}
