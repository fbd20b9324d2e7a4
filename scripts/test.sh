#!/usr/bin/env bash
# Installs what is missing, builds glassay with its tests and runs them with ctest.
set -euo pipefail
GLASSAY_ROOT=$(cd "$(dirname "$0")/.." && pwd)
. "$GLASSAY_ROOT/scripts/deps.sh"
glassay_install_missing $GLASSAY_BUILD_PACKAGES $GLASSAY_TEST_PACKAGES
glassay_build "$GLASSAY_ROOT/build-tests" -DGLASSAY_BUILD_TESTS=ON
cd "$GLASSAY_ROOT/build-tests"
# --no-tests=error: a build that registered no test must fail, not pass vacuously.
ctest -j "$(nproc)" --output-on-failure --no-tests=error "$@"
