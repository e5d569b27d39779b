cmake_minimum_required(VERSION 3.25)
# Runs PROGRAM with ARGS in an empty WORKDIR (figures sent there too) and
# checks the contract for bad input: exit status 2, exactly one line on
# stderr, and no file written.
file(REMOVE_RECURSE "${WORKDIR}")
file(MAKE_DIRECTORY "${WORKDIR}")
string(REPLACE "|" ";" args "${ARGS}")
if(NOT "--out" IN_LIST args)
  list(PREPEND args --out "${WORKDIR}/figures")
endif()
execute_process(COMMAND "${PROGRAM}" ${args}
  WORKING_DIRECTORY "${WORKDIR}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(STRIP "${err}" err_stripped)
string(REGEX MATCHALL "\n" newlines "${err_stripped}")
list(LENGTH newlines extra_lines)
file(GLOB_RECURSE left LIST_DIRECTORIES true "${WORKDIR}/*")
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit status 2, got '${rc}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(err_stripped STREQUAL "" OR NOT extra_lines EQUAL 0)
  message(FATAL_ERROR "expected one line on stderr, got:\n${err}")
endif()
if(left)
  message(FATAL_ERROR "bad input left files behind: ${left}")
endif()
message(STATUS "exit 2: ${err_stripped}")
