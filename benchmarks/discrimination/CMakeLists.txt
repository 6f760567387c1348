# discern_discrimination_bench: detection MILPs (Theorem 1) on seeded piecewise-affine model
# pairs, every formulation, against CBC on the same exported MPS files.
add_executable(discern_discrimination_bench
  discrimination_bench.cpp
  ${PROJECT_SOURCE_DIR}/benchmarks/miplib/mip_peers.cpp
  ${PROJECT_SOURCE_DIR}/benchmarks/netlib/process_runner.cpp)
target_include_directories(discern_discrimination_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(discern_discrimination_bench PRIVATE discern_discrimination discern_milp
  discern_lp discern_core fmt::fmt CLI11::CLI11)
target_compile_options(discern_discrimination_bench PRIVATE -Wall -Wextra)
# --peers highs runs the shared HiGHS build.
target_compile_definitions(discern_discrimination_bench PRIVATE
  DISCERN_HIGHS_PATH="${PROJECT_SOURCE_DIR}/../shared/peers/highs/bin/highs")
