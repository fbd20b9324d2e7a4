add_library(glassay_cases STATIC
  all_cases.cpp
  common/rules.cpp)
target_include_directories(glassay_cases PUBLIC ${GLASSAY_SOURCE_ROOT})
target_link_libraries(glassay_cases PUBLIC glassay_harness_core glassay_reference glassay_analysis)
foreach(feature cubemap aniso dot3 stencil)
  add_subdirectory(${feature})
endforeach()
