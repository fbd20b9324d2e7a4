#!/usr/bin/env bash
# Opens REPORT_DIR/index.html in headless Chromium and checks, in the DOM after the page's script
# ran, that:
#   - the script finished (<body data-ready="1">) without errors (no data-script-errors);
#   - nothing injected ran (no data-pwned, which the test markup sets);
#   - the injected markup did not become elements (no live <img src="x"> or pwned <script>).
# Usage: check_report.sh REPORT_DIR
# Environment: CHROMIUM overrides the browser binary (default: chromium on PATH).
# Exit status: 0 ok, 1 a check failed, 2 cannot run (usage, no index.html, no Chromium).
set -u

fail() { echo "check_report: FAIL: $*" >&2; exit 1; }
cannot() { echo "check_report: ERROR: $*" >&2; exit 2; }

[ $# -eq 1 ] || cannot "usage: $0 REPORT_DIR"
report_dir=$1
[ -d "$report_dir" ] || cannot "no such directory: $report_dir"
index=$(cd "$report_dir" && pwd)/index.html
[ -f "$index" ] || cannot "no index.html in $report_dir"

chromium=${CHROMIUM:-$(command -v chromium || true)}
if [ -z "$chromium" ] || [ ! -x "$chromium" ]; then
    cannot "Chromium not found: install Debian's 'chromium' package or set CHROMIUM=/path/to/chromium"
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A plain absolute path: Chromium turns it into a correctly encoded file:// URL itself.
# No sandbox: CI runs as root in a container, where Chromium's sandbox cannot start.
timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --disable-dev-shm-usage --user-data-dir="$work/profile" --virtual-time-budget=5000 \
    --dump-dom "$index" >"$work/dom.html" 2>"$work/chromium.log"
status=$?
if [ $status -ne 0 ] || ! grep -q '<body' "$work/dom.html"; then
    tail -n 20 "$work/chromium.log" >&2
    cannot "Chromium exited with status $status without a DOM for $index"
fi

body=$(grep -o '<body[^>]*>' "$work/dom.html" | head -n 1)
echo "check_report: $index: $body"
case $body in *'data-script-errors='*) fail "script errors: $body" ;; esac
case $body in *'data-pwned'*) fail "injected markup ran: $body" ;; esac
case $body in *'data-ready="1"'*) ;; *) fail "the page script did not finish (no data-ready=\"1\")" ;; esac
if grep -q -e '<img src="x"' -e '<script>document.body.dataset.pwned' "$work/dom.html"; then
    fail "injected markup became live elements in the DOM"
fi
echo "check_report: OK"
