find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(unit)            # harness, analysis and reference units
add_subdirectory(reports)         # writers: schema, escaping, atomic writes, images
add_subdirectory(fault_injector)  # LD_PRELOAD library that injects named driver bugs
add_subdirectory(integration)     # the glassay binary end to end, with and without faults
add_subdirectory(browser)         # index.html in headless Chromium
