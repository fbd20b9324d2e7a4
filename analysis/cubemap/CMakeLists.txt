# cubemap metrics and comparisons: pure C++, no GL headers.
target_sources(glassay_analysis PRIVATE
  cube_samples.cpp
  filter_check.cpp)
