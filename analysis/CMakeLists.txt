add_library(glassay_analysis STATIC compare.cpp)
target_include_directories(glassay_analysis PUBLIC ${GLASSAY_SOURCE_ROOT})
target_link_libraries(glassay_analysis PUBLIC glm::glm fmt::fmt)
