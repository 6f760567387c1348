find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main, compiled once; one test executable per test file so that each piece can be
# built and run on its own.
add_library(discern_catch_main STATIC catch_main.cpp)
target_link_libraries(discern_catch_main PUBLIC Catch2::Catch2)

set(DISCERN_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Shared test data (netlib, miplib3, sos)")
file(GLOB_RECURSE DISCERN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS DISCERN_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE discern_catch_main discern_lp discern_core)
  target_compile_definitions(${name} PRIVATE
    DISCERN_DATA_DIR="${DISCERN_DATA_DIR}"
    DISCERN_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}:")
endforeach()
