#!/usr/bin/env bash
# Installs what is missing and builds glassay (without tests) into build/.
set -euo pipefail
GLASSAY_ROOT=$(cd "$(dirname "$0")/.." && pwd)
. "$GLASSAY_ROOT/scripts/deps.sh"
glassay_install_missing $GLASSAY_BUILD_PACKAGES
glassay_build "$GLASSAY_ROOT/build" -DGLASSAY_BUILD_TESTS=OFF
