# discern_miplib_runner: discern's MILP engine, CBC and GLPK on MIPLIB-style files, one row per
# instance and solver, with a summary (solved counts, shifted geometric means, ratios).
add_executable(discern_miplib_runner
  milp_runner.cpp
  mip_peers.cpp
  ${PROJECT_SOURCE_DIR}/benchmarks/netlib/process_runner.cpp)
target_link_libraries(discern_miplib_runner PRIVATE discern_milp discern_lp discern_core fmt::fmt
  CLI11::CLI11)
target_compile_definitions(discern_miplib_runner PRIVATE
  DISCERN_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
target_compile_options(discern_miplib_runner PRIVATE -Wall -Wextra)
# --peers highs runs the shared HiGHS build; --limit-check runs the discern program.
target_compile_definitions(discern_miplib_runner PRIVATE
  DISCERN_HIGHS_PATH="${PROJECT_SOURCE_DIR}/../shared/peers/highs/bin/highs")
if(TARGET discern)
  target_compile_definitions(discern_miplib_runner PRIVATE DISCERN_CLI_PATH="$<TARGET_FILE:discern>")
  add_dependencies(discern_miplib_runner discern)
endif()
