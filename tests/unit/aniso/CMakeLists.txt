# Units of reference/aniso and analysis/aniso (and of helpers under cases/aniso).
add_executable(glassay_aniso_unit_tests
  test_texture_filter.cpp
  test_range_check.cpp
  test_ideal_image.cpp
  test_receding_plane.cpp)
target_link_libraries(glassay_aniso_unit_tests PRIVATE glassay_reference glassay_analysis
  GTest::gtest_main)
gtest_discover_tests(glassay_aniso_unit_tests TEST_PREFIX "unit.aniso.")
