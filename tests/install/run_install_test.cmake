# Installs the build tree into a fresh prefix, then configures, builds and runs the downstream
# project in install/downstream against it with find_package(discern). Options (-D):
#   BUILD_DIR, WORK_DIR, DOWNSTREAM_DIR, GENERATOR, CXX_COMPILER, C_COMPILER, BUILD_TYPE
cmake_minimum_required(VERSION 3.25)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  list(JOIN ARGN " " shown)
  message(STATUS "$ ${shown}\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: command failed (exit ${rc}): ${shown}")
  endif()
endfunction()

if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()
set(prefix "${WORK_DIR}/prefix")
set(downstream_build "${WORK_DIR}/downstream-build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" --config "${BUILD_TYPE}")

# The layout promised by the README.
foreach(f IN ITEMS include/discern/core/model.hpp include/discern/core/mps.hpp
                   include/discern/lp/solver.hpp include/discern/lp/lp_result.hpp)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "install test: ${prefix}/${f} was not installed")
  endif()
endforeach()
if(EXISTS "${prefix}/bin/discern")
  run("${prefix}/bin/discern" --version)
endif()
file(GLOB_RECURSE config "${prefix}/*/discernConfig.cmake")
if(NOT config)
  message(FATAL_ERROR "install test: no discernConfig.cmake under ${prefix}")
endif()

# Configure against the installed prefix only: no package registry, no build tree.
run("${CMAKE_COMMAND}" -S "${DOWNSTREAM_DIR}" -B "${downstream_build}" -G "${GENERATOR}"
    "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
    "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
    "-DCMAKE_C_COMPILER=${C_COMPILER}"
    "-DCMAKE_PREFIX_PATH=${prefix}"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run("${CMAKE_COMMAND}" --build "${downstream_build}" --config "${BUILD_TYPE}")

# The program solves a 2-variable LP through discern::lp and exits 0 only for the right optimum.
find_program(app NAMES downstream_lp PATHS "${downstream_build}" "${downstream_build}/${BUILD_TYPE}"
             NO_DEFAULT_PATH REQUIRED)
run("${app}")
