# Units of reference/stencil and analysis/stencil (and of helpers under cases/stencil).
add_executable(glassay_stencil_unit_tests
  test_meshes.cpp
  test_homogeneous_triangle.cpp
  test_crossings.cpp
  test_triangle_scan.cpp
  test_techniques.cpp
  test_stencil_compare.cpp
  test_stencil_ops.cpp
  test_lattice_compare.cpp)
target_link_libraries(glassay_stencil_unit_tests PRIVATE
  glassay_analysis glassay_reference GTest::gtest_main)
gtest_discover_tests(glassay_stencil_unit_tests TEST_PREFIX "unit.stencil.")
