# Writers of a report directory: results.json, junit.xml, index.html and the image artifacts;
# the comparison of two runs (compare*.cpp) and the matrix of several (matrix_*.cpp).
# OpenImageIO and OpenEXR come through pkg-config (PkgConfig::OIIO, PkgConfig::OPENEXR; see the top
# level CMakeLists.txt for why). OpenImageIO is linked only into the PNG module, glassay-png.so,
# which images.cpp loads on the first PNG (png_codec.hpp says why).
add_library(glassay_png MODULE png_module.cpp)
set_target_properties(glassay_png PROPERTIES PREFIX "" OUTPUT_NAME glassay-png
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
glassay_layer(TARGET glassay_png SCOPE PRIVATE PATHS reports)
target_link_libraries(glassay_png PRIVATE glassay_core fmt::fmt PkgConfig::OIIO)
install(TARGETS glassay_png LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/glassay)

add_library(glassay_reports STATIC
  atomic_file.cpp
  base64.cpp
  compare.cpp
  compare_html.cpp
  compare_text.cpp
  deqp_csv.cpp
  escape.cpp
  gate_text.cpp
  html.cpp
  html_assets.cpp
  html_cases.cpp
  html_figures.cpp
  html_gate.cpp
  html_images.cpp
  html_matrix.cpp
  html_page.cpp
  images.cpp
  junit.cpp
  matrix_html.cpp
  matrix_json.cpp
  matrix_load.cpp
  matrix_model.cpp
  results.cpp
  results_file.cpp
  rules.cpp
  rules_json.cpp
  strict_json.cpp
)
# reports/ depends on core/ alone.
glassay_layer(TARGET glassay_reports SCOPE PUBLIC PATHS reports)
target_link_libraries(glassay_reports
  PUBLIC glassay_core nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt PkgConfig::OPENEXR ${CMAKE_DL_LIBS}
)
add_dependencies(glassay_reports glassay_png)
# Where an installed glassay finds the module, relative to its own directory; and where this
# build put it, for the programs run from the build tree.
file(RELATIVE_PATH png_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/glassay/glassay-png.so)
set_source_files_properties(images.cpp PROPERTIES COMPILE_DEFINITIONS
  "GLASSAY_PNG_CODEC_FROM_BINDIR=\"${png_from_bindir}\";GLASSAY_PNG_CODEC_BUILT_AT=\"$<TARGET_FILE:glassay_png>\"")
