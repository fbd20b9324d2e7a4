# stencil expectations: pure C++ with GLM, no GL headers.
target_sources(glassay_reference PRIVATE)
