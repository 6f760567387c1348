cmake_minimum_required(VERSION 3.25)
project(discern VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(DISCERN_BUILD_TESTS "Build the Catch2 test suite" ON)
option(DISCERN_BUILD_APPS "Build the discern command-line program" ON)
option(DISCERN_BUILD_BENCHMARKS "Build the benchmark runners" ON)
option(DISCERN_PYTHON "Build the discern Python module (pybind11, numpy), when they are found" ON)

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)
find_package(SuiteSparse REQUIRED COMPONENTS KLU AMD COLAMD BTF)
find_package(Threads REQUIRED)

# Each folder is one library target; dependencies point one way:
# core <- lp <- milp <- abstraction, discrimination <- apps.
add_subdirectory(core)
add_subdirectory(lp)
# Later layers join the build as their folders get a CMakeLists.txt.
foreach(layer milp abstraction discrimination)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

if(DISCERN_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(DISCERN_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
# The Python module (python/, docs/python.md) binds the libraries and the apps library. A
# sanitizer build leaves it out: an extension module under ASan needs libasan preloaded into
# the interpreter.
# DISCERN_PYTHON_REASON says why it is missing (tests/CMakeLists.txt reports it as a skip).
set(DISCERN_PYTHON_FOUND OFF)
if(DISCERN_PYTHON AND CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(DISCERN_PYTHON_REASON "not built in a sanitizer build (CMAKE_CXX_FLAGS has -fsanitize)")
elseif(DISCERN_PYTHON AND TARGET discern_apps)
  add_subdirectory(python)
elseif(DISCERN_PYTHON)
  set(DISCERN_PYTHON_REASON "not built (it needs the apps library: DISCERN_BUILD_APPS=ON)")
else()
  set(DISCERN_PYTHON_REASON "off (DISCERN_PYTHON=OFF)")
endif()
if(DISCERN_PYTHON_REASON)
  message(STATUS "Python module: ${DISCERN_PYTHON_REASON}")
endif()
# libFuzzer targets for the readers (clang only; scripts/fuzz.sh, scripts/sanitize.sh).
option(DISCERN_FUZZ "Build the libFuzzer targets in fuzz/" OFF)
if(DISCERN_FUZZ)
  add_subdirectory(fuzz)
endif()
if(DISCERN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/DiscernInstall.cmake)
