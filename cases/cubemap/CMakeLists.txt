target_sources(glassay_cases PRIVATE
  register.cpp
  limits.cpp
  coded_cube.cpp
  draw_sphere_mesh.cpp
  explicit.cpp
  texgen.cpp
  completeness.cpp
  edge_filter.cpp
  compare.cpp)
