# aniso expectations: pure C++ with GLM, no GL headers.
target_sources(glassay_reference PRIVATE
  mip_chain.cpp
  lod.cpp
  texture_filter.cpp
  ideal_image.cpp
  receding_plane.cpp)
