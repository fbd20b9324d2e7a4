# Units of reference/cubemap and analysis/cubemap (and of helpers under cases/cubemap).
add_executable(glassay_cubemap_unit_tests
  test_face_selection.cpp
  test_sample_bounds.cpp
  test_cube_samples.cpp
  test_texgen.cpp
  test_edge_filter.cpp
  test_env_compare.cpp
  test_fragment_reflect.cpp)
target_link_libraries(glassay_cubemap_unit_tests PRIVATE
  glassay_analysis glassay_reference GTest::gtest_main)
gtest_discover_tests(glassay_cubemap_unit_tests TEST_PREFIX "unit.cubemap.")
