# Comparison of actual against reference, metrics, error maps: pure C++, no GL headers. Sees
# core/ and reference/.
add_library(glassay_analysis STATIC compare.cpp)
glassay_layer(TARGET glassay_analysis SCOPE PUBLIC PATHS analysis)
target_link_libraries(glassay_analysis PUBLIC glassay_reference fmt::fmt)
glassay_feature_sources(glassay_analysis)
