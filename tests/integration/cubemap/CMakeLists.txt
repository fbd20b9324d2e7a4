# cubemap cases end to end: each injected cubemap fault fails a cubemap case and nothing else.
add_executable(glassay_cubemap_integration_tests test_cubemap_faults.cpp)
target_link_libraries(glassay_cubemap_integration_tests PRIVATE
  glassay_it_support GTest::gtest_main)
gtest_discover_tests(glassay_cubemap_integration_tests TEST_PREFIX "integration.cubemap."
  PROPERTIES TIMEOUT 120)
