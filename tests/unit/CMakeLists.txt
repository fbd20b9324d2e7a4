add_executable(glassay_unit_tests
  test_registry.cpp
  test_client_api.cpp
  test_requirements.cpp
  test_rules.cpp
  test_compare.cpp
  test_stencil_reference.cpp
  test_worker_process.cpp
  test_gate.cpp
  test_rules_gate.cpp
  test_phase_timing.cpp
  test_enum_names.cpp
  test_image_policy.cpp
  test_reference_memo.cpp
  test_gtest_mode.cpp)
target_link_libraries(glassay_unit_tests PRIVATE glassay_cli GTest::gtest_main)
gtest_discover_tests(glassay_unit_tests TEST_PREFIX "unit.")

foreach(feature ${GLASSAY_FEATURES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${feature}/CMakeLists.txt)
    add_subdirectory(${feature})
  endif()
endforeach()
