# discern_sos1_runner: SOS-1 feasibility instances of piecewise-affine switching systems,
# discern (feasibility mode) vs CBC (its SOS support) on the same MPS files.
add_executable(discern_sos1_runner
  sos1_runner.cpp
  pwa_feasibility.cpp
  ${PROJECT_SOURCE_DIR}/benchmarks/miplib/mip_peers.cpp
  ${PROJECT_SOURCE_DIR}/benchmarks/netlib/process_runner.cpp)
target_link_libraries(discern_sos1_runner PRIVATE discern_milp discern_lp discern_core fmt::fmt
  CLI11::CLI11)
target_compile_options(discern_sos1_runner PRIVATE -Wall -Wextra)
