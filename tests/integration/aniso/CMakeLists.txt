# aniso cases end to end: each injected aniso fault fails a aniso case and nothing else.
add_executable(glassay_aniso_integration_tests test_aniso_faults.cpp)
target_link_libraries(glassay_aniso_integration_tests PRIVATE glassay_it_support GTest::gtest_main)
gtest_discover_tests(glassay_aniso_integration_tests TEST_PREFIX "integration.aniso."
  PROPERTIES LABELS glassay_runs TIMEOUT 120)

# A fault that degrades a case that already warns: seen only against the run before it.
add_executable(glassay_aniso_quality_tests test_quality_regression.cpp)
target_link_libraries(glassay_aniso_quality_tests PRIVATE glassay_it_support GTest::gtest_main)
gtest_discover_tests(glassay_aniso_quality_tests TEST_PREFIX "integration.aniso."
  PROPERTIES LABELS glassay_runs TIMEOUT 240)
