cmake_minimum_required(VERSION 3.25)
# Draws a chapter's figures into OUT and compares them with those in FIGURES.
#   cmake -D CHAPTER=<chapter exe> -D DIFF=<figure_diff exe> -D OUT=<scratch dir>
#         -D FIGURES=<source figures dir> -P check_figures.cmake
foreach(var CHAPTER DIFF OUT FIGURES)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "check_figures.cmake: -D ${var}=... is required")
  endif()
endforeach()

# Indented lines are shown as they are by message(), not rewrapped.
function(fail headline output)
  string(STRIP "${output}" output)
  string(REPLACE "\n" "\n  " output "  ${output}")
  message(FATAL_ERROR "${headline}\n${output}")
endfunction()

# A fresh directory, so that only what the chapter draws today is compared.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")

# --no-run skips the chapter's assertions: only the figures are drawn.
execute_process(COMMAND "${CHAPTER}" --no-run --out "${OUT}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT rc EQUAL 0)
  fail("${CHAPTER} --no-run --out ${OUT} failed (exit ${rc}):" "${output}")
endif()

execute_process(COMMAND "${DIFF}" "${OUT}" "${FIGURES}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT rc EQUAL 0)
  fail("the figures ${CHAPTER} draws are not those in ${FIGURES}:" "${output}")
endif()
string(STRIP "${output}" output)
message(STATUS "${output}")
