target_sources(glassay_cases PRIVATE
  register.cpp
  limits.cpp
  coded_cube.cpp
  explicit.cpp
  texgen.cpp
  completeness.cpp)
