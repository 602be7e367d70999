# Shared helpers of the end-to-end CLI tests (tests/cli/*.sh). Not a test itself (not *.sh).
# Every script is run as: bash script.sh <periodmatrix binary> <shared dir> <tests/data dir>
# and exits 0 (pass), 77 (skipped) or anything else (fail).
set -u

PM="${1:?usage: bash script.sh <periodmatrix binary> <shared dir> <tests/data dir>}"
SHARED="${2:?}"
DATA="${3:?}"
PY=/usr/bin/python3
[ -x "$PY" ] || PY=python3
ERROR_HPP="$DATA/../../lib/core/error.hpp"

WORK="$(mktemp -d "${TMPDIR:-/tmp}/pm_cli.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT

FAILURES=0
fail() {
  echo "FAIL: $*" >&2
  FAILURES=$((FAILURES + 1))
}
pass() { echo "ok: $*"; }
finish() {
  if [ "$FAILURES" -ne 0 ]; then
    echo "$FAILURES failure(s)" >&2
    exit 1
  fi
  exit 0
}
skip() {
  echo "SKIPPED: $*"
  exit 77
}

# run NAME ARGS...: runs the binary, stdout in $WORK/NAME.out, stderr in $WORK/NAME.err, status in $RC.
run() {
  local name="$1"
  shift
  "$PM" "$@" >"$WORK/$name.out" 2>"$WORK/$name.err"
  RC=$?
}

# The numeric value of an ErrorCode enumerator, read from lib/core/error.hpp (so the tests follow
# the header, not a copy of it).
code_of() {
  "$PY" - "$ERROR_HPP" "$1" <<'EOF'
import re, sys
text = open(sys.argv[1]).read()
m = re.search(r'\b' + re.escape(sys.argv[2]) + r'\s*=\s*(\d+)\s*,', text)
print(m.group(1) if m else "NOT_IN_ERROR_HPP")
EOF
}

# expect_status NAME WANT: checks $RC against WANT (a number).
expect_status() {
  if [ "$RC" -ne "$2" ]; then
    fail "$1: exit status $RC, expected $2; stderr: $(head -c 600 "$WORK/$1.err")"
    return 1
  fi
  return 0
}

# pycheck NAME SCRIPT ARGS...: runs a Python check script (stdin) with ARGS; a non-zero exit or
# an AssertionError fails the test NAME and shows the message.
pycheck() {
  local name="$1"
  shift
  local msg
  if msg="$("$PY" - "$@" 2>&1)"; then
    pass "$name"
  else
    fail "$name: $msg"
  fi
}
