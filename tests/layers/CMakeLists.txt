# The layer order core -> reference -> analysis -> cases -> harness (reports on core alone) is
# enforced by each target's include root (glassay_layer in the top-level CMakeLists.txt). Each
# probe below includes a header its layer may not see, and the test passes only when building it
# fails for that header; allowed_includes.cpp is the control that must build.
# Not under tests/'s own include_directories: these targets see only what their layer sees.
function(glassay_layer_probe name layer header)
  add_library(glassay_layer_probe_${name} OBJECT EXCLUDE_FROM_ALL ${name}.cpp)
  target_link_libraries(glassay_layer_probe_${name} PRIVATE ${layer})
  set(build ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target glassay_layer_probe_${name})
  if(header)  # the build must fail, and for that header
    add_test(NAME build.layers.${name}
      COMMAND ${GLASSAY_EXPECT_RUN} nonzero "${header}: No such file or directory" -- ${build})
  else()
    add_test(NAME build.layers.${name} COMMAND ${build})
  endif()
  # One build of the tree at a time: each probe runs the build system on the same build tree.
  set_tests_properties(build.layers.${name} PROPERTIES RESOURCE_LOCK glassay_build_tree)
endfunction()

glassay_layer_probe(reference_includes_analysis glassay_reference "analysis/compare.hpp")
glassay_layer_probe(analysis_includes_cases glassay_analysis "cases/common/rules.hpp")
glassay_layer_probe(reports_includes_reference glassay_reports "reference/spec_minimums.hpp")
glassay_layer_probe(cases_include_the_runner glassay_cases "harness/runner/runner.hpp")
glassay_layer_probe(core_includes_reference glassay_core "reference/spec_minimums.hpp")
glassay_layer_probe(allowed_includes glassay_analysis "")
