add_library(glassay_cases STATIC
  all_cases.cpp
  common/rules.cpp)
# The effects: they see core/, reference/, analysis/ and the case API of harness/, never its
# runner or backends.
glassay_layer(TARGET glassay_cases SCOPE PUBLIC PATHS cases)
target_link_libraries(glassay_cases PUBLIC glassay_harness_core glassay_analysis)
glassay_feature_sources(glassay_cases)
