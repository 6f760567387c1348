# discern_confirm_exported: every exported horizon MILP (answers.csv of --export-mps) solved by
# HiGHS and CBC, feasible claims checked on the model, disagreements settled by the points.
add_executable(discern_confirm_exported
  confirm_exported.cpp
  ${PROJECT_SOURCE_DIR}/benchmarks/miplib/mip_peers.cpp
  ${PROJECT_SOURCE_DIR}/benchmarks/netlib/process_runner.cpp)
target_include_directories(discern_confirm_exported PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(discern_confirm_exported PRIVATE discern_discrimination discern_milp discern_lp discern_core
  fmt::fmt CLI11::CLI11)
target_compile_options(discern_confirm_exported PRIVATE -Wall -Wextra)
