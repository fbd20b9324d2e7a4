# aniso metrics and comparisons: pure C++, no GL headers.
target_sources(glassay_analysis PRIVATE
  range_check.cpp
  band_quality.cpp
  motion_quality.cpp)
