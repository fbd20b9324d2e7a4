target_sources(glassay_cases PRIVATE
  register.cpp
  limits.cpp
  state.cpp
  textured_bands.cpp
  filter_bounds.cpp
  baseline.cpp
  levels.cpp
  quality.cpp
  quality_sharpness.cpp
  quality_motion.cpp
  quality_verdict.cpp)
