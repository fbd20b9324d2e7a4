target_sources(glassay_cases PRIVATE
  register.cpp
  limits.cpp
  volume_draw.cpp
  shadow_case.cpp
  volume_cases.cpp
  shade_cases.cpp
  lattice_draw.cpp
  lattice_case.cpp
  semantics_cases.cpp
  query_cases.cpp
  state_queries.cpp)
