#!/usr/bin/env bash
# Installs what is missing, builds glassay, runs the whole suite on OSMesa with llvmpipe and
# prints where the report is. Extra arguments go to `glassay run` (e.g. --out DIR).
set -euo pipefail
GLASSAY_ROOT=$(cd "$(dirname "$0")/.." && pwd)
"$GLASSAY_ROOT/scripts/build.sh"
export GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe}
exec "$GLASSAY_ROOT/build/glassay" run --backend osmesa "$@"
