# stencil expectations: pure C++ with GLM, no GL headers.
target_sources(glassay_reference PRIVATE
  meshes.cpp
  homogeneous_triangle.cpp
  shadow_scene.cpp
  crossings.cpp
  triangle_scan.cpp
  techniques.cpp
  scenes.cpp
  stencil_ops.cpp
  lattice.cpp)
