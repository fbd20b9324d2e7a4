# stencil cases end to end: each injected stencil fault fails a stencil case and nothing else, on
# desktop GL and OpenGL ES 1.1 (test_stencil_faults.cpp) and on ES 3 and the core profile
# (test_stencil_shader_faults.cpp).
foreach(suite stencil_faults stencil_shader_faults)
  add_executable(glassay_${suite}_tests test_${suite}.cpp)
  target_link_libraries(glassay_${suite}_tests PRIVATE glassay_it_support GTest::gtest_main)
  gtest_discover_tests(glassay_${suite}_tests TEST_PREFIX "integration.stencil."
    PROPERTIES LABELS glassay_runs TIMEOUT 240)
endforeach()
