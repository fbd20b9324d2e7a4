# dot3 cases end to end: each injected dot3 fault fails a dot3 case and nothing else.
add_executable(glassay_dot3_integration_tests test_dot3_faults.cpp)
target_link_libraries(glassay_dot3_integration_tests PRIVATE glassay_it_support GTest::gtest_main)
gtest_discover_tests(glassay_dot3_integration_tests TEST_PREFIX "integration.dot3."
  PROPERTIES TIMEOUT 120)
