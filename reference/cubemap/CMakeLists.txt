# cubemap expectations: pure C++ with GLM, no GL headers.
target_sources(glassay_reference PRIVATE
  face_selection.cpp
  sample_bounds.cpp
  pixel_expectations.cpp
  explicit_scene.cpp
  edge_filter.cpp
  perspective_scene.cpp
  env_compare.cpp)
target_sources(glassay_reference PRIVATE texgen_sphere.cpp)
