# The GL side of the harness: entry points, context info, GL objects, backends, the case API.
add_library(glassay_harness_core STATIC
  case.cpp
  stencil_through_color.cpp
  stencil_through_color_glsl.cpp
  reference_memo.cpp
  registry.cpp
  gl/api.cpp
  gl/info.cpp
  gl/enum_names.cpp
  gl/objects.cpp
  gl/program.cpp
  backend/backend.cpp
  backend/osmesa_backend.cpp
  backend/egl_backend.cpp)
# The case API is what cases/ may include; the backends stay private to the harness.
glassay_layer(TARGET glassay_harness_core SCOPE PUBLIC PATHS
  harness/case.hpp harness/registry.hpp harness/reference_memo.hpp harness/requirements.hpp
  harness/gl)
glassay_layer(TARGET glassay_harness_core SCOPE PRIVATE PATHS harness)
# Prototypes for every entry point, whichever file includes GL/gl.h first: api.hpp takes only their
# types (decltype), never their addresses.
target_compile_definitions(glassay_harness_core PUBLIC GLASSAY_VERSION="${PROJECT_VERSION}"
  GL_GLEXT_PROTOTYPES=1)
target_link_libraries(glassay_harness_core
  PUBLIC glassay_reports glassay_core nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE PkgConfig::OSMESA PkgConfig::EGL)

# Processes, the worker protocol, progress and the command line.
add_library(glassay_cli STATIC
  gate/lists.cpp
  gate/judge.cpp
  gate/rules_gate.cpp
  gate/shard.cpp
  gate/merge.cpp
  runner/execute_case.cpp
  runner/worker_main.cpp
  runner/worker_process.cpp
  runner/progress.cpp
  runner/interrupt.cpp
  runner/host.cpp
  runner/launcher.cpp
  runner/run_stats.cpp
  runner/suite_run.cpp
  runner/runner.cpp
  runner/out_lock.cpp
  cli/cli.cpp
  cli/gtest_filter.cpp
  cli/gtest_mode.cpp
  cli/gtest_printer.cpp
  cli/info_text.cpp
  cli/compare_command.cpp
  cli/matrix_command.cpp
  cli/bench_command.cpp
  cli/bench_measure.cpp
  cli/bench_summary.cpp
  cli/bench_text.cpp)
glassay_layer(TARGET glassay_cli SCOPE PUBLIC PATHS harness)
target_link_libraries(glassay_cli PUBLIC glassay_harness_core glassay_cases CLI11::CLI11)
