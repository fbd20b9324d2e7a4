# Runs a command with the fault injector preloaded and checks what it did. Used by the
# fault_injector.* tests as: cmake -D<options> -P check_run.cmake -- <command> <args>...
#
#   INJECTOR        path of libglassay_fault_injector.so (LD_PRELOAD for the command only)
#   FAULT           GLASSAY_FAULT for the command; undefined: unset
#   TIMEOUT         run under `timeout TIMEOUT` (a hang then exits 124)
#   EXPECT_EXIT     exit status, or the signal text CMake reports ("Segmentation fault"); 0
#   BASELINE        ON: first run the command without the injector; its stdout must then be
#                   reproduced, each "<path><TAB><value>" line's value wrapped in
#                   RENDERER_PREFIX and RENDERER_SUFFIX (both empty: byte-identical)
#   SAME_STDERR     ON: stderr must also equal the baseline's
#   TRACE           ON: GLASSAY_FAULT_TRACE=1, so that harmless faults say that they acted
#   STDOUT_LINE     a whole line stdout must contain
#   STDERR_LINE     a whole line stderr must contain
#   STDERR_MATCHES  stderr must be exactly one line, matching this regular expression
cmake_minimum_required(VERSION 3.25)

set(command)
set(after_separator FALSE)
math(EXPR last_argument "${CMAKE_ARGC} - 1")
foreach(i RANGE 1 ${last_argument})
  if(after_separator)
    list(APPEND command "${CMAKE_ARGV${i}}")
  elseif(CMAKE_ARGV${i} STREQUAL "--")
    set(after_separator TRUE)
  endif()
endforeach()
if(NOT command OR NOT INJECTOR)
  message(FATAL_ERROR "usage: cmake -DINJECTOR=... [options] -P check_run.cmake -- command...")
endif()
if(NOT DEFINED EXPECT_EXIT)
  set(EXPECT_EXIT 0)
endif()

function(fail what)
  message(FATAL_ERROR "${what}\n--- stdout ---\n${out}\n--- stderr ---\n${err}")
endfunction()

function(require_line text line where)
  string(FIND "\n${text}" "\n${line}\n" at)
  if(at EQUAL -1)
    fail("${where} lacks the line: ${line}")
  endif()
endfunction()

if(BASELINE)
  execute_process(COMMAND env -u LD_PRELOAD -u GLASSAY_FAULT ${command}
                  RESULT_VARIABLE baseline_exit OUTPUT_VARIABLE baseline_out
                  ERROR_VARIABLE baseline_err)
  if(NOT baseline_exit STREQUAL "0")
    set(out "${baseline_out}")
    set(err "${baseline_err}")
    fail("the baseline run (no injector) exited ${baseline_exit}")
  endif()
endif()

set(environment "LD_PRELOAD=${INJECTOR}")
if(DEFINED FAULT)
  list(APPEND environment "GLASSAY_FAULT=${FAULT}")
else()
  list(PREPEND environment -u GLASSAY_FAULT)
endif()
if(TRACE)
  list(APPEND environment GLASSAY_FAULT_TRACE=1)
endif()
set(timeout)
if(TIMEOUT)
  set(timeout timeout ${TIMEOUT})
endif()
# env puts the injector in the command only, not in cmake or timeout.
execute_process(COMMAND ${timeout} env ${environment} ${command}
                RESULT_VARIABLE exit OUTPUT_VARIABLE out ERROR_VARIABLE err)

if(NOT exit STREQUAL EXPECT_EXIT)
  fail("exited '${exit}', expected '${EXPECT_EXIT}'")
endif()
if(BASELINE)
  string(REGEX REPLACE "([^\t\n]*)\t([^\n]*)" "\\1\t${RENDERER_PREFIX}\\2${RENDERER_SUFFIX}"
                       expected "${baseline_out}")
  if(NOT out STREQUAL expected)
    fail("stdout differs from the expected\n--- expected ---\n${expected}")
  endif()
  if(SAME_STDERR AND NOT err STREQUAL baseline_err)
    fail("stderr differs from the baseline's\n--- baseline stderr ---\n${baseline_err}")
  endif()
endif()
if(DEFINED STDOUT_LINE)
  require_line("${out}" "${STDOUT_LINE}" stdout)
endif()
if(DEFINED STDERR_LINE)
  require_line("${err}" "${STDERR_LINE}" stderr)
endif()
if(DEFINED STDERR_MATCHES)
  string(REGEX MATCH "^[^\n]*\n$" one_line "${err}")
  string(REGEX REPLACE "\n$" "" line "${err}")
  if(NOT one_line OR NOT line MATCHES "^${STDERR_MATCHES}$")
    fail("stderr is not one line matching: ${STDERR_MATCHES}")
  endif()
endif()
