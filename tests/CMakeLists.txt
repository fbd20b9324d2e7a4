find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(unit)            # harness, analysis and reference units
add_subdirectory(reports)         # writers: schema, escaping, atomic writes, images
add_subdirectory(fault_injector)  # LD_PRELOAD library that injects named driver bugs
add_subdirectory(browser)         # index.html in headless Chromium
add_subdirectory(integration)     # the glassay binary end to end, with and without faults

# `cmake --install` gives a glassay that runs from its prefix with nothing else beside it.
add_test(NAME install.runs_from_its_prefix
  COMMAND sh -c "prefix=$(mktemp -d) && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix \"$prefix\" >/dev/null && cd / && \"$prefix/bin/glassay\" run --filter 'stencil.limits.clear_*' --out \"$prefix/report\" && test -s \"$prefix/report/index.html\"; rc=$?; rm -rf \"$prefix\"; exit $rc")
