# glassay as deqp-runner sees it (gtest mode), one run per report directory, wedged drivers.
# The hang cases wait on timers: run apart from the whole-suite tests.
add_executable(gtest_sample gtest_sample.cpp)
target_link_libraries(gtest_sample PRIVATE GTest::gtest)

add_executable(glassay_gtest_protocol_tests
  mini_deqp_runner.cpp
  test_gtest_protocol.cpp
  test_gtest_shapes.cpp
  test_run_lock.cpp)
target_link_libraries(glassay_gtest_protocol_tests PRIVATE glassay_it_support GTest::gtest_main)
target_compile_definitions(glassay_gtest_protocol_tests PRIVATE
  GLASSAY_BINARY="$<TARGET_FILE:glassay>" GTEST_SAMPLE="$<TARGET_FILE:gtest_sample>")
add_dependencies(glassay_gtest_protocol_tests gtest_sample)
gtest_discover_tests(glassay_gtest_protocol_tests TEST_PREFIX "integration."
  PROPERTIES LABELS glassay_runs TIMEOUT 300 RESOURCE_LOCK glassay_whole_suite)
