# The fault injector: an LD_PRELOAD library that imitates named driver bugs, so tests can prove
# that glassay's checks fail under the bug they target. See README.md.
find_package(Threads REQUIRED)

# The fault table and the machinery every hook needs; interposes nothing by itself, so the
# glassay-faults tool can link it too.
add_library(glassay_fault_table OBJECT
  active_faults.cpp
  entry_points.cpp
  fault_effects.cpp
  fault_registry.cpp
  real_entry_points.cpp
  faults_harness.cpp
  faults_cubemap.cpp
  faults_cubemap_shader.cpp
  faults_aniso.cpp
  faults_aniso_quality.cpp
  faults_dot3.cpp
  faults_dot3_raster.cpp
  faults_dot3_shader.cpp
  faults_stencil.cpp
)
target_compile_features(glassay_fault_table PUBLIC cxx_std_20)
target_compile_options(glassay_fault_table PUBLIC -Wall -Wextra)
# Hidden: only the interposed GL, GetProcAddress and dlsym symbols leave the library.
set_target_properties(glassay_fault_table PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(glassay_fault_table PUBLIC ${CMAKE_DL_LIBS} Threads::Threads)

# libglassay_fault_injector.so. No GL library: preloading it into a process that does not use
# GL must not load one. The GL, OSMesa and EGL headers are only read for prototypes.
add_library(glassay_fault_injector MODULE
  injector_load.cpp
  interpose_dlsym.cpp
  interpose_get_proc_address.cpp
  interpose_gl.cpp
)
target_link_libraries(glassay_fault_injector PRIVATE glassay_fault_table)
target_link_options(glassay_fault_injector PRIVATE -Wl,-z,defs)
set_target_properties(glassay_fault_injector PROPERTIES
  OUTPUT_NAME glassay_fault_injector CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# For consumers: "LD_PRELOAD=${GLASSAY_FAULT_INJECTOR}" in add_test/set_tests_properties, or
# the generator expression $<TARGET_FILE:glassay_fault_injector> directly from any directory.
set(GLASSAY_FAULT_INJECTOR "$<TARGET_FILE:glassay_fault_injector>" PARENT_SCOPE)

# glassay-faults: prints the fault table (name<TAB>description per line).
add_executable(glassay-faults list_faults_main.cpp)
target_link_libraries(glassay-faults PRIVATE glassay_fault_table)

# ---- The injector's own tests -----------------------------------------------------------

add_executable(fault_injector_probe fault_injector_probe.cpp)
target_compile_features(fault_injector_probe PRIVATE cxx_std_20)
target_compile_options(fault_injector_probe PRIVATE -Wall -Wextra)
target_link_libraries(fault_injector_probe PRIVATE PkgConfig::OSMESA PkgConfig::EGL ${CMAKE_DL_LIBS})

# fault_injector_test(<name> ARGS <probe arguments> [FAULT <names>] [check_run.cmake options])
function(fault_injector_test name)
  cmake_parse_arguments(PARSE_ARGV 1 test ""
    "FAULT;TIMEOUT;EXPECT_EXIT;BASELINE;SAME_STDERR;TRACE;RENDERER_PREFIX;RENDERER_SUFFIX;STDOUT_LINE;STDERR_LINE;STDERR_MATCHES"
    "ARGS")
  set(options -DINJECTOR=$<TARGET_FILE:glassay_fault_injector>)
  foreach(option FAULT TIMEOUT EXPECT_EXIT BASELINE SAME_STDERR TRACE RENDERER_PREFIX RENDERER_SUFFIX
                 STDOUT_LINE STDERR_LINE STDERR_MATCHES)
    if(option IN_LIST ARGN)  # also FAULT "": set, but empty
      list(APPEND options "-D${option}=${test_${option}}")
    endif()
  endforeach()
  add_test(NAME fault_injector.${name}
    COMMAND ${CMAKE_COMMAND} ${options} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake
            -- $<TARGET_FILE:fault_injector_probe> ${test_ARGS})
  set_tests_properties(fault_injector.${name} PROPERTIES TIMEOUT 60)
endfunction()

set(markup [[<script>document.body.dataset.pwned=1</script><img src=x onerror="document.body.dataset.pwned=1">]])
set(harmless_suffix " (fault injector: harmless)")

# No fault: the injector is a pure pass-through, every path as without it, to the byte.
fault_injector_test(no_fault.renderers_osmesa ARGS renderers osmesa BASELINE ON SAME_STDERR ON)
fault_injector_test(no_fault.renderers_egl ARGS renderers egl BASELINE ON SAME_STDERR ON)
fault_injector_test(empty_fault.renderers_osmesa ARGS renderers osmesa FAULT ""
                    BASELINE ON SAME_STDERR ON)
# The dlsym override keeps glibc's caller-relative RTLD_NEXT.
fault_injector_test(dlsym_next ARGS dlsym-next FAULT markup-renderer BASELINE ON)
# dlsym(RTLD_DEFAULT) finds an exported name only where a real library defines it.
fault_injector_test(default_lookups ARGS default-lookups FAULT markup-renderer BASELINE ON)
fault_injector_test(no_fault.cube_face_upload ARGS cube-face-upload
                    STDOUT_LINE "uploaded GL_TEXTURE_CUBE_MAP_POSITIVE_X")
fault_injector_test(no_fault.aniso ARGS aniso STDOUT_LINE "set GL_TEXTURE_MAX_ANISOTROPY_EXT")

# markup-renderer: every lookup path returns the markup before the real renderer.
fault_injector_test(markup_renderer.osmesa ARGS renderers osmesa FAULT markup-renderer
                    BASELINE ON RENDERER_PREFIX "${markup}"
                    STDERR_LINE "glassay fault injector: active: markup-renderer")
fault_injector_test(markup_renderer.egl ARGS renderers egl FAULT markup-renderer
                    BASELINE ON RENDERER_PREFIX "${markup}")

fault_injector_test(harmless_renderer_suffix.osmesa ARGS renderers osmesa
                    FAULT harmless-renderer-suffix BASELINE ON RENDERER_SUFFIX "${harmless_suffix}")
fault_injector_test(harmless_renderer_suffix.egl ARGS renderers egl
                    FAULT harmless-renderer-suffix BASELINE ON RENDERER_SUFFIX "${harmless_suffix}")
# Several faults on one entry point chain in GLASSAY_FAULT order, the first named outermost.
fault_injector_test(combined_renderer_faults ARGS renderers osmesa
                    FAULT " markup-renderer , harmless-renderer-suffix,"
                    BASELINE ON RENDERER_PREFIX "${markup}" RENDERER_SUFFIX "${harmless_suffix}"
                    STDERR_LINE
                    "glassay fault injector: active: markup-renderer, harmless-renderer-suffix")

# The harmless faults act: each is seen doing what it says (the suite's "every check still
# passes" proofs would pass too if a hook never fired). The extra glFinish changes no pixel.
fault_injector_test(harmless_extra_finish ARGS read-pixels FAULT harmless-extra-finish
                    BASELINE ON TRACE ON
                    STDERR_LINE "glassay fault injector: acted: harmless-extra-finish called glFinish before glReadPixels")
# The clear colour (0.25, 0.5, 0.75, 1) reads 64 128 191 255 without it; every byte ^ 1.
fault_injector_test(no_fault.read_pixels ARGS read-pixels STDOUT_LINE "pixel	64 128 191 255")
fault_injector_test(harmless_readback_ulp ARGS read-pixels FAULT harmless-readback-ulp TRACE ON
                    STDOUT_LINE "pixel	65 129 190 254"
                    STDERR_LINE "glassay fault injector: acted: harmless-readback-ulp flipped the low bit of every colour byte read")

fault_injector_test(crash_cube_face_upload ARGS cube-face-upload FAULT crash-cube-face-upload
                    EXPECT_EXIT "Segmentation fault"
                    STDOUT_LINE "uploading GL_TEXTURE_CUBE_MAP_POSITIVE_X")
fault_injector_test(hang_aniso_parameter.texture ARGS aniso texture FAULT hang-aniso-parameter
                    TIMEOUT 3 EXPECT_EXIT 124 STDOUT_LINE "setting GL_TEXTURE_MAX_ANISOTROPY_EXT")
fault_injector_test(hang_aniso_parameter.sampler ARGS aniso sampler FAULT hang-aniso-parameter
                    TIMEOUT 3 EXPECT_EXIT 124 STDOUT_LINE "setting GL_TEXTURE_MAX_ANISOTROPY_EXT")

fault_injector_test(unknown_fault ARGS renderers FAULT "markup-renderer,no-such-fault"
                    EXPECT_EXIT 2
                    STDERR_MATCHES
                    "glassay fault injector: unknown fault 'no-such-fault' \\(known: .*markup-renderer.*\\)")

# The list exits 0, and every fault in it is used by at least one proof.
add_test(NAME fault_injector.list
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_fault_list.sh $<TARGET_FILE:glassay-faults>
          ${PROJECT_SOURCE_DIR}/tests)
