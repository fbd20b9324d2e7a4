# dot3 expectations: pure C++ with GLM, no GL headers.
target_sources(glassay_reference PRIVATE
  combiner.cpp
  precision.cpp
  raster.cpp
  normal_map.cpp
  tangent_space.cpp
  expectation.cpp
  scene.cpp
  cube_map.cpp
  coverage.cpp
  texel_lookup.cpp
  chain_by_spec.cpp)
