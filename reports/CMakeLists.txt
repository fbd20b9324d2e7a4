# Writers of a report directory: results.json, junit.xml, index.html and the image artifacts;
# and the comparison of two runs (compare*.cpp).
# OpenImageIO and OpenEXR come through pkg-config (PkgConfig::OIIO, PkgConfig::OPENEXR; see the top
# level CMakeLists.txt for why).
add_library(glassay_reports STATIC
  atomic_file.cpp
  compare.cpp
  compare_html.cpp
  compare_text.cpp
  escape.cpp
  gate_text.cpp
  html.cpp
  html_assets.cpp
  html_cases.cpp
  html_figures.cpp
  html_gate.cpp
  html_images.cpp
  images.cpp
  junit.cpp
  results.cpp
  results_file.cpp
)
target_include_directories(glassay_reports PUBLIC ${GLASSAY_SOURCE_ROOT})
target_link_libraries(glassay_reports
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt PkgConfig::OIIO PkgConfig::OPENEXR
)
