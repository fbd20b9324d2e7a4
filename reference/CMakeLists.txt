add_library(glassay_reference STATIC stencil_write.cpp)
target_include_directories(glassay_reference PUBLIC ${GLASSAY_SOURCE_ROOT})
target_link_libraries(glassay_reference PUBLIC glm::glm)
