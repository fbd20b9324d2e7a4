# The GL side of the harness: entry points, context info, GL objects, backends, the case API.
add_library(glassay_harness_core STATIC
  case.cpp
  reference_memo.cpp
  registry.cpp
  gl/api.cpp
  gl/info.cpp
  gl/enum_names.cpp
  gl/objects.cpp
  backend/backend.cpp
  backend/osmesa_backend.cpp
  backend/egl_backend.cpp)
target_include_directories(glassay_harness_core PUBLIC ${GLASSAY_SOURCE_ROOT})
# Prototypes for every entry point, whichever file includes GL/gl.h first: api.hpp takes only their
# types (decltype), never their addresses.
target_compile_definitions(glassay_harness_core PUBLIC GLASSAY_VERSION="${PROJECT_VERSION}"
  GL_GLEXT_PROTOTYPES=1)
target_link_libraries(glassay_harness_core
  PUBLIC glassay_reports glassay_analysis nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE PkgConfig::OSMESA PkgConfig::EGL)

# Processes, the worker protocol, progress and the command line.
add_library(glassay_cli STATIC
  gate/lists.cpp
  gate/judge.cpp
  gate/shard.cpp
  gate/merge.cpp
  runner/execute_case.cpp
  runner/worker_main.cpp
  runner/worker_process.cpp
  runner/progress.cpp
  runner/runner.cpp
  cli/cli.cpp
  cli/info_text.cpp
  cli/compare_command.cpp
  cli/bench_command.cpp
  cli/bench_measure.cpp
  cli/bench_summary.cpp
  cli/bench_text.cpp)
target_link_libraries(glassay_cli PUBLIC glassay_harness_core glassay_cases CLI11::CLI11)
