# cubemap cases end to end: each injected cubemap fault fails a cubemap case and nothing else.
add_executable(glassay_cubemap_integration_tests test_cubemap_faults.cpp)
target_link_libraries(glassay_cubemap_integration_tests PRIVATE
  glassay_it_support GTest::gtest_main)
gtest_discover_tests(glassay_cubemap_integration_tests TEST_PREFIX "integration.cubemap."
  PROPERTIES LABELS glassay_runs TIMEOUT 120)

# The same faults on OpenGL ES 3 and the core profile, and the shader-only ones.
add_executable(glassay_cubemap_shader_integration_tests test_cubemap_shader_faults.cpp)
target_link_libraries(glassay_cubemap_shader_integration_tests PRIVATE
  glassay_it_support GTest::gtest_main)
gtest_discover_tests(glassay_cubemap_shader_integration_tests TEST_PREFIX "integration.cubemap."
  PROPERTIES LABELS glassay_runs TIMEOUT 180)
