# The glassay binary end to end: real drivers, injected faults, exit codes. Every test that
# starts glassay carries the label glassay_runs (`ctest -LE glassay_runs` runs the rest) and
# bounds its own parallelism (--jobs 1 or 2, at most two runs at once), so `ctest -j N` on a
# small machine slows them down but does not change a verdict; the whole-suite runs of other
# Mesa releases also take the lock glassay_whole_suite.
add_library(glassay_it_support STATIC glassay_process.cpp)
target_include_directories(glassay_it_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glassay_it_support PUBLIC glassay_reports GTest::gtest)
target_compile_definitions(glassay_it_support PRIVATE
  GLASSAY_BINARY="$<TARGET_FILE:glassay>"
  GLASSAY_FAULT_INJECTOR="$<TARGET_FILE:glassay_fault_injector>")
add_dependencies(glassay_it_support glassay glassay_fault_injector)

add_executable(glassay_integration_tests
  test_run.cpp
  test_apis.cpp
  test_faults.cpp
  test_exit_codes.cpp
  test_gate.cpp
  test_gate_rules.cpp
  test_matrix.cpp)
target_link_libraries(glassay_integration_tests PRIVATE glassay_it_support GTest::gtest_main)
target_compile_definitions(glassay_integration_tests PRIVATE
  GLASSAY_BASELINES="${CMAKE_CURRENT_SOURCE_DIR}/baselines/mesa-22.3.6")  # the system Mesa
gtest_discover_tests(glassay_integration_tests TEST_PREFIX "integration."
  PROPERTIES LABELS glassay_runs TIMEOUT 300)

# The backends in-process: no glassay binary, one context at a time.
add_executable(glassay_backend_tests test_es_context.cpp test_shader_contexts.cpp)
target_link_libraries(glassay_backend_tests PRIVATE glassay_cli GTest::gtest_main)
gtest_discover_tests(glassay_backend_tests TEST_PREFIX "integration." PROPERTIES LABELS glassay_runs TIMEOUT 60)

# A real run with markup as GL_RENDERER, then its index.html in headless Chromium.
set(markup_report ${CMAKE_CURRENT_BINARY_DIR}/markup-report)
add_test(NAME integration.markup_report_run
  COMMAND ${CMAKE_COMMAND} -E env
    LD_PRELOAD=$<TARGET_FILE:glassay_fault_injector> GLASSAY_FAULT=markup-renderer
    GALLIUM_DRIVER=llvmpipe
    $<TARGET_FILE:glassay> run --out ${markup_report}
      --baseline ${CMAKE_CURRENT_SOURCE_DIR}/baselines/mesa-22.3.6/llvmpipe-fails.txt)
set_tests_properties(integration.markup_report_run PROPERTIES FIXTURES_SETUP markup_report)
add_test(NAME browser.real_run_with_markup_renderer
  COMMAND ${GLASSAY_CHECK_REPORT_SCRIPT} ${markup_report})
set_tests_properties(browser.real_run_with_markup_renderer PROPERTIES
  FIXTURES_REQUIRED markup_report TIMEOUT 120)

# The matrix page of a small real run with markup as GL_RENDERER beside a plain one, in headless
# Chromium: the renderer, the column named after it and the run's messages must stay text.
set(markup_matrix ${CMAKE_CURRENT_BINARY_DIR}/markup-matrix)
add_test(NAME integration.markup_matrix_runs
  COMMAND bash -c "rm -rf \"$1\" && \
    ( LD_PRELOAD=$<TARGET_FILE:glassay_fault_injector> GLASSAY_FAULT=markup-renderer \
      $<TARGET_FILE:glassay> run --out \"$1/markup\" --filter 'stencil.limits.*' --jobs 1 \
      || [ $? -eq 1 ] ) && \
    ( $<TARGET_FILE:glassay> run --out \"$1/plain\" --filter 'stencil.limits.*' --jobs 1 \
      || [ $? -eq 1 ] ) && \
    $<TARGET_FILE:glassay> matrix \"$1/plain\" \"$1/markup\" --out \"$1/matrix\""
    bash ${markup_matrix})
set_tests_properties(integration.markup_matrix_runs PROPERTIES
  ENVIRONMENT GALLIUM_DRIVER=llvmpipe FIXTURES_SETUP markup_matrix TIMEOUT 300)
add_test(NAME browser.real_matrix_with_markup_renderer
  COMMAND ${GLASSAY_CHECK_REPORT_SCRIPT} ${markup_matrix}/matrix)
set_tests_properties(browser.real_matrix_with_markup_renderer PROPERTIES
  FIXTURES_REQUIRED markup_matrix TIMEOUT 120)

foreach(feature ${GLASSAY_FEATURES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${feature}/CMakeLists.txt)
    add_subdirectory(${feature})
  endif()
endforeach()
add_subdirectory(bench)  # glassay bench end to end
add_subdirectory(gtest_protocol)  # deqp-runner's view, report directory locks, wedged drivers

# Mesa 25.0.7, from the bookworm-backports suite of the Debian archive this machine uses,
# unpacked into the build tree when the tests run (label mesa-25.0.7): each of its drivers must
# meet its own baseline. The prefix test is skipped when the archive cannot be reached, and the
# driver tests are skipped without a prefix.
set(mesa25_prefix ${CMAKE_BINARY_DIR}/mesa-25.0.7)
add_test(NAME mesa-25.0.7.prefix
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/mesa-prefix.sh ${mesa25_prefix} 25.0.7)
set_tests_properties(mesa-25.0.7.prefix PROPERTIES
  LABELS mesa-25.0.7 SKIP_RETURN_CODE 3 TIMEOUT 600)
foreach(run llvmpipe:egl llvmpipe:osmesa softpipe:egl softpipe:osmesa zink:egl)
  string(REPLACE ":" ";" parts ${run})
  list(GET parts 0 driver)
  list(GET parts 1 backend)
  set(name mesa-25.0.7.${driver}_${backend})
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mesa_release_suite.sh $<TARGET_FILE:glassay>
      ${mesa25_prefix} 25.0.7 ${driver} ${backend}
      ${CMAKE_CURRENT_SOURCE_DIR}/baselines/mesa-25.0.7/${driver}-fails.txt
      ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(${name} PROPERTIES LABELS mesa-25.0.7 SKIP_RETURN_CODE 77
    DEPENDS mesa-25.0.7.prefix RESOURCE_LOCK glassay_whole_suite TIMEOUT 600)
  set_property(TEST ${name} APPEND PROPERTY LABELS glassay_runs)
endforeach()
