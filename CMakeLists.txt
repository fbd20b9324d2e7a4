cmake_minimum_required(VERSION 3.25)
project(glassay VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

option(GLASSAY_BUILD_TESTS "Build the unit tests, the fault injector and the integration tests" ON)

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
# Through pkg-config: Debian 12's OpenImageIO CMake package names files of packages that are not
# installed (the tools, OpenCV's headers).
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET OpenEXR)
find_package(Threads REQUIRED)

# Headers are included by their folder: "reports/results.hpp", "harness/case.hpp".
set(GLASSAY_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

# The features, in report order: read from core/features.hpp, the one list C++ reads too.
file(STRINGS core/features.hpp features_line REGEX "^#define GLASSAY_FEATURES")
string(REGEX MATCHALL "X\\([a-z0-9_]+\\)" features_calls "${features_line}")
string(REGEX REPLACE "X\\(([a-z0-9_]+)\\)" "\\1" GLASSAY_FEATURES "${features_calls}")
if(NOT GLASSAY_FEATURES)
  message(FATAL_ERROR "core/features.hpp: no GLASSAY_FEATURES line")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS core/features.hpp)

# The layers and their order: core -> reference -> analysis -> cases -> harness, and reports on
# core alone. A layer's target sees only the folders named here for it and for the layers it
# links, so an include that breaks the order fails to compile: each target's include root is a
# folder of links to the allowed source folders, never the source root itself.
#   glassay_layer(TARGET <target> SCOPE PUBLIC|INTERFACE|PRIVATE PATHS <folder or file>...)
function(glassay_layer)
  cmake_parse_arguments(L "" "TARGET;SCOPE" "PATHS" ${ARGN})
  set(root ${CMAKE_BINARY_DIR}/layers/${L_TARGET}-${L_SCOPE})
  foreach(path ${L_PATHS})
    get_filename_component(dir ${root}/${path} DIRECTORY)
    file(MAKE_DIRECTORY ${dir})
    file(CREATE_LINK ${GLASSAY_SOURCE_ROOT}/${path} ${root}/${path} SYMBOLIC)
  endforeach()
  target_include_directories(${L_TARGET} ${L_SCOPE} ${root})
endfunction()

# Every .cpp in <layer>/<feature>/ for each feature, where the layer has that folder: a new file
# needs no CMake line (CONFIGURE_DEPENDS re-globs when one appears).
function(glassay_feature_sources target)
  foreach(feature ${GLASSAY_FEATURES})
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${feature}/*.cpp)
    target_sources(${target} PRIVATE ${sources})
  endforeach()
endfunction()

add_subdirectory(core)
add_subdirectory(reference)
add_subdirectory(analysis)
add_subdirectory(reports)
add_subdirectory(harness)
add_subdirectory(cases)

add_executable(glassay harness/cli/main.cpp)
target_link_libraries(glassay PRIVATE glassay_cli)
install(TARGETS glassay RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(GLASSAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
