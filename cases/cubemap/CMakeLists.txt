target_sources(glassay_cases PRIVATE
  register.cpp
  coded_cube.cpp
  draw_sphere_mesh.cpp
  edge_filter_scene.cpp
  texgen_sphere_case.cpp
  limits.cpp
  explicit.cpp
  texgen.cpp
  spheremap.cpp
  completeness.cpp
  edge_filter.cpp
  compare.cpp)
