# Units of reference/dot3 and analysis/dot3 (and of helpers under cases/dot3).
add_executable(glassay_dot3_unit_tests
  test_combiner.cpp
  test_precision.cpp
  test_raster.cpp
  test_normal_map.cpp
  test_bounds_check.cpp
  test_cube_map.cpp
  test_coverage.cpp
  test_vector_quality.cpp
  test_expectation.cpp
  test_texel_lookup.cpp
  test_chain_by_spec.cpp
  test_shader_precision.cpp)
target_link_libraries(glassay_dot3_unit_tests PRIVATE glassay_reference glassay_analysis
                      GTest::gtest_main)
gtest_discover_tests(glassay_dot3_unit_tests TEST_PREFIX "unit.dot3.")
