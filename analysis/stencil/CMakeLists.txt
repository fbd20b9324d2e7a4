# stencil metrics and comparisons: pure C++, no GL headers.
target_sources(glassay_analysis PRIVATE
  stencil_compare.cpp
  blend_compare.cpp
  lattice_compare.cpp
  multipass_compare.cpp)
