# dot3 cases end to end: each injected dot3 fault fails a dot3 case and nothing else.
add_executable(glassay_dot3_integration_tests test_dot3_faults.cpp test_dot3_choices.cpp)
target_link_libraries(glassay_dot3_integration_tests PRIVATE glassay_it_support GTest::gtest_main)
gtest_discover_tests(glassay_dot3_integration_tests TEST_PREFIX "integration.dot3."
  PROPERTIES LABELS glassay_runs TIMEOUT 120)

# dot3.shader on OpenGL ES 3 and the core profile: the shader-only precision fault and the
# faults that must not change it.
add_executable(glassay_dot3_shader_integration_tests test_dot3_shader_faults.cpp)
target_link_libraries(glassay_dot3_shader_integration_tests PRIVATE glassay_it_support
  GTest::gtest_main)
gtest_discover_tests(glassay_dot3_shader_integration_tests TEST_PREFIX "integration.dot3."
  PROPERTIES LABELS glassay_runs TIMEOUT 120)
