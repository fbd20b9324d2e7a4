# One file per group (cases/dot3/<group>.cpp registers dot3.<group>.*), then the helpers and
# case bodies they share.
target_sources(glassay_cases PRIVATE
  register.cpp
  limits.cpp
  arb.cpp
  ext.cpp
  pipeline.cpp
  interpolation.cpp
  lattice.cpp
  state.cpp
  errors.cpp
  bump_mapping.cpp
  bump_quadrants.cpp
  combine_gl.cpp
  judge.cpp
  lattice_plan.cpp
  lattice_textures.cpp
  light_vector_view.cpp
  normalization.cpp
  perspective.cpp
  primitives.cpp
  token_sets.cpp)
