# One small program per chapter: chapters/NN_slug/main.cpp builds target chNN.
# Each runs its doctest assertions, then redraws its figures into figures/.
set(MCBOOK_CHAPTERS "")
file(GLOB chapter_dirs LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "[0-9][0-9]_*")
list(SORT chapter_dirs)
foreach(dir IN LISTS chapter_dirs)
  if(NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/main.cpp")
    continue()
  endif()
  string(SUBSTRING "${dir}" 0 2 number)
  set(target ch${number})
  add_executable(${target} ${dir}/main.cpp)
  target_link_libraries(${target} PRIVATE mc_chapter)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/chapters")
  mcbook_add_doctests(${target} LABEL ${target})
  list(APPEND MCBOOK_CHAPTERS ${target})
endforeach()
set(MCBOOK_CHAPTERS "${MCBOOK_CHAPTERS}" PARENT_SCOPE)

# `figures`: run every chapter, which checks it and redraws figures/. Each
# chapter is a target of its own, so a parallel build runs them side by side.
add_custom_target(figures COMMENT "Every chapter checked, figures/ redrawn")
foreach(target IN LISTS MCBOOK_CHAPTERS)
  add_custom_target(figures-${target}
    COMMAND $<TARGET_FILE:${target}> --no-intro --no-version
    WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}"
    COMMENT "Checking ${target} and redrawing its figures"
    VERBATIM)
  add_dependencies(figures-${target} ${target})
  add_dependencies(figures figures-${target})
endforeach()
