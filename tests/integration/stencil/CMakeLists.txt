# stencil cases end to end: each injected stencil fault fails a stencil case and nothing else.
add_executable(glassay_stencil_integration_tests test_stencil_faults.cpp)
target_link_libraries(glassay_stencil_integration_tests PRIVATE
  glassay_it_support GTest::gtest_main)
gtest_discover_tests(glassay_stencil_integration_tests TEST_PREFIX "integration.stencil."
  PROPERTIES TIMEOUT 120)
