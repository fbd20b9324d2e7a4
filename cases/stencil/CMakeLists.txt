target_sources(glassay_cases PRIVATE
  register.cpp
  limits.cpp
  limit_queries.cpp
  state_queries.cpp
  volume.cpp
  layers.cpp
  volume_passes.cpp
  volume_draw.cpp
  shadow_case.cpp
  shade.cpp
  semantics.cpp
  lattice_draw.cpp
  lattice_case.cpp)
