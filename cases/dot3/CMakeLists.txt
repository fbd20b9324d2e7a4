target_sources(glassay_cases PRIVATE
  register.cpp
  limits.cpp)
