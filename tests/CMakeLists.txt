find_package(GTest REQUIRED)
include(GoogleTest)

# tests/tools/expect_run.sh EXIT REGEX -- COMMAND...: a test that checks the exit status and
# the output, where CTest's PASS_REGULAR_EXPRESSION alone would ignore the exit status.
set(GLASSAY_EXPECT_RUN ${CMAKE_CURRENT_SOURCE_DIR}/tools/expect_run.sh)

add_subdirectory(layers)          # the layer order: an include against it fails to build

# The tests below may look at every layer.
include_directories(${GLASSAY_SOURCE_ROOT})

add_subdirectory(unit)            # harness, analysis and reference units
add_subdirectory(reports)         # writers: schema, escaping, atomic writes, images
add_subdirectory(fault_injector)  # LD_PRELOAD library that injects named driver bugs
add_subdirectory(browser)         # index.html in headless Chromium
add_subdirectory(integration)     # the glassay binary end to end, with and without faults

# `cmake --install` gives a glassay that runs from its prefix with nothing else beside it: it
# writes its PNGs with the module installed there, and without that module it stops with exit 2
# (an installed glassay never falls back on the build tree's).
add_test(NAME install.runs_from_its_prefix
  COMMAND sh -c "prefix=$(mktemp -d) && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix \"$prefix\" >/dev/null && cd / && \"$prefix/bin/glassay\" run --filter 'stencil.limits.clear_*' --out \"$prefix/report\" && test -s \"$prefix/report/index.html\" && find \"$prefix/report\" -name '*.png' | grep -q . && find \"$prefix\" -name glassay-png.so -delete && { \"$prefix/bin/glassay\" run --filter 'stencil.limits.clear_*' --out \"$prefix/report2\" 2>\"$prefix/err\"; test $? -eq 2; } && grep -q 'cannot load the PNG module' \"$prefix/err\"; rc=$?; rm -rf \"$prefix\"; exit $rc")
# glassay itself does not link OpenImageIO (about 0.36 s of loading per process): only the PNG
# module does (reports/png_codec.hpp).
# readelf must succeed and show the dynamic section (NEEDED lines), or the test proves nothing.
add_test(NAME build.glassay_does_not_link_openimageio
  COMMAND sh -c "out=$(readelf -d '$<TARGET_FILE:glassay>') || exit 1; printf '%s' \"$out\" | grep -q NEEDED || exit 1; ! printf '%s' \"$out\" | grep -i openimageio")
