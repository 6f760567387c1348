add_executable(discern_netlib_bench
  netlib_bench.cpp
  reference_optima.cpp
  process_runner.cpp
  peer_solvers.cpp)
target_link_libraries(discern_netlib_bench PRIVATE discern_lp discern_core fmt::fmt CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_compile_definitions(discern_netlib_bench PRIVATE
  DISCERN_NETLIB_DIR="${DISCERN_NETLIB_DIR}" DISCERN_HIGHS_PATH="${DISCERN_HIGHS_PATH}")
if(TARGET discern)
  # --process runs this program by default.
  target_compile_definitions(discern_netlib_bench PRIVATE DISCERN_CLI_PATH="$<TARGET_FILE:discern>")
  add_dependencies(discern_netlib_bench discern)
endif()
target_compile_options(discern_netlib_bench PRIVATE -Wall -Wextra)
