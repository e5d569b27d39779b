cmake_minimum_required(VERSION 3.25)
# The exercise-mode check: each program is a chapter built with its exercise
# stubs in place of the solutions. Every exercise test case must fail on its
# stub, and every other test case must still pass.
#   cmake -D "PROGRAMS=<exe>|<exe>|..." -P exercise_check.cmake
if(NOT DEFINED PROGRAMS OR PROGRAMS STREQUAL "")
  message(FATAL_ERROR "exercise_check.cmake: -D PROGRAMS=<exe>|<exe>|... is required")
endif()
string(REPLACE "|" ";" programs "${PROGRAMS}")

# doctest's summary line: "[doctest] test cases: 3 | 0 passed | 3 failed | ...".
function(count_cases output total_var failed_var)
  if(NOT output MATCHES "test cases: *([0-9]+) \\| *([0-9]+) passed \\| *([0-9]+) failed")
    message(FATAL_ERROR "no doctest summary in:\n${output}")
  endif()
  set(${total_var} ${CMAKE_MATCH_1} PARENT_SCOPE)
  set(${failed_var} ${CMAKE_MATCH_3} PARENT_SCOPE)
endfunction()

set(all 0)
foreach(program IN LISTS programs)
  get_filename_component(name "${program}" NAME)
  execute_process(COMMAND "${program}" --exit --no-version --test-suite-exclude=exercise
    RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: with the exercise stubs, a test outside the exercises fails:\n${output}")
  endif()
  execute_process(COMMAND "${program}" --exit --no-version --test-suite=exercise
    RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
  count_cases("${output}" total failed)
  if(NOT total EQUAL failed OR (total GREATER 0 AND rc EQUAL 0))
    message(FATAL_ERROR "${name}: ${failed} of ${total} exercise tests fail on their stubs; every one must:\n${output}")
  endif()
  math(EXPR all "${all} + ${total}")
endforeach()
if(all EQUAL 0)
  message(FATAL_ERROR "no exercise tests found")
endif()
message(STATUS "all ${all} exercise tests fail on their stubs, and every other test passes")
