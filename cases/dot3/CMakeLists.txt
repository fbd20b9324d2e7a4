target_sources(glassay_cases PRIVATE
  register.cpp
  limits.cpp
  combine_gl.cpp
  judge.cpp
  lattice_textures.cpp
  token_sets.cpp
  pipeline.cpp
  lattice.cpp
  state.cpp
  normalization.cpp
  perspective.cpp
  requirements.cpp
  light_vector_view.cpp
  primitives.cpp)
