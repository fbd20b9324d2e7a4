#!/usr/bin/env bash
# tests/tools/expect_run.sh EXIT REGEX -- COMMAND [ARGS...]
#
# Runs COMMAND and passes only if it exits with EXIT ("nonzero" for any failure) and its stdout
# and stderr together match the extended regular expression REGEX. CTest's
# PASS_REGULAR_EXPRESSION alone ignores the exit code; this checks both.
set -uo pipefail
[ $# -ge 4 ] && [ "$3" = "--" ] || { echo "usage: $0 EXIT REGEX -- COMMAND [ARGS...]" >&2; exit 2; }
want=$1 regex=$2
shift 3
out=$("$@" 2>&1)
got=$?
printf '%s\n' "$out"
if [ "$want" = nonzero ]; then
    [ "$got" -ne 0 ] || { echo "expect_run: exited 0, expected a failure" >&2; exit 1; }
else
    [ "$got" -eq "$want" ] || { echo "expect_run: exited $got, expected $want" >&2; exit 1; }
fi
printf '%s\n' "$out" | grep -Eq -- "$regex" ||
    { echo "expect_run: the output does not match: $regex" >&2; exit 1; }
