# discern_miplib_runner: the MILP engine on MIPLIB-style files, one row per instance.
add_executable(discern_miplib_runner milp_runner.cpp)
target_link_libraries(discern_miplib_runner PRIVATE discern_milp discern_lp discern_core)
target_compile_definitions(discern_miplib_runner PRIVATE
  DISCERN_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
