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

add_subdirectory(analysis)
add_subdirectory(reference)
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
