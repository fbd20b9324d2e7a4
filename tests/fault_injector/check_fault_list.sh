#!/usr/bin/env bash
# tests/fault_injector/check_fault_list.sh GLASSAY_FAULTS TESTS_DIR
#
# `glassay-faults --names` must exit 0 and list faults, and every fault it lists must be used by
# a proof: named, as a whole quoted or comma-separated word, in a test under TESTS_DIR/integration
# or in TESTS_DIR/fault_injector/CMakeLists.txt. A fault no proof uses proves nothing.
set -uo pipefail
[ $# -eq 2 ] || { echo "usage: $0 GLASSAY_FAULTS TESTS_DIR" >&2; exit 2; }
names=$("$1" --names) || { echo "glassay-faults --names exited $?" >&2; exit 1; }
[ -n "$names" ] || { echo "glassay-faults --names listed no fault" >&2; exit 1; }
unused=0 count=0
for name in $names; do
    count=$((count + 1))
    if ! grep -rqE "[\"',]${name}[\"',]" "$2/integration" "$2/fault_injector/CMakeLists.txt"; then
        echo "fault $name: no proof in $2/integration or fault_injector/CMakeLists.txt uses it"
        unused=$((unused + 1))
    fi
done
echo "$count faults listed, $unused without a proof"
[ "$unused" -eq 0 ]
