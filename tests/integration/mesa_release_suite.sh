#!/usr/bin/env bash
# tests/integration/mesa_release_suite.sh GLASSAY PREFIX VERSION DRIVER BACKEND BASELINE OUT
#
# The whole suite on one driver of a Mesa release unpacked by scripts/mesa-prefix.sh into
# PREFIX: it must meet that driver's baseline exactly (exit 0), and results.json must show that
# the run really used that release and driver (a prefix the dynamic loader silently bypassed
# would run the system's Mesa instead). Exit 77 (skipped) when PREFIX was not made, which is
# what the prefix test leaves behind when the archive cannot be reached.
set -euo pipefail
[ $# -eq 7 ] || { echo "usage: $0 GLASSAY PREFIX VERSION DRIVER BACKEND BASELINE OUT" >&2; exit 2; }
glassay=$1 prefix=$2 version=$3 driver=$4 backend=$5 baseline=$6 out=$7
root=$(cd "$(dirname "$0")/../.." && pwd)

if [ ! -f "$prefix/env" ]; then
    echo "skipped: no Mesa $version prefix in $prefix (test mesa-$version.prefix could not make it)"
    exit 77
fi
"$root/scripts/mesa-prefix.sh" --check "$prefix"
# shellcheck disable=SC1091
. "$prefix/env"
[ "$GLASSAY_MESA_VERSION" = "$version" ] ||
    { echo "$prefix holds Mesa $GLASSAY_MESA_VERSION, not $version" >&2; exit 1; }

rm -rf "$out"
status=0
GALLIUM_DRIVER=$driver "$glassay" run --backend "$backend" --jobs 2 --images failing \
    --out "$out" --baseline "$baseline" || status=$?
[ -f "$out/results.json" ] || { echo "no results.json in $out (glassay exited $status)" >&2; exit 1; }
# The environment the run recorded: the release in GL_VERSION, the driver in GL_RENDERER.
grep -Eq "\"gl_version\": \"[^\"]*Mesa $version" "$out/results.json" ||
    { echo "the run did not use Mesa $version: $(grep -m1 '"gl_version"' "$out/results.json")" >&2; exit 1; }
grep -Eq "\"gl_renderer\": \"[^\"]*$driver" "$out/results.json" ||
    { echo "the run did not use $driver: $(grep -m1 '"gl_renderer"' "$out/results.json")" >&2; exit 1; }
[ "$status" -eq 0 ] || { echo "Mesa $version $driver ($backend) does not meet $baseline: exit $status" >&2; exit "$status"; }
echo "Mesa $version $driver ($backend) meets its baseline; report: $out/index.html"
