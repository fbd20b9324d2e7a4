#!/usr/bin/env bash
# Runs check_report.sh on a report that is broken on purpose and passes only when the checker
# fails it (exit status 1) for the expected reason. Exit status 2 (cannot run, e.g. no Chromium)
# is passed through so that a missing browser never counts as a pass.
# Usage: expect_check_failure.sh CHECK_SCRIPT REPORT_DIR EXPECTED_REASON
set -u
[ $# -eq 3 ] || { echo "usage: $0 CHECK_SCRIPT REPORT_DIR EXPECTED_REASON" >&2; exit 2; }
output=$(bash "$1" "$2" 2>&1)
status=$?
printf '%s\n' "$output"
case $status in
    1) ;;
    0) echo "expect_check_failure: the checker accepted a broken report" >&2; exit 1 ;;
    *) exit "$status" ;;
esac
case $output in
    *"$3"*) echo "expect_check_failure: OK, rejected for: $3" ;;
    *) echo "expect_check_failure: rejected, but not for: $3" >&2; exit 1 ;;
esac
