# GLM, doctest, stb and the DejaVu Sans font: taken from the system when present
# (Debian: libglm-dev doctest-dev libstb-dev fonts-dejavu-core), fetched otherwise.
include(FetchContent)
set(MCBOOK_DEBIAN_PACKAGES "libglm-dev doctest-dev libstb-dev fonts-dejavu-core")

FetchContent_Declare(glm
  GIT_REPOSITORY https://github.com/g-truc/glm.git
  GIT_TAG 1.0.1
  GIT_SHALLOW TRUE
  FIND_PACKAGE_ARGS CONFIG)
FetchContent_Declare(doctest
  GIT_REPOSITORY https://github.com/doctest/doctest.git
  GIT_TAG v2.4.9
  GIT_SHALLOW TRUE
  FIND_PACKAGE_ARGS CONFIG)
FetchContent_Declare(stb
  GIT_REPOSITORY https://github.com/nothings/stb.git
  GIT_TAG 1384715b11ce74ea43908782bda237cd2b0545a2)

# Which ones must be fetched?
find_package(glm CONFIG QUIET)
find_package(doctest CONFIG QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(STB QUIET stb)
endif()
if(STB_FOUND)
  find_path(MCBOOK_STB_INCLUDE_DIR stb_truetype.h HINTS ${STB_INCLUDE_DIRS} NO_DEFAULT_PATH)
endif()

set(mcbook_fetch "")
if(NOT glm_FOUND)
  list(APPEND mcbook_fetch "glm|https://github.com/g-truc/glm.git")
endif()
if(NOT doctest_FOUND)
  list(APPEND mcbook_fetch "doctest|https://github.com/doctest/doctest.git")
endif()
if(NOT MCBOOK_STB_INCLUDE_DIR)
  list(APPEND mcbook_fetch "stb|https://github.com/nothings/stb.git")
endif()

# One clear message when something is missing and cannot be fetched.
find_package(Git QUIET)
foreach(entry IN LISTS mcbook_fetch)
  string(REPLACE "|" ";" entry "${entry}")
  list(GET entry 0 name)
  list(GET entry 1 url)
  set(reachable FALSE)
  if(Git_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} ls-remote --heads ${url}
      RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET TIMEOUT 30)
    if(rc EQUAL 0)
      set(reachable TRUE)
    endif()
  endif()
  if(NOT reachable)
    message(FATAL_ERROR "mcbook: ${name} is not installed and cannot be fetched; install the dependencies with: sudo apt-get install ${MCBOOK_DEBIAN_PACKAGES}")
  endif()
  message(STATUS "mcbook: fetching ${name}")
endforeach()

FetchContent_MakeAvailable(glm doctest)
if(NOT MCBOOK_STB_INCLUDE_DIR)
  FetchContent_MakeAvailable(stb)
  set(MCBOOK_STB_INCLUDE_DIR "${stb_SOURCE_DIR}")
endif()
if(NOT TARGET doctest::doctest AND TARGET doctest)
  add_library(doctest::doctest ALIAS doctest)
endif()
if(NOT TARGET glm::glm AND TARGET glm)
  add_library(glm::glm ALIAS glm)
endif()

find_file(MCBOOK_FONT DejaVuSans.ttf
  PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/dejavu /usr/share/fonts/TTF
        /usr/local/share/fonts /Library/Fonts
  NO_DEFAULT_PATH)
if(NOT MCBOOK_FONT)
  message(FATAL_ERROR "mcbook: the DejaVu Sans font is missing; install the dependencies with: sudo apt-get install ${MCBOOK_DEBIAN_PACKAGES}")
endif()
