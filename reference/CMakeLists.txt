# What a conforming implementation must produce: pure C++ with GLM, no GL headers. Sees core/.
add_library(glassay_reference STATIC stencil_write.cpp)
glassay_layer(TARGET glassay_reference SCOPE PUBLIC PATHS reference)
target_link_libraries(glassay_reference PUBLIC glassay_core glm::glm Threads::Threads)
glassay_feature_sources(glassay_reference)
