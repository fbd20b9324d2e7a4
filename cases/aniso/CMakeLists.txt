target_sources(glassay_cases PRIVATE
  register.cpp
  limits.cpp
  state.cpp
  textured_bands.cpp
  filter_bounds.cpp
  baselines.cpp
  levels.cpp
  quality.cpp
  quality_verdict.cpp
  filter_comparison.cpp)
