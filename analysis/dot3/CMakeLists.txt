# dot3 metrics and comparisons: pure C++, no GL headers.
target_sources(glassay_analysis PRIVATE
  bounds_check.cpp
  vector_quality.cpp)
