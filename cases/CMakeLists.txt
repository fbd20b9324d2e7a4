add_library(glassay_cases STATIC
  all_cases.cpp
  common/rules.cpp
  cubemap/limits.cpp
  aniso/limits.cpp
  dot3/limits.cpp
  stencil/limits.cpp)
target_include_directories(glassay_cases PUBLIC ${GLASSAY_SOURCE_ROOT})
target_link_libraries(glassay_cases PUBLIC glassay_harness_core glassay_reference glassay_analysis)
